#!/usr/bin/env bash
# Set-up (packages, build) and every test: unit, physics, MPI, driver, regression and
# the OpenFOAM smoke cases. Extra arguments go to ctest (e.g. -L physics, -R Pool).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --test-dir "$root/build" --output-on-failure --timeout 900 -j "$(nproc)" "$@"
