# tests/fuzz: libFuzzer target for the protocol parser, built with Debian's clang++
# (-fsanitize=fuzzer,address,undefined) by a custom command, since the main build uses g++.
# Registered as ctest fuzz_protocol_parser (label remote, 20 s) only when clang++ and
# libFuzzer work here.
find_program(WVC_CLANGXX NAMES clang++-14 clang++)
if(NOT WVC_CLANGXX)
  message(STATUS "fuzz: no clang++, fuzz_protocol_parser not built")
  return()
endif()

set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/probe)
file(MAKE_DIRECTORY ${probe_dir})
file(WRITE ${probe_dir}/probe.cxx
  "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
execute_process(COMMAND ${WVC_CLANGXX} -fsanitize=fuzzer,address,undefined
                        ${probe_dir}/probe.cxx -o ${probe_dir}/probe
                RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_QUIET)
if(NOT probe_result EQUAL 0)
  message(STATUS "fuzz: ${WVC_CLANGXX} cannot link libFuzzer, fuzz_protocol_parser not built")
  return()
endif()

get_target_property(protocol_sources wvc_protocol SOURCES)
get_target_property(protocol_dir wvc_protocol SOURCE_DIR)
get_target_property(core_dir wvc_core SOURCE_DIR)
set(fuzz_sources ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_protocol_parser.cxx)
foreach(src IN LISTS protocol_sources)
  if(IS_ABSOLUTE ${src})
    list(APPEND fuzz_sources ${src})
  else()
    list(APPEND fuzz_sources ${protocol_dir}/${src})
  endif()
endforeach()
file(GLOB fuzz_headers ${protocol_dir}/include/wvc/protocol/*.h ${protocol_dir}/src/*.h
  ${core_dir}/include/wvc/core/*.h)
set(fuzzer ${CMAKE_BINARY_DIR}/tests/fuzz_protocol_parser)
add_custom_command(OUTPUT ${fuzzer}
  COMMAND ${WVC_CLANGXX} -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined
          -fno-sanitize-recover=undefined -I${protocol_dir}/include -I${protocol_dir}/src
          -I${core_dir}/include ${fuzz_sources} -o ${fuzzer}
  DEPENDS ${fuzz_sources} ${fuzz_headers}
  COMMENT "Building fuzz_protocol_parser with ${WVC_CLANGXX}"
  VERBATIM)

add_executable(make_seed_corpus make_seed_corpus.cxx)
target_link_libraries(make_seed_corpus PRIVATE wvc_protocol)
set(seed_dir ${CMAKE_CURRENT_BINARY_DIR}/seed-corpus)
add_custom_command(OUTPUT ${seed_dir}/client-0
  COMMAND make_seed_corpus ${seed_dir}
  DEPENDS make_seed_corpus
  COMMENT "Writing the protocol fuzz seed corpus")
add_custom_target(fuzz_protocol_parser_build ALL DEPENDS ${fuzzer} ${seed_dir}/client-0)

# New inputs go to a scratch corpus; the seeds stay as generated.
set(work_corpus ${CMAKE_CURRENT_BINARY_DIR}/work-corpus)
add_test(NAME fuzz_protocol_parser
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
          sh -c "mkdir -p '${work_corpus}' && exec '${fuzzer}' -max_total_time=20 -rss_limit_mb=2048 -max_len=70000 -print_final_stats=1 '${work_corpus}' '${seed_dir}'")
set_tests_properties(fuzz_protocol_parser PROPERTIES LABELS remote TIMEOUT 120)
