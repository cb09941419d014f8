#!/usr/bin/env bash
# Runs every libFuzzer target (the list is build/fuzzers.txt, written by cmake) for SECONDS
# each, longer than the few seconds (a fixed seed and count) the test suite gives them:
# scripts/fuzz.sh [SECONDS] (300 by default). Each starts from its checked-in seed corpus
# (tests/fuzz/corpus/NAME) plus what earlier runs found (build/fuzz/NAME/corpus); crash, leak, out-of-memory and timeout
# inputs go to build/fuzz/NAME/. Once a finding is fixed, keep its input as a regression
# test in tests/fuzz/regressions/NAME (ctest NAME_regressions runs each such input once).
# Exits 1 when a target found something.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-300}
build=${WVC_BUILD_DIR:-build}
if [ ! -f "$build/build.ninja" ]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
if [ ! -s "$build/fuzzers.txt" ]; then
  echo "fuzz.sh: no fuzz targets (clang++ with libFuzzer is needed: scripts/install-deps.sh)" >&2
  exit 1
fi
targets=$(awk '{print $1 "_build"}' "$build/fuzzers.txt")
# shellcheck disable=SC2086
cmake --build "$build" --target $targets
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp"
found=()
while read -r name binary corpus options; do
  out="$build/fuzz/$name"
  mkdir -p "$out/corpus"
  echo "fuzz.sh: $name for $seconds s"
  # shellcheck disable=SC2086
  if "$binary" -max_total_time="$seconds" -print_final_stats=1 $options \
      -artifact_prefix="$out/" "$out/corpus" "$corpus" >"$out/log.txt" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$out/log.txt" | grep -o '[0-9]*$' || true)
    echo "fuzz.sh: $name: nothing found (${runs:-?} runs, $(ls "$out/corpus" | wc -l) corpus entries)"
  else
    echo "fuzz.sh: $name FOUND something: $(ls "$out" | grep -E '^(crash|leak|oom|timeout|slow-unit)-' | tr '\n' ' ')(log: $out/log.txt)"
    found+=("$name")
  fi
done <"$build/fuzzers.txt"
if [ ${#found[@]} -gt 0 ]; then
  echo "fuzz.sh: findings in ${found[*]}" >&2
  exit 1
fi
