# Endoscopic view: the distance-field mapper against itself (skipping), VTK's stock mapper,
# depth against the centerline, a baseline PNG, resizes and study changes (run under xvfb).
wvc_add_test(NAME test_mapper_render LABEL render TIMEOUT 240
  SOURCES test_mapper_render.cxx TubeStudy.cxx MapperTestSupport.cxx
  LIBS wvc_rendering VTK::IOImage GTest::gtest_main)
vtk_module_autoinit(TARGETS test_mapper_render MODULES VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2)
wvc_add_test(NAME test_endoscopic_camera LABEL unit
  SOURCES test_endoscopic_camera.cxx TubeStudy.cxx LIBS wvc_rendering GTest::gtest_main)

# Agreement tests on a small phantom study made by the real programs (a ctest fixture).
if(TARGET wvc-phantom AND TARGET wvc-prepare)
  set(MAPPER_PHANTOM_DIR ${CMAKE_BINARY_DIR}/test-tmp/mapper-phantom)
  add_test(NAME test_mapper_phantom_prepare COMMAND sh -c
    "mkdir -p '${MAPPER_PHANTOM_DIR}' && '$<TARGET_FILE:wvc-phantom>' -o '${MAPPER_PHANTOM_DIR}/ct.nii.gz' --size small && '$<TARGET_FILE:wvc-prepare>' '${MAPPER_PHANTOM_DIR}/ct.nii.gz' -o '${MAPPER_PHANTOM_DIR}/study' --force")
  set_tests_properties(test_mapper_phantom_prepare PROPERTIES LABELS render TIMEOUT 120
    FIXTURES_SETUP mapper_phantom_study)
  wvc_add_test(NAME test_mapper_phantom LABEL render TIMEOUT 240
    SOURCES test_mapper_phantom.cxx MapperTestSupport.cxx
    LIBS wvc_rendering VTK::IOImage GTest::gtest_main)
  vtk_module_autoinit(TARGETS test_mapper_phantom MODULES VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2)
  set_property(TEST test_mapper_phantom APPEND PROPERTY
    ENVIRONMENT "WVC_MAPPER_PHANTOM_STUDY=${MAPPER_PHANTOM_DIR}/study")
  set_tests_properties(test_mapper_phantom PROPERTIES FIXTURES_REQUIRED mapper_phantom_study)
endif()

# The CT gradient texture's packed central differences (a private class of wvc_rendering).
wvc_add_test(NAME test_ct_gradient_texels LABEL unit
  SOURCES test_ct_gradient_texels.cxx LIBS wvc_rendering GTest::gtest_main)
target_include_directories(test_ct_gradient_texels PRIVATE ${PROJECT_SOURCE_DIR}/rendering/src)
