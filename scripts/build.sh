#!/usr/bin/env bash
# Configures and builds wvc into ${WVC_BUILD_DIR:-build} (Release).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${WVC_BUILD_DIR:-build}
if [ ! -f "$build/build.ninja" ]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j "$(nproc)"
