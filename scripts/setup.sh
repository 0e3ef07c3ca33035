#!/usr/bin/env bash
# Installs criminowl's build and test dependencies from Debian 12 packages.
# Idempotent: packages already present are not touched; apt-get runs only when one is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang clang-format
  libglm-dev libglfw3-dev catch2 libopenimageio-dev openimageio-tools
  libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libgl-dev
  libcli11-dev glslang-tools libbenchmark-dev
  nlohmann-json3-dev xvfb xauth libimgui-dev python3-matplotlib python3-numpy
  glslang-dev pybind11-dev python3-dev python3-pytest python3-mpmath
  libvulkan-dev mesa-vulkan-drivers spirv-tools vulkan-tools
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
