#!/usr/bin/env bash
# The whole test suite: installs what it needs, builds, checks formatting, runs ctest under
# Xvfb (labels: unit, render, remote, app, pacs, web). Extra arguments go to ctest (e.g. -L unit).
# It starts nothing itself: the pacs tests start a real Orthanc on 127.0.0.1 and stop it.
#
#   scripts/test.sh --sanitize address [ctest args]
#       ASan + UBSan (any undefined behaviour aborts) in a build folder of its own
#       (build-asan, or WVC_BUILD_DIR), building only what the labels unit and remote need,
#       and runs those labels.
#   scripts/test.sh --sanitize thread [ctest args]
#       TSan in build-tsan (or WVC_BUILD_DIR): the server and client tests.
#
# Suppressions (third-party code only, each with its reason) are in tests/sanitizers/.
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=""
if [ "${1:-}" = "--sanitize" ]; then
  sanitize=${2:-}
  shift 2 || shift $#
fi
bash scripts/install-deps.sh
bash scripts/check-format.sh
xvfb=(xvfb-run -a -s '-screen 0 1280x1024x24')
if [ -z "$sanitize" ]; then
  bash scripts/build.sh
  cd "${WVC_BUILD_DIR:-build}"
  exec "${xvfb[@]}" ctest --output-on-failure -j 2 "$@"
fi

supp="$PWD/tests/sanitizers"
case "$sanitize" in
address)
  build=${WVC_BUILD_DIR:-build-asan}
  targets=(tests-unit tests-remote)
  select=(-L '^(unit|remote)$')
  ;;
thread)
  build=${WVC_BUILD_DIR:-build-tsan}
  # The server library, the client library and the programs around them: every test that
  # runs the network, command and render threads, or the client's decode thread.
  tsan_tests=(test_server_limits test_server_session test_server_hostile test_server_viewers
    test_client_session test_server_e2e test_server_client_e2e test_server_shutdown
    test_link_faults)
  targets=("${tsan_tests[@]}" wvc-server wvc-client wvc-phantom wvc-prepare)
  select=(-R "^($(IFS='|'; echo "${tsan_tests[*]}"))\$")
  ;;
*)
  echo "usage: scripts/test.sh [--sanitize address|thread] [ctest arguments]" >&2
  exit 2
  ;;
esac
if [ ! -f "$build/build.ninja" ]; then
  # -O1 with line tables: reports name the line; assertions stay on.
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" \
    -DWVC_SANITIZE="$sanitize"
fi
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"
export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
cd "$build"
exec "${xvfb[@]}" ctest --output-on-failure -j 2 "${select[@]}" "$@"
