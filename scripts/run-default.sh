#!/usr/bin/env bash
# Set-up (packages, build) and the built-in default scene — a dam break around a sphere —
# end to end. Output goes to ./out (or the folder given as the first argument).
#   scripts/run-default.sh [OUT_DIR] [capillary-run options, e.g. -pressure_ksp_monitor]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
out="${1:-out}"
shift || true
"$root/build/drivers/capillary-run" --out "$out" "$@"
echo "capillary: frames, stats.csv and run.json are in $(cd "$out" && pwd)"
