#!/usr/bin/env bash
# Installs every Debian 12 package ToonAlgo needs to build, test and run its demo.
# A no-op when all are present; otherwise runs `apt-get update` first, then installs what is missing.
set -euo pipefail
packages=(
    cmake ninja-build g++ make pkg-config git
    extra-cmake-modules qt6-base-dev
    libeigen3-dev libboost-graph-dev
    libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libpng-dev
    libpugixml-dev nlohmann-json3-dev libnanoflann-dev
    libgif-dev librsvg2-bin inkscape
    libzip-dev python3-dev pybind11-dev
)
# --with-krita: also Krita 5 and its Python (the real-host tests of the Krita adapter; about 700 MB).
if [ "${1:-}" = "--with-krita" ]; then
    packages+=(krita python3-pyqt5 python3-sip xvfb xauth)
fi
# --with-slurm: also Slurm and munge (the batch back end's real-cluster test, scripts/test-slurm.sh).
if [ "${1:-}" = "--with-slurm" ]; then
    packages+=(slurm-wlm munge)
fi
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
    exit 0
fi
echo "installing: ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
