#!/usr/bin/env bash
# Installs the Debian packages the project needs.
#   tools/install_deps.sh            everything: build, plot and test (tools/test.sh)
#   tools/install_deps.sh --runtime  only what building tpms_dem and tpms_mesh (without the tests)
#                                    and running tools/figures.py need (tools/main_job.sh)
set -euo pipefail
# Compilers and build tools; the linked libraries (CGAL with GMP/MPFR, Boost iostreams for
# OpenVDB, Eigen, OpenVDB, TBB, HDF5) and the header-only ones (CLI11, toml++, nlohmann-json);
# Debian's python3 with what tools/figures.py imports.
runtime=(
  build-essential cmake ninja-build ccache pkg-config
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libboost-iostreams-dev libeigen3-dev
  libopenvdb-dev libtbb-dev libhdf5-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  python3 python3-numpy python3-matplotlib python3-h5py
)
# What only tests/ needs: GoogleTest; LIGGGHTS 3.8.0 and mpirun (the liggghts_* tests and
# tests/liggghts/test_vs_liggghts.cpp); admesh and PrusaSlicer (the STL test); ParaView's pvpython
# (the XDMF test); strace (the spin-wait test); xvfb and xauth (in the list from the start;
# no test calls xvfb-run today).
tests=(
  libgtest-dev
  liggghts mpi-default-bin admesh prusa-slicer xvfb xauth paraview python3-paraview strace
)
case "${1:-}" in
  "") packages=("${runtime[@]}" "${tests[@]}") ;;
  --runtime) packages=("${runtime[@]}") ;;
  *) echo "usage: tools/install_deps.sh [--runtime]" >&2; exit 2 ;;
esac
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${packages[@]}"
