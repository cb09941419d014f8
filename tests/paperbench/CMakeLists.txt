# wvc-bench paper: the link simulator's test (remote) and the --quick smoke test (app).
if(NOT TARGET wvc-bench)
  return()
endif()


wvc_add_test(NAME test_paper_link LABEL remote
  SOURCES test_paper_link.cxx ${CMAKE_SOURCE_DIR}/bench/PaperBenchLink.cxx
  LIBS wvc_core Qt5::Core Qt5::Network GTest::gtest TIMEOUT 60)
target_include_directories(test_paper_link PRIVATE ${CMAKE_SOURCE_DIR}/bench)

# The relay's faults (drop, stall, collapse) between the real wvc-server and a viewer.
if(TARGET wvc-server)
  wvc_add_test(NAME test_link_faults LABEL remote
    SOURCES test_link_faults.cxx ${CMAKE_SOURCE_DIR}/bench/PaperBenchLink.cxx
            ${CMAKE_SOURCE_DIR}/tests/remote/ServerProcess.cxx
    LIBS wvc_client wvc_core Qt5::Core Qt5::Network GTest::gtest TIMEOUT 180)
  target_include_directories(test_link_faults PRIVATE ${CMAKE_SOURCE_DIR}/bench
    ${CMAKE_SOURCE_DIR}/tests/remote)
  set_tests_properties(test_link_faults PROPERTIES FIXTURES_REQUIRED small_study)
  add_dependencies(test_link_faults wvc-server)
endif()

wvc_add_test(NAME test_paper_acceptance LABEL unit
  SOURCES test_paper_acceptance.cxx ${CMAKE_SOURCE_DIR}/bench/PaperBenchAcceptance.cxx
  LIBS wvc_server wvc_client nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(test_paper_acceptance PRIVATE ${CMAKE_SOURCE_DIR}/bench)

if(TARGET wvc_rendering)
  wvc_add_test(NAME test_paper_bench_smoke LABEL app SOURCES test_paper_bench_smoke.cxx
    LIBS nlohmann_json::nlohmann_json GTest::gtest TIMEOUT 300
    ARGS $<TARGET_FILE:wvc-bench> ${CMAKE_BINARY_DIR}/test-data/small-study)
  add_dependencies(test_paper_bench_smoke wvc-bench)
  set_tests_properties(test_paper_bench_smoke PROPERTIES FIXTURES_REQUIRED small_study)
endif()
