#!/usr/bin/env bash
# Installs everything camera-editor needs to build, run and test, from Debian's archive only.
# Idempotent: packages already present are left as they are.
set -euo pipefail
PKGS=(
  build-essential cmake ninja-build pkg-config
  libglfw3-dev libglm-dev nlohmann-json3-dev doctest-dev libstb-dev fonts-dejavu-core
  libbenchmark-dev libtinygltf-dev libboost-dev ffmpeg libdeflate-dev libmeshoptimizer-dev
  xvfb xauth xdotool libgl1-mesa-dri x11-utils python3
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest
  clang-14 libclang-rt-14-dev
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: installed ${missing[*]}"
