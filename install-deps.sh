#!/usr/bin/env bash
# Installs curvesmooth's build and test dependencies from Debian's packages (run as root).
# The python3-* packages are for the Python module (python/) and its tests, Dask's included.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake clang libclang-rt-14-dev libomp-dev \
  libopencv-dev libcgal-dev libeigen3-dev libgmp-dev libmpfr-dev libboost-dev \
  libpng-dev zlib1g-dev libdeflate-dev pkg-config libtiff-dev libjpeg62-turbo-dev catch2 libcli11-dev nlohmann-json3-dev libtbb-dev potrace \
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-dask python3-distributed >/dev/null
