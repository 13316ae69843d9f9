#!/usr/bin/env bash
# One idempotent set-up step: installs the Debian packages capillary needs (after
# apt-get update), extracts the real meshes from libcgal-demo, then configures and
# builds in build/.  Safe to run again: it installs only what is missing and rebuilds
# only what changed.
#
#   scripts/setup.sh            # packages + meshes + build (Release)
#   CAPILLARY_SKIP_BUILD=1 scripts/setup.sh   # packages and meshes only
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

packages=(
  build-essential cmake ninja-build pkg-config git
  petsc-dev libhypre-dev openmpi-bin libopenmpi-dev
  libopenvdb-dev libopenvdb-tools libboost-iostreams-dev libtbb-dev libblosc-dev
  libcgal-dev libcgal-demo libeigen3-dev libhdf5-openmpi-dev
  libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libfmt-dev libspdlog-dev libcli11-dev nlohmann-json3-dev
  openfoam openfoam-examples
  python3-numpy python3-matplotlib python3-h5py python3-openvdb python3-vtk9 python3-yaml
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  sudo_cmd=""
  [[ $(id -u) -ne 0 ]] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -q
  $sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all Debian packages present" >&2
fi

# Real meshes (head.off, man.off, hand.off) from Debian's libcgal-demo; never committed.
meshes="$root/build/data/meshes"
if [[ ! -f "$meshes/head.off" ]]; then
  archive=/usr/share/doc/libcgal-dev/data.tar.gz
  [[ -f $archive ]] || archive=$(dpkg -L libcgal-demo | grep -m1 'data.tar.gz$' || true)
  if [[ -n "$archive" && -f "$archive" ]]; then
    mkdir -p "$root/build/data"
    tar -xzf "$archive" -C "$root/build" data/meshes 2>/dev/null || tar -xzf "$archive" -C "$root/build"
    echo "setup: meshes extracted to $meshes" >&2
  else
    echo "setup: warning: libcgal-demo's data.tar.gz not found; mesh cases unavailable" >&2
  fi
fi

if [[ "${CAPILLARY_SKIP_BUILD:-0}" != 1 ]]; then
  cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$root/build" --parallel "$(nproc)"
fi
