# Handheld viewer tests (label remote): the real window against a real wvc-server on
# 127.0.0.1 serving the small phantom study; screenshots at VGA and QVGA against baselines.
if(NOT TARGET wvc_widgets_handheld OR NOT TARGET wvc-server)
  return()
endif()
wvc_add_test(NAME test_handheld LABEL remote SOURCES test_handheld.cxx
  LIBS wvc_widgets_handheld wvc_client wvc_codecs Qt5::Test TIMEOUT 300
  ARGS ${CMAKE_BINARY_DIR}/test-data/small-study)
set_tests_properties(test_handheld PROPERTIES FIXTURES_REQUIRED small_study)
add_dependencies(test_handheld wvc-server)
if(TARGET wvc-findings)
  # Findings on a handheld: wvc-findings adds one to a copy of the study, wvc-server draws it
  # on the frames, the window's "Bookmark this view" lands in the copy's findings.json.
  wvc_add_test(NAME test_handheld_findings LABEL remote SOURCES test_handheld_findings.cxx
    LIBS wvc_widgets_handheld wvc_client wvc_findings wvc_rendering Qt5::Test TIMEOUT 180
    ARGS ${CMAKE_BINARY_DIR}/test-data/small-study)
  set_tests_properties(test_handheld_findings PROPERTIES FIXTURES_REQUIRED small_study)
  add_dependencies(test_handheld_findings wvc-server wvc-findings)
endif()
