#!/usr/bin/env bash
# freerun setup: installs the Debian packages freerun needs, builds, and then
#   bash setup.sh          runs the default case (cases/cavity-re100)
#   bash setup.sh test     runs the test suite (everything but the `slow` label)
#   bash setup.sh build    only builds
# Idempotent and quiet when everything is already present.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$here"
mode="${1:-run}"

packages=(cmake g++ ninja-build pkg-config googletest libgtest-dev
  libeigen3-dev libopenmpi-dev openmpi-bin libmetis-dev libhypre-dev
  libhdf5-openmpi-dev libvtk9-dev libyaml-cpp-dev gmsh libgmsh-dev
  libnanoflann-dev python3-matplotlib python3-numpy clang-format
  openfoam openfoam-examples)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# mpirun as root (CI and these machines run as root)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1

build="$here/build/release"
werror=OFF; [ "${CI:-}" = "true" ] && werror=ON
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFREERUN_WERROR="$werror" >/dev/null
cmake --build "$build" -j "$(nproc)"

case "$mode" in
  build) ;;
  test)
    cd "$build"
    # ctest runs two tests at once on two cores: one OpenMP thread each (hypre and our
    # kernels), so they do not oversubscribe; threading tests set their own counts
    export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
    ctest -LE slow --output-on-failure -j "$(nproc)" --timeout 1200
    ;;
  run)
    "$build/freerun" run cases/cavity-re100/case.yaml
    ;;
  *) echo "usage: bash setup.sh [run|test|build]" >&2; exit 2 ;;
esac
