# Geometry of preparation: distance field and centerline (unit tests, quick).
if(NOT TARGET wvc_study)
  return()
endif()
wvc_add_test(NAME test_distance_field LABEL unit TIMEOUT 60
  SOURCES test_distance_field.cxx LIBS wvc_study GTest::gtest_main)
wvc_add_test(NAME test_centerline LABEL unit TIMEOUT 60
  SOURCES test_centerline.cxx LIBS wvc_study GTest::gtest_main)
