#!/usr/bin/env bash
# Installs curvesmooth's build and test dependencies from Debian's packages (run as root).
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake \
  libopencv-dev libcgal-dev libeigen3-dev libgmp-dev libmpfr-dev libboost-dev \
  catch2 libcli11-dev nlohmann-json3-dev libtbb-dev >/dev/null
