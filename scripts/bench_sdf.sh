#!/usr/bin/env bash
# bench_sdf.sh — build capillary-sdf and time the mesh collider's SDF band for
# docs/performance.md ("Mesh collider SDF"): man.off scaled to 1.8 m tall at 1 mm and
# 0.5 mm voxels, band 3, the full band and a fluid-local band (a 10 cm box at the head).
#
#   scripts/bench_sdf.sh [BUILD_DIR]       # default build-bench; a few minutes on 2 cores
#
# Timings are only meaningful on an otherwise idle machine: check `uptime` first.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build-bench}"
mesh="$root/build/data/meshes/man.off"
[[ -f $mesh ]] || { echo "bench_sdf: $mesh missing: run scripts/setup.sh" >&2; exit 1; }
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
ninja -C "$build" capillary-sdf
sdf="$build/drivers/capillary-sdf"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
uptime
lscpu | grep -i 'model name' || true
# man.off is 1 unit tall along z, centred: scale 1.8 puts the top of the head at z = 0.9 m.
head_box="-0.05,-0.05,0.8,0.05,0.05,0.9"
echo "| dx (mm) | band | active voxels | queries | signed by winding number | SDF build (s) | total wall (s) |"
echo "|---:|---|---:|---:|---:|---:|---:|"
for dx in 0.001 0.0005; do
  for mode in full local; do
    args=("$mesh" --scale 1.8 --dx "$dx" --band 3 --out "$out/man.vdb")
    [[ $mode == local ]] && args+=(--local-box "$head_box")
    t0=$(date +%s.%N)
    log=$("$sdf" "${args[@]}" 2>&1)
    t1=$(date +%s.%N)
    line=$(grep ' active voxels' <<<"$log")
    active=$(sed -E 's/.*: ([0-9]+) active voxels.*/\1/' <<<"$line")
    queries=$(sed -E 's/.* ([0-9]+) queries.*/\1/' <<<"$line")
    winding=$(sed -E 's/.*\(([0-9]+) signed by the winding number.*/\1/' <<<"$line")
    secs=$(sed -E 's/.* ([0-9.]+) s$/\1/' <<<"$line")
    printf '| %s | %s | %s | %s | %s | %s | %.2f |\n' "$(awk "BEGIN{print $dx*1000}")" "$mode" \
      "$active" "$queries" "$winding" "$secs" "$(awk "BEGIN{print $t1-$t0}")"
  done
done
uptime
