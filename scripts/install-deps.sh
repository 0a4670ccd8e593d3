#!/usr/bin/env bash
# Installs every Debian package GeoText needs to build, test and run (Debian 12 "bookworm").
# Used by the README's two set-up commands and by .ci/run alike.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends \
  build-essential cmake ninja-build pkg-config git ccache \
  libglm-dev libopenmesh-dev libembree-dev libtinygltf-dev nlohmann-json3-dev libstb-dev \
  libfreetype-dev libharfbuzz-dev libfribidi-dev libfontconfig-dev libcgal-dev libgmp-dev libmpfr-dev \
  lib3mf-dev libsvgpp-dev libxml2-dev libboost-dev libtbb-dev \
  libglfw3-dev libimgui-dev libepoxy-dev libgl-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  fonts-liberation2 fonts-dejavu-core fonts-urw-base35 fonts-inter-variable fontconfig \
  xvfb xauth xdotool python3 python3-xlib libgl1-mesa-dri mesa-utils \
  admesh gnuplot python3-numpy python3-fonttools
# Node.js + npm run Khronos' glTF-Validator in the export tests. Some images ship their own
# Node.js (which conflicts with Debian's npm package): only install Debian's when absent.
if ! command -v npm >/dev/null 2>&1; then
  $SUDO apt-get install -y --no-install-recommends nodejs npm
fi
