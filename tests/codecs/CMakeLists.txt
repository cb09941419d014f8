# tests/codecs: the image codecs, overlay payload, PSNR and RGB565 helpers (wvc_codecs).
wvc_add_test(NAME test_codecs LABEL unit TIMEOUT 120
  SOURCES TestFrames.cxx test_codec_roundtrip.cxx test_codec_hostile.cxx
          test_image_quality.cxx test_overlay_codec.cxx test_jpeg_djpeg.cxx
  LIBS wvc_codecs GTest::gtest_main)
