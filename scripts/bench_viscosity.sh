#!/usr/bin/env bash
# bench_viscosity.sh — build capillary-bench-viscosity and run the tables of
# docs/performance.md ("Viscosity solve"): the viscosity solve per method at water and a
# viscous liquid against the pressure solve on the same state, then the stiffer
# viscosities where the preconditioners differ.
#
#   scripts/bench_viscosity.sh [BUILD_DIR]       # default build-bench; about 5 minutes
#
# Timings are only meaningful on an otherwise idle machine: check `uptime` first.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build-bench}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
ninja -C "$build" capillary-bench-viscosity
bench="$build/drivers/capillary-bench-viscosity"
uptime
lscpu | grep -i 'model name' || true
# The issue's table: water (1e-3 Pa·s) and viscous (1 Pa·s), dt 1e-3 s, rtol 1e-6 / 1e-8.
"$bench" --sizes 64,128 --mus 1e-3,1 --methods amg,amg-nodal,gamg,jacobi,icc \
    --out "$build/bench-viscosity.md" >/dev/null
# Stiffer systems (ν dt/dx² from 0.4 to 16): where AMG could pay off.
"$bench" --sizes 64,128 --mus 100,1000 --methods amg,amg-nodal,amg-nodal-nf3,gamg,jacobi,icc \
    --out "$build/bench-viscosity-stiff.md" >/dev/null
uptime
cat "$build/bench-viscosity.md" "$build/bench-viscosity-stiff.md"
