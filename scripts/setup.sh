#!/usr/bin/env bash
# Installs every Debian 12 package that building, testing and plotting snakesweep need.
# Installs only what is missing; needs root (or sudo) on a fresh machine.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  libbullet-dev libeigen3-dev libhdf5-dev hdf5-tools libfftw3-dev zlib1g-dev
  catch2 libtomlplusplus-dev libcli11-dev libnanoflann-dev libboost-dev
  libopenmpi-dev openmpi-bin
  python3 python3-numpy python3-h5py python3-matplotlib python3-pil python3-pandas python3-xarray python3-junitparser
  python3-dev pybind11-dev python3-setuptools python3-wheel python3-pip python3-venv
  chromium chromium-driver python3-selenium ffmpeg
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "setup: need root to install: ${missing[*]}" >&2; exit 1; fi
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
