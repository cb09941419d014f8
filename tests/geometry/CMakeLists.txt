# Geometry of preparation: distance field and centerline (unit tests, quick).
if(NOT TARGET wvc_study)
  return()
endif()
wvc_add_test(NAME test_distance_field LABEL unit TIMEOUT 60
  SOURCES test_distance_field.cxx LIBS wvc_study GTest::gtest_main)
wvc_add_test(NAME test_centerline LABEL unit TIMEOUT 60
  SOURCES test_centerline.cxx LIBS wvc_study GTest::gtest_main)
# Scored against ground truth: only where the phantom library exists.
if(TARGET wvc_phantom)
  wvc_add_test(NAME test_centerline_phantom LABEL unit TIMEOUT 120
    SOURCES test_centerline_phantom.cxx
    LIBS wvc_study wvc_phantom VTK::IOLegacy nlohmann_json::nlohmann_json GTest::gtest_main)
endif()
wvc_add_test(NAME test_distance_field_update LABEL unit TIMEOUT 60
  SOURCES test_distance_field_update.cxx LIBS wvc_study GTest::gtest_main)
