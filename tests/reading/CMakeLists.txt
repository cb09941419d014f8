# Reading completeness: surface elements, marks, missed regions and the reading files (unit),
# and coverage measured from rendered frames against exact truths (render, under xvfb).
if(NOT TARGET wvc_reading)
  return()
endif()
wvc_add_test(NAME test_reading LABEL unit TIMEOUT 120
  SOURCES test_surface_elements.cxx test_missed_regions.cxx test_reading_files.cxx
    test_wall_view_planner.cxx
    ReadingTestMasks.cxx
  LIBS wvc_reading GTest::gtest_main)
target_include_directories(test_reading PRIVATE ${PROJECT_SOURCE_DIR}/reading/src)

if(TARGET wvc_rendering)
  wvc_add_test(NAME test_reading_tube LABEL render TIMEOUT 240
    SOURCES test_reading_tube.cxx TubeVisibilityTruth.cxx ${PROJECT_SOURCE_DIR}/tests/mapper/TubeStudy.cxx
    LIBS wvc_rendering GTest::gtest_main)
  target_include_directories(test_reading_tube PRIVATE ${PROJECT_SOURCE_DIR}/tests/mapper)
  vtk_module_autoinit(TARGETS test_reading_tube MODULES VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2)
endif()

if(TARGET wvc_rendering)
  wvc_add_test(NAME test_reading_kissing LABEL render TIMEOUT 120
    SOURCES test_reading_kissing.cxx KissingLoopStudy.cxx
    LIBS wvc_rendering GTest::gtest_main)
  vtk_module_autoinit(TARGETS test_reading_kissing MODULES VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2)
endif()
