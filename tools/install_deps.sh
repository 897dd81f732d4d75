#!/usr/bin/env bash
# Installs every Debian package the project needs to build, test and plot.
set -euo pipefail
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends \
  build-essential cmake ninja-build ccache pkg-config \
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libboost-iostreams-dev libeigen3-dev \
  libopenvdb-dev libtbb-dev libhdf5-dev \
  libgtest-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev \
  python3 python3-numpy python3-matplotlib python3-h5py \
  liggghts admesh prusa-slicer xvfb xauth paraview python3-paraview strace
