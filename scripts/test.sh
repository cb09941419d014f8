#!/usr/bin/env bash
# The whole test suite: installs what it needs, builds, checks formatting, runs ctest under
# Xvfb (labels: unit, render, remote, app, pacs). Extra arguments go to ctest (e.g. -L unit).
# It starts nothing itself: the pacs tests start a real Orthanc on 127.0.0.1 and stop it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/check-format.sh
bash scripts/build.sh
build=${WVC_BUILD_DIR:-build}
cd "$build"
xvfb-run -a -s '-screen 0 1280x1024x24' ctest --output-on-failure -j 2 "$@"
