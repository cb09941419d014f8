#!/usr/bin/env bash
# puppeteer-core for the browser tests and `wvc-bench web`, pinned, into a folder outside the
# source tree (default: build/web-node; the ctest fixture web_deps passes its own). Drives
# Debian's chromium (scripts/install-deps.sh); it downloads no browser of its own.
# 24.9.0 is the last line that runs on Debian bookworm's Node 18 (25.x needs Node 22).
set -euo pipefail
folder=${1:-build/web-node}
version=24.9.0
if [ -f "$folder/node_modules/puppeteer-core/package.json" ] &&
  grep -q "\"version\": \"$version\"" "$folder/node_modules/puppeteer-core/package.json"; then
  exit 0
fi
mkdir -p "$folder"
[ -f "$folder/package.json" ] || echo '{"private": true}' >"$folder/package.json"
PUPPETEER_SKIP_DOWNLOAD=1 npm install --prefix "$folder" --no-audit --no-fund --silent \
  "puppeteer-core@$version"
