#!/usr/bin/env bash
# The whole test suite: installs what it needs, builds, checks formatting, runs ctest under
# Xvfb (labels: unit, render, remote, app, pacs, web). Extra arguments go to ctest (e.g. -L unit).
# It starts nothing itself: the pacs tests start a real Orthanc on 127.0.0.1 and stop it.
# Without arguments it then runs the ASan+UBSan pass below too (WVC_WITH_ASAN=0 leaves it
# out), after the regular suite so that nothing else runs beside it, in build-asan (or
# WVC_BUILD_DIR-asan); it fails if either fails. CI (.ci/run) runs both: about 9.5 minutes
# more on two cores (docs/BENCHMARKS.md, "sanitizers").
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
supp="$PWD/tests/sanitizers"

# sanitizer_pass address|thread BUILD_DIR [ctest args]: builds what the pass's tests need
# into BUILD_DIR with that sanitizer and runs them.
sanitizer_pass() {
  local kind=$1 build=$2
  shift 2
  local targets select
  case "$kind" in
  address)
    targets=(tests-unit tests-remote)
    select=(-L '^(unit|remote)$')
    ;;
  thread)
    # The server library, the client library and the programs around them: every test that
    # runs the network, command and render threads, or the client's decode thread.
    local tsan_tests=(test_server_limits test_server_session test_server_hostile
      test_server_viewers test_client_session test_server_e2e test_server_client_e2e
      test_server_shutdown test_link_faults)
    targets=("${tsan_tests[@]}" wvc-server wvc-client wvc-phantom wvc-prepare)
    select=(-R "^($(IFS='|'; echo "${tsan_tests[*]}"))\$")
    ;;
  *)
    echo "usage: scripts/test.sh [--sanitize address|thread] [ctest arguments]" >&2
    return 2
    ;;
  esac
  if [ ! -f "$build/build.ninja" ]; then
    # -O1 with line tables: reports name the line; assertions stay on. One unity build
    # (scripts/build.sh says why).
    cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" \
      -DCMAKE_UNITY_BUILD=ON -DWVC_SANITIZE="$kind" || return
  fi
  # (|| return: errexit does not hold inside a function called with ||.)
  cmake --build "$build" -j "$(nproc)" --target "${targets[@]}" || return
  (
    # Programs the tests start take this many times longer to get ready under the sanitizer
    # (tests/remote/ServerProcess.h, scaledMs); what the tests measure is not scaled.
    case "$kind" in
    address) export WVC_TEST_TIME_SCALE=3 ;;
    thread)
      export WVC_TEST_TIME_SCALE=5
      # VTK's SMP tools on std::thread instead of TBB: TBB is not built with TSan, so TSan
      # does not see its workers' joins, and every voxel a worker wrote (the display CT,
      # the surface elements) was a suppressed race report of its own; those reports made
      # wvc-server take over a minute to start. std::thread's joins and locks it sees.
      export VTK_SMP_BACKEND_IN_USE=STDThread
      ;;
    esac
    # A small quarantine (ASan keeps freed memory from reuse for a while, 256 MiB by
    # default): the tests that bound the server's memory then measure the server, not ASan.
    export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1:quarantine_size_mb=16"
    export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
    cd "$build" || exit
    "${xvfb[@]}" ctest --output-on-failure -j 2 "${select[@]}" "$@"
  )
}

if [ -n "$sanitize" ]; then
  case "$sanitize" in
  address) default_build=build-asan ;;
  thread) default_build=build-tsan ;;
  *) default_build=build-$sanitize ;;
  esac
  sanitizer_pass "$sanitize" "${WVC_BUILD_DIR:-$default_build}" "$@"
  exit $?
fi
bash scripts/build.sh
status=0
(cd "${WVC_BUILD_DIR:-build}" && "${xvfb[@]}" ctest --output-on-failure -j 2 "$@") || status=$?
if [ $# -eq 0 ] && [ "${WVC_WITH_ASAN:-1}" = 1 ]; then
  sanitizer_pass address "${WVC_BUILD_DIR:-build}-asan" || status=$?
fi
exit $status
