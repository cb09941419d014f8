#!/usr/bin/env bash
# Configures and builds wvc into ${WVC_BUILD_DIR:-build} (Release).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${WVC_BUILD_DIR:-build}
if [ ! -f "$build/build.ninja" ]; then
  # A unity build: the sources of each target compiled up to 8 at a time as one unit, so
  # that VTK's, Qt's, CLI11's and nlohmann's headers are parsed once per unit, not once per
  # file (CI builds from scratch on two cores; docs/BENCHMARKS.md, "build" has the figures).
  # So the file-local names of one target's files must differ (two files of a target that
  # define the same helper in an anonymous namespace do not compile here); wvc-bench, a
  # program per file, opts out.
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON
fi
cmake --build "$build" -j "$(nproc)"
