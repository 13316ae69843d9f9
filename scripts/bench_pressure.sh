#!/usr/bin/env bash
# bench_pressure.sh — build capillary-bench-pressure and run the two tables of
# docs/performance.md ("Pressure solve"): methods × sizes, then AMG variants at 128³.
#
#   scripts/bench_pressure.sh [BUILD_DIR]        # default build-bench; about 15 minutes
#
# Timings are only meaningful on an otherwise idle machine: check `uptime` first.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build-bench}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
ninja -C "$build" capillary-bench-pressure
bench="$build/drivers/capillary-bench-pressure"
uptime
lscpu | grep -i 'model name' || true
"$bench" --sizes 32,64,128,256 --methods amg,jacobi,icc --out "$build/bench-pressure.md"
"$bench" --sizes 128 --methods amg,amg-agg0,amg-st25,amg-pmis,gamg,amg-unprec,jacobi-unprec \
    --out "$build/bench-pressure-variants.md"
cat "$build/bench-pressure.md" "$build/bench-pressure-variants.md"
