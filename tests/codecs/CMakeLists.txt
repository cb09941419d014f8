# tests/codecs: the image codecs, overlay payload, PSNR and RGB565 helpers (wvc_codecs).
wvc_add_test(NAME test_codecs LABEL unit TIMEOUT 120
  SOURCES TestFrames.cxx test_codec_roundtrip.cxx test_codec_hostile.cxx
          test_image_quality.cxx test_overlay_codec.cxx test_jpeg_djpeg.cxx
  LIBS wvc_codecs GTest::gtest_main)

# Seed corpus for the decoder fuzz target (checked in under tests/fuzz/corpus; rewrite with
# make_codec_seeds tests/fuzz/corpus/fuzz_codec_decoders).
add_executable(make_codec_seeds make_codec_seeds.cxx)
target_link_libraries(make_codec_seeds PRIVATE wvc_codecs)

# fuzz_codec_decoders: libFuzzer on the eight image decoders and the overlay decoder
# (cmake/WvcFuzzing.cmake).
get_target_property(codecs_dir wvc_codecs SOURCE_DIR)
get_target_property(core_dir wvc_core SOURCE_DIR)
file(GLOB codec_sources ${codecs_dir}/src/*.cxx)
wvc_add_fuzzer(NAME fuzz_codec_decoders LABEL unit
  RUNS 400000 CORPUS ${CMAKE_SOURCE_DIR}/tests/fuzz/corpus/fuzz_codec_decoders
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_codec_decoders.cxx ${codec_sources}
          ${core_dir}/src/AtomicFile.cxx
  INCLUDES ${codecs_dir}/include ${codecs_dir}/src ${core_dir}/include
  LIBS ${PNG_LIBRARIES} ${ZLIB_LIBRARIES} ${TURBOJPEG_LINK_LIBRARIES})
