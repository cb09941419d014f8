# tests/phantom: the synthetic phantom, its files, wvc-phantom, and the voxelized real colon.
if(NOT TARGET wvc_phantom)
  return()
endif()
wvc_add_test(NAME test_phantom LABEL unit TIMEOUT 120
  SOURCES test_phantom_anatomy.cxx test_phantom_generate.cxx test_phantom_files.cxx
    test_phantom_artefacts.cxx
  LIBS wvc_phantom GTest::gtest_main)
# The anatomy tests look at the private builder of the colon.
target_include_directories(test_phantom PRIVATE ${CMAKE_SOURCE_DIR}/phantom/src)
if(TARGET wvc-phantom)
  add_dependencies(test_phantom wvc-phantom)
endif()
wvc_add_test(NAME test_phantom_voxelize LABEL unit TIMEOUT 120
  SOURCES test_phantom_voxelize.cxx
  LIBS wvc_phantom VTK::FiltersSources nlohmann_json::nlohmann_json GTest::gtest_main)
# The phantom as a DICOM CT series, read back through the study's volume reader.
if(TARGET wvc_study)
  wvc_add_test(NAME test_phantom_dicom LABEL unit TIMEOUT 120
    SOURCES test_phantom_dicom.cxx
    LIBS wvc_phantom wvc_study GTest::gtest_main)
  if(TARGET wvc-phantom)
    add_dependencies(test_phantom_dicom wvc-phantom)
  endif()
endif()
