# Endoscopic view: the distance-field mapper against itself (skipping), VTK's stock mapper,
# depth against the centerline, a baseline PNG, resizes and study changes (run under xvfb).
wvc_add_test(NAME test_mapper_render LABEL render TIMEOUT 240
  SOURCES test_mapper_render.cxx TubeStudy.cxx MapperTestSupport.cxx
  LIBS wvc_rendering VTK::IOImage GTest::gtest_main)
vtk_module_autoinit(TARGETS test_mapper_render MODULES VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2)
wvc_add_test(NAME test_endoscopic_camera LABEL unit
  SOURCES test_endoscopic_camera.cxx TubeStudy.cxx LIBS wvc_rendering GTest::gtest_main)
