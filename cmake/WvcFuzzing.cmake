# libFuzzer targets. libFuzzer needs clang and the main build uses g++, so each target is one
# clang++ command over its sources (-fsanitize=fuzzer,address,undefined), linked against the
# system libraries it needs. Each registers two ctests: NAME (RUNS inputs, a few seconds of
# fuzzing from its checked-in seed corpus into an emptied scratch corpus, with a fixed seed
# and a fixed count, not a time, and without ASLR, so that a run repeats exactly on any
# machine under any load: exploring is scripts/fuzz.sh's job) and, when
# tests/fuzz/regressions/NAME holds inputs, NAME_regressions (each input once: every crash a
# fuzzer found stays fixed).
# build/fuzzers.txt lists them for scripts/fuzz.sh. Not built in sanitizer builds (they are
# instrumented already) or where clang++ cannot link libFuzzer.
find_program(WVC_CLANGXX NAMES clang++-14 clang++)
set(WVC_FUZZING OFF)
if(WVC_CLANGXX AND NOT WVC_SANITIZE)
  set(probe_dir ${CMAKE_BINARY_DIR}/fuzz-probe)
  file(MAKE_DIRECTORY ${probe_dir})
  file(WRITE ${probe_dir}/probe.cxx "#include <cstdint>\n#include <cstddef>\n"
    "extern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
  execute_process(COMMAND ${WVC_CLANGXX} -fsanitize=fuzzer,address,undefined
                          ${probe_dir}/probe.cxx -o ${probe_dir}/probe
                  RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_QUIET)
  if(probe_result EQUAL 0)
    set(WVC_FUZZING ON)
  endif()
endif()
if(NOT WVC_FUZZING)
  message(STATUS "fuzz: no clang++ with libFuzzer (or a sanitizer build): no fuzz targets")
endif()
file(WRITE ${CMAKE_BINARY_DIR}/fuzzers.txt "")

# wvc_add_fuzzer(NAME n LABEL l CORPUS dir SOURCES ... [INCLUDES ...] [LIBS ...]
#                RUNS count [MAX_LEN bytes] [RSS_MB mb])
function(wvc_add_fuzzer)
  cmake_parse_arguments(F "" "NAME;LABEL;CORPUS;RUNS;MAX_LEN;RSS_MB" "SOURCES;INCLUDES;LIBS" ${ARGN})
  if(NOT WVC_FUZZING)
    return()
  endif()
  set(out ${CMAKE_BINARY_DIR}/tests/${F_NAME})
  set(includes)
  foreach(dir IN LISTS F_INCLUDES)
    list(APPEND includes -I${dir})
  endforeach()
  add_custom_command(OUTPUT ${out}
    COMMAND ${WVC_CLANGXX} -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=undefined ${includes} ${F_SOURCES} ${F_LIBS} -o ${out}
    DEPENDS ${F_SOURCES}
    COMMENT "Building ${F_NAME} with ${WVC_CLANGXX}"
    VERBATIM COMMAND_EXPAND_LISTS)
  add_custom_target(${F_NAME}_build ALL DEPENDS ${out})
  if(NOT F_RUNS)
    message(FATAL_ERROR "wvc_add_fuzzer(${F_NAME}): RUNS is needed")
  endif()
  if(NOT F_RSS_MB)
    set(F_RSS_MB 2048)
  endif()
  set(options -rss_limit_mb=${F_RSS_MB} -timeout=10) # an input that takes 10 s is a hang
  if(F_MAX_LEN)
    list(APPEND options -max_len=${F_MAX_LEN})
  endif()
  list(JOIN options " " option_text)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${F_NAME}-work)
  set(lsan "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/sanitizers/lsan.supp")
  # Without address-space randomisation where the kernel allows it (setarch -R): libFuzzer's
  # comparison tracing feeds pointer values into its mutations, so with ASLR the same seed
  # and count explored other inputs on each run (3 runs here: 3 coverages, one found a leak).
  set(norandom "if setarch -R true 2>/dev/null; then norandom='setarch -R'; else norandom=; fi")
  add_test(NAME ${F_NAME}
    COMMAND sh -c "${norandom}; rm -rf '${work}' && mkdir -p '${work}' && exec $norandom env ${lsan} '${out}' -seed=1 -runs=${F_RUNS} -print_final_stats=1 ${option_text} '${work}' '${F_CORPUS}'")
  set_tests_properties(${F_NAME} PROPERTIES LABELS "${F_LABEL};fuzz" TIMEOUT 180)
  set(regressions ${CMAKE_SOURCE_DIR}/tests/fuzz/regressions/${F_NAME})
  file(GLOB found ${regressions}/*)
  if(found)
    add_test(NAME ${F_NAME}_regressions
      COMMAND ${CMAKE_COMMAND} -E env ${lsan} ${out} -runs=0 ${options} ${regressions})
    set_tests_properties(${F_NAME}_regressions PROPERTIES LABELS "${F_LABEL};fuzz" TIMEOUT 120)
  endif()
  file(APPEND ${CMAKE_BINARY_DIR}/fuzzers.txt "${F_NAME} ${out} ${F_CORPUS} ${option_text}\n")
endfunction()
