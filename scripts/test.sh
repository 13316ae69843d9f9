#!/usr/bin/env bash
# Set-up (packages, build), the test suite and the quick verification — what CI runs:
# unit, physics, MPI, driver, regression, OpenFOAM smoke and harness tests (ctest, all but
# the label `long`), then `scripts/verify.py --quick` (the cases in cases/ at one coarse
# resolution, a few minutes; results in results/quick/).
#   scripts/test.sh                 the suite without `long`, then the quick verification
#   scripts/test.sh --long          every ctest test, `long` included (adds ~15 minutes)
#   scripts/test.sh -L physics      only these ctest tests (arguments go to ctest; no verify)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
select=(-LE long)
if [[ "${1:-}" == --long ]]; then
  select=()
  shift
fi
if (($#)); then
  ctest --test-dir "$root/build" --output-on-failure --timeout 900 -j "$(nproc)" "$@"
  exit
fi
ctest --test-dir "$root/build" --output-on-failure --timeout 900 -j "$(nproc)" "${select[@]}"
"$root/scripts/verify.py" --quick
