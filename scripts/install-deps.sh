#!/usr/bin/env bash
# Installs the build and test dependencies from Debian 12 packages.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends \
  g++ cmake make libeigen3-dev libcli11-dev libfmt-dev nlohmann-json3-dev \
  libgtest-dev libgmock-dev libbenchmark-dev zlib1g-dev libmimalloc-dev python3 python3-numpy python3-meshio \
  pybind11-dev python3-dev \
  pkg-config python3-venv python3-pip python3-setuptools python3-wheel python3-h5py python3-netcdf4 groff-base git
