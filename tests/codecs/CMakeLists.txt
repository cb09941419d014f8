# tests/codecs: the image codecs, overlay payload, PSNR and RGB565 helpers (wvc_codecs).
wvc_add_test(NAME test_codecs LABEL unit TIMEOUT 120
  SOURCES TestFrames.cxx test_codec_roundtrip.cxx test_codec_hostile.cxx
          test_image_quality.cxx test_overlay_codec.cxx test_jpeg_djpeg.cxx
  LIBS wvc_codecs GTest::gtest_main)

# Seed corpus for the decoder fuzz target: valid payloads of every codec (g++ build).
add_executable(make_codec_seeds make_codec_seeds.cxx)
target_link_libraries(make_codec_seeds PRIVATE wvc_codecs)

# fuzz_codec_decoders: libFuzzer on the eight image decoders and the overlay decoder, built
# with Debian's clang++ (-fsanitize=fuzzer,address,undefined) by a custom command since the
# main build uses g++; runs 20 s in the suite. Skipped when clang++ cannot link libFuzzer.
find_program(WVC_CODECS_CLANGXX NAMES clang++-14 clang++)
if(WVC_CODECS_CLANGXX)
  set(probe ${CMAKE_CURRENT_BINARY_DIR}/fuzz-probe)
  file(MAKE_DIRECTORY ${probe})
  file(WRITE ${probe}/probe.cxx "#include <cstdint>\n#include <cstddef>\n"
    "extern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
  execute_process(COMMAND ${WVC_CODECS_CLANGXX} -fsanitize=fuzzer,address,undefined
    ${probe}/probe.cxx -o ${probe}/probe RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_QUIET)
endif()
if(WVC_CODECS_CLANGXX AND probe_result EQUAL 0)
  get_target_property(codecs_dir wvc_codecs SOURCE_DIR)
  get_target_property(core_dir wvc_core SOURCE_DIR)
  file(GLOB codec_sources ${codecs_dir}/src/*.cxx)
  set(fuzz_sources ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_codec_decoders.cxx ${codec_sources}
    ${core_dir}/src/AtomicFile.cxx)
  set(fuzzer ${CMAKE_BINARY_DIR}/tests/fuzz_codec_decoders)
  add_custom_command(OUTPUT ${fuzzer}
    COMMAND ${WVC_CODECS_CLANGXX} -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=undefined -I${codecs_dir}/include -I${codecs_dir}/src
            -I${core_dir}/include ${fuzz_sources} ${PNG_LIBRARIES} ${ZLIB_LIBRARIES}
            ${TURBOJPEG_LINK_LIBRARIES} -o ${fuzzer}
    DEPENDS ${fuzz_sources}
    COMMENT "Building fuzz_codec_decoders with ${WVC_CODECS_CLANGXX}"
    VERBATIM)
  set(seeds ${CMAKE_CURRENT_BINARY_DIR}/codec-seeds)
  add_custom_command(OUTPUT ${seeds}/seed-overlays
    COMMAND make_codec_seeds ${seeds}
    DEPENDS make_codec_seeds
    COMMENT "Writing the codec fuzz seed corpus")
  add_custom_target(fuzz_codec_decoders_build ALL DEPENDS ${fuzzer} ${seeds}/seed-overlays)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/codec-fuzz-corpus)
  add_test(NAME fuzz_codec_decoders
    COMMAND sh -c "mkdir -p '${work}' && exec '${fuzzer}' -max_total_time=20 -rss_limit_mb=2048 -print_final_stats=1 '${work}' '${seeds}'")
  set_tests_properties(fuzz_codec_decoders PROPERTIES LABELS unit TIMEOUT 120)
else()
  message(STATUS "codecs: clang++ with libFuzzer not found, fuzz_codec_decoders not built")
endif()
