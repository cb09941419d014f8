# tests/findings: the findings model, findings.json, undo/redo, kill -9 (unit), and the
# wvc-findings command line (app).
if(NOT TARGET wvc_findings)
  return()
endif()
# A helper that edits findings.json in a loop, printing each id once its write returned; the
# kill -9 test stops it at a random moment.
add_executable(findings_edit_loop findings_edit_loop.cxx)
target_link_libraries(findings_edit_loop PRIVATE wvc_findings)
set_target_properties(findings_edit_loop PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
wvc_add_test(NAME test_findings LABEL unit SOURCES test_findings.cxx
  LIBS wvc_findings GTest::gtest TIMEOUT 60
  ARGS $<TARGET_FILE:findings_edit_loop>)
add_dependencies(test_findings findings_edit_loop)
if(TARGET wvc-findings)
  wvc_add_test(NAME test_wvc_findings_cli LABEL app SOURCES test_wvc_findings_cli.cxx
    LIBS wvc_findings wvc_study nlohmann_json::nlohmann_json GTest::gtest TIMEOUT 60
    ARGS ${CMAKE_BINARY_DIR}/test-data/small-study)
  set_tests_properties(test_wvc_findings_cli PROPERTIES FIXTURES_REQUIRED small_study)
  add_dependencies(test_wvc_findings_cli wvc-findings)
endif()
