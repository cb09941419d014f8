# Workstation tests (label app): the real window under Xvfb on the small phantom study.
if(NOT TARGET wvc_widgets_workstation)
  return()
endif()
wvc_add_test(NAME test_workstation LABEL app SOURCES test_workstation.cxx
  LIBS wvc_widgets_workstation wvc_codecs Qt5::Test TIMEOUT 300
  ARGS ${CMAKE_BINARY_DIR}/test-data/small-study)
set_tests_properties(test_workstation PROPERTIES FIXTURES_REQUIRED small_study)
if(TARGET wvc-client)
  add_dependencies(test_workstation wvc-client)
endif()
if(TARGET wvc-phantom) # the DICOM folder a new user opens first
  add_dependencies(test_workstation wvc-phantom)
endif()
# The correction round trip (include a dropped region, a waypoint, undo) in the real window.
if(TARGET wvc-phantom AND TARGET wvc-prepare)
  wvc_add_test(NAME test_workstation_corrections LABEL app SOURCES test_workstation_corrections.cxx
    LIBS wvc_widgets_workstation Qt5::Test TIMEOUT 400)
  add_dependencies(test_workstation_corrections wvc-phantom wvc-prepare)
endif()
wvc_add_test(NAME test_workstation_findings LABEL app SOURCES test_workstation_findings.cxx
  LIBS wvc_widgets_workstation wvc_client Qt5::Test TIMEOUT 300
  ARGS ${CMAKE_BINARY_DIR}/test-data/medium-study)
set_tests_properties(test_workstation_findings PROPERTIES FIXTURES_REQUIRED medium_study)
if(TARGET wvc-findings)
  add_dependencies(test_workstation_findings wvc-findings)
endif()
