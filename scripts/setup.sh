#!/usr/bin/env bash
# Set up permeate on Debian 12: install the Debian packages it needs (only
# those missing, so a second run is quick), configure a Release build in
# build/, and build with both cores.
#
#   scripts/setup.sh              install, configure, build
#   BUILD_DIR=other scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ make                # tool chain
  libdeal.ii-dev                # deal.II 9.4 with MPI, p4est, Trilinos, PETSc, HDF5
  libeigen3-dev                 # DEM core
  libmumps-dev libsuitesparse-dev  # MUMPS and UMFPACK through their C interfaces
  libopenblas0-serial           # optimised BLAS for MUMPS/UMFPACK (single-threaded:
                                # deterministic; factorisations 2x faster than
                                # the reference BLAS)
  openmpi-bin                   # mpirun
  numdiff                       # regression comparisons in the tests
  python3 python3-numpy python3-matplotlib   # test drivers and figures
  python3-meshio                # VTU reader of the tests and scripts
  ccache
  gmsh                          # meshes of the body-fitted particle reference
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

BUILD_DIR=${BUILD_DIR:-build}
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$BUILD_DIR" -j 2
echo "setup: built $BUILD_DIR/permeate"
