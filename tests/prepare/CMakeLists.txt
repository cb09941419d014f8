# Preparation: lumen segmentation, surface, study folder, pipeline (unit) and wvc-prepare (app).
if(NOT TARGET wvc_study)
  return()
endif()
add_library(wvc_prepare_test_support STATIC SyntheticCt.cxx PrepareTestSupport.cxx)
target_include_directories(wvc_prepare_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wvc_prepare_test_support PUBLIC wvc_study wvc_core)

wvc_add_test(NAME test_prepare_segmenter LABEL unit TIMEOUT 60
  SOURCES test_lumen_segmenter.cxx
  LIBS wvc_prepare_test_support wvc_study GTest::gtest_main)
wvc_add_test(NAME test_prepare_study_folder LABEL unit TIMEOUT 60
  SOURCES test_study_folder.cxx
  LIBS wvc_prepare_test_support wvc_study GTest::gtest_main)
if(WVC_SANITIZE STREQUAL "address")
  # VTK's XML writer leaks on a failed write (tests/sanitizers/lsan.supp). VTK is built
  # without frame pointers, so the fast unwinder stops in libvtkIOXML before the function the
  # suppression names: this test (it renders nothing) unwinds each allocation in full.
  set_property(TEST test_prepare_study_folder APPEND PROPERTY ENVIRONMENT_MODIFICATION
    "ASAN_OPTIONS=string_append::fast_unwind_on_malloc=0")
endif()
if(TARGET wvc_phantom)
  wvc_add_test(NAME test_prepare_app LABEL app TIMEOUT 240
    SOURCES test_prepare_app.cxx
    LIBS wvc_prepare_test_support nlohmann_json::nlohmann_json GTest::gtest_main)
  wvc_add_test(NAME test_prepare_accuracy LABEL app TIMEOUT 180
    SOURCES test_prepare_accuracy.cxx
    LIBS wvc_prepare_test_support wvc_phantom wvc_study GTest::gtest_main)
endif()
if(TARGET wvc_phantom)
  # Each hard case of real anatomy (wvc-phantom options) and the real colon model, scored.
  wvc_add_test(NAME test_prepare_hard_cases LABEL app TIMEOUT 600
    SOURCES test_prepare_hard_cases.cxx
    LIBS wvc_prepare_test_support wvc_phantom wvc_study nlohmann_json::nlohmann_json
    GTest::gtest_main)
endif()
