#!/usr/bin/env bash
# Installs what wvc needs to build, test and run on Debian bookworm (run as root).
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libvtk9-dev libvtk9-qt-dev libvtk-dicom-dev libgdcm-dev
  qtbase5-dev libqt5opengl5-dev
  libturbojpeg0-dev libjpeg-turbo-progs zlib1g-dev libpng-dev libglm-dev nlohmann-json3-dev libcli11-dev
  libdcmtk-dev dcmtk
  libgtest-dev orthanc curl
  xvfb xauth mesa-utils libgl1-mesa-dri
  haproxy
  clang clang-format libclang-rt-14-dev
  imagemagick python3 python3-pil
  poppler-utils dicom3tools
  libqt5websockets5-dev chromium
)
# The browser tests drive Debian's chromium with puppeteer-core from npm (scripts/web-test-deps.sh);
# Node and npm come from Debian unless an npm is already there (another Node install).
if ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "installing: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
# The orthanc package starts a system-wide Orthanc where systemd runs. wvc's tests and bench
# start their own on free ports; the service this script just installed is not wanted.
if [[ " ${missing[*]} " == *" orthanc "* ]] && [ -d /run/systemd/system ]; then
  $SUDO systemctl disable --now orthanc >/dev/null 2>&1 || true
fi
