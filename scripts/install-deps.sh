#!/usr/bin/env bash
# Installs the Debian 12 packages FabricQA builds and tests with, skipping those already there.
# Run as root or with sudo available. Prints what it installs.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config ccache git
  qt6-base-dev qt6-base-dev-tools qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  qt6-charts-dev libqt6opengl6-dev qt6-svg-dev qt6-qpa-plugins libqt6sql6-sqlite
  libopencv-dev libopencv-contrib-dev libeigen3-dev libvtk9-dev libgphoto2-dev libsvm-dev
  libsqlite3-dev libssl-dev googletest libgtest-dev
  xvfb xauth libgl1-mesa-dri poppler-utils fonts-dejavu-core
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages are installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
