# Rendering tests (label render) and the wvc-render CLI test (label app).
if(NOT TARGET wvc_rendering)
  return()
endif()

# Fixture `small_study`: <build>/test-data/small-study, the small phantom (seed 1) prepared
# by wvc-phantom and wvc-prepare. Tests that read it: FIXTURES_REQUIRED small_study.
if(TARGET wvc-phantom AND TARGET wvc-prepare)
  add_test(NAME render_small_study_setup
    COMMAND ${CMAKE_COMMAND} -DPHANTOM=$<TARGET_FILE:wvc-phantom>
      -DPREPARE=$<TARGET_FILE:wvc-prepare> -DDATA=${CMAKE_BINARY_DIR}/test-data
      -P ${CMAKE_CURRENT_SOURCE_DIR}/MakeSmallStudy.cmake)
  set_tests_properties(render_small_study_setup PROPERTIES FIXTURES_SETUP small_study
    LABELS "render;app" TIMEOUT 300)
  # `medium_study`: the medium phantom (1.4 mm voxels, where its 6-10 mm polyps are resolved)
  # for the 2D/3D correlation acceptance; `dicom_study`: the small phantom as a DICOM series,
  # prepared from the folder (a study that remembers its source's identifiers).
  add_test(NAME render_medium_study_setup
    COMMAND ${CMAKE_COMMAND} -DPHANTOM=$<TARGET_FILE:wvc-phantom>
      -DPREPARE=$<TARGET_FILE:wvc-prepare> -DDATA=${CMAKE_BINARY_DIR}/test-data -DSIZE=medium
      -DNAME=medium -P ${CMAKE_CURRENT_SOURCE_DIR}/MakePhantomStudy.cmake)
  set_tests_properties(render_medium_study_setup PROPERTIES FIXTURES_SETUP medium_study
    LABELS "render;app" TIMEOUT 300)
  # `low_dose_study` and `thick_slice_study`: the medium phantom of the same seed with
  # --noise 60 and with --slice-mm 2.5, and their noiseless thin-slice reference
  # `clean_reference_study` (--noise 0) (wall smoothing).
  foreach(artefact IN ITEMS "low_dose=--noise 60" "thick_slice=--slice-mm 2.5"
                            "clean_reference=--noise 0")
    string(REPLACE "=" ";" artefact "${artefact}")
    list(GET artefact 0 name)
    list(GET artefact 1 args)
    add_test(NAME render_${name}_study_setup
      COMMAND ${CMAKE_COMMAND} -DPHANTOM=$<TARGET_FILE:wvc-phantom>
        -DPREPARE=$<TARGET_FILE:wvc-prepare> -DDATA=${CMAKE_BINARY_DIR}/test-data -DSIZE=medium
        -DNAME=${name} "-DARTEFACTS=${args}" -P ${CMAKE_CURRENT_SOURCE_DIR}/MakePhantomStudy.cmake)
    set_tests_properties(render_${name}_study_setup PROPERTIES FIXTURES_SETUP ${name}_study
      LABELS "render" TIMEOUT 300)
  endforeach()
  add_test(NAME render_dicom_study_setup
    COMMAND ${CMAKE_COMMAND} -DPHANTOM=$<TARGET_FILE:wvc-phantom>
      -DPREPARE=$<TARGET_FILE:wvc-prepare> -DDATA=${CMAKE_BINARY_DIR}/test-data -DSIZE=small
      -DNAME=dicom -DDICOM=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/MakePhantomStudy.cmake)
  set_tests_properties(render_dicom_study_setup PROPERTIES FIXTURES_SETUP dicom_study
    LABELS "render;app" TIMEOUT 300)
endif()

add_library(wvc_render_test_support STATIC RenderTestSupport.cxx SyntheticStudy.cxx)
target_include_directories(wvc_render_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wvc_render_test_support PUBLIC wvc_rendering wvc_study VTK::FiltersCore)

set(render_tests test_render_geometry test_render_compose test_render_baselines)
foreach(t IN LISTS render_tests)
  wvc_add_test(NAME ${t} LABEL render SOURCES ${t}.cxx
    LIBS wvc_render_test_support nlohmann_json::nlohmann_json GTest::gtest_main TIMEOUT 120)
  set_tests_properties(${t} PROPERTIES FIXTURES_REQUIRED small_study)
endforeach()

wvc_add_test(NAME test_render_picking LABEL render SOURCES test_render_picking.cxx
  LIBS wvc_render_test_support nlohmann_json::nlohmann_json GTest::gtest_main TIMEOUT 120)
set_tests_properties(test_render_picking PROPERTIES FIXTURES_REQUIRED medium_study)

# Wall smoothing against the low-dose and thick-slice phantoms (reference: clean_reference).
wvc_add_test(NAME test_wall_smoothing_render LABEL render
  SOURCES test_wall_smoothing_render.cxx WallSmoothingProbe.cxx
  LIBS wvc_render_test_support nlohmann_json::nlohmann_json GTest::gtest_main TIMEOUT 600)
set_tests_properties(test_wall_smoothing_render PROPERTIES
  FIXTURES_REQUIRED "low_dose_study;thick_slice_study;clean_reference_study")
wvc_add_test(NAME test_render_depth LABEL render
  SOURCES test_render_depth.cxx WallSmoothingProbe.cxx
  LIBS wvc_render_test_support GTest::gtest_main TIMEOUT 120)
wvc_add_test(NAME test_wall_smoothing LABEL unit SOURCES test_wall_smoothing.cxx
  LIBS wvc_rendering GTest::gtest_main TIMEOUT 120)

wvc_add_test(NAME test_overlay_painter LABEL unit SOURCES test_overlay_painter.cxx
  LIBS wvc_rendering GTest::gtest_main TIMEOUT 60)

if(TARGET wvc-render)
  wvc_add_test(NAME test_wvc_render_cli LABEL app SOURCES test_wvc_render_cli.cxx
    LIBS wvc_render_test_support nlohmann_json::nlohmann_json GTest::gtest_main TIMEOUT 120)
  set_tests_properties(test_wvc_render_cli PROPERTIES FIXTURES_REQUIRED small_study)
  add_dependencies(test_wvc_render_cli wvc-render)
endif()

if(TARGET wvc-review)
  wvc_add_test(NAME test_wvc_review_cli LABEL app SOURCES test_wvc_review_cli.cxx
    LIBS wvc_render_test_support nlohmann_json::nlohmann_json GTest::gtest_main TIMEOUT 300)
  set_tests_properties(test_wvc_review_cli PROPERTIES FIXTURES_REQUIRED small_study)
  add_dependencies(test_wvc_review_cli wvc-review)
endif()
