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
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABEL}" TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "WVC_SHARED_DATA=${WVC_SHARED_DATA};WVC_SOURCE_DIR=${CMAKE_SOURCE_DIR};WVC_BIN_DIR=${CMAKE_BINARY_DIR}/bin;WVC_TEST_TMP=${CMAKE_BINARY_DIR}/test-tmp;XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-config")
endfunction()
