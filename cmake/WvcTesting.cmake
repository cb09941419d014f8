# wvc_add_test(NAME <name> LABEL <unit|render|remote|app> SOURCES ... LIBS ... [TIMEOUT s])
# One test executable per call, registered with ctest under its label.
# Tests that need ../shared/data get WVC_SHARED_DATA in their environment; they skip
# (GTEST_SKIP) with a clear message when the folder is missing. Qt settings (QSettings) live
# in the build folder (XDG_CONFIG_HOME), so checkouts testing side by side on one machine do
# not change each other's.
set(WVC_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Shared test data folder")
function(wvc_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS;ARGS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  set_target_properties(${T_NAME} PROPERTIES AUTOMOC ON)
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS})
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} ${T_ARGS})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  if(WVC_SANITIZE)
    # Sanitizer builds (scripts/test.sh --sanitize) run the same tests several times slower.
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 4")
  endif()
  set_property(GLOBAL APPEND PROPERTY WVC_TESTS_${T_LABEL} ${T_NAME})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABEL}" TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "WVC_SHARED_DATA=${WVC_SHARED_DATA};WVC_SOURCE_DIR=${CMAKE_SOURCE_DIR};WVC_BIN_DIR=${CMAKE_BINARY_DIR}/bin;WVC_TEST_TMP=${CMAKE_BINARY_DIR}/test-tmp;XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-config")
endfunction()

# wvc_add_label_targets(): one target per label, tests-LABEL, building every test of that
# label and the programs the tests and their fixtures run (so that a sanitizer build makes
# only what the labels it runs need). Called once, after every test is added.
function(wvc_add_label_targets)
  foreach(label unit remote render app)
    get_property(tests GLOBAL PROPERTY WVC_TESTS_${label})
    add_custom_target(tests-${label})
    if(tests)
      add_dependencies(tests-${label} ${tests})
    endif()
    # The small_study fixture (tests/render) runs wvc-phantom and wvc-prepare.
    foreach(program wvc-phantom wvc-prepare)
      if(TARGET ${program})
        add_dependencies(tests-${label} ${program})
      endif()
    endforeach()
  endforeach()
endfunction()
