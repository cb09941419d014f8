# bench/: wvc-bench, one executable; each *Bench.cxx registers a subcommand (BenchRegistry.h).
# Benchmarks print figures measured side by side in one run; they are not tests.
file(GLOB WVC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cxx)
add_executable(wvc-bench ${WVC_BENCH_SOURCES})
target_include_directories(wvc-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Each bench file is a program of its own with its own file-local helpers (same names in
# several files): compiled one by one also in unity builds (scripts/build.sh).
set_target_properties(wvc-bench PROPERTIES UNITY_BUILD OFF)
# Link every library that exists; a bench file uses what it needs.
foreach(lib wvc_study wvc_corrections wvc_phantom wvc_rendering wvc_codecs wvc_protocol wvc_client
    wvc_server wvc_local_orthanc wvc_cli)
  if(TARGET ${lib})
    target_link_libraries(wvc-bench PRIVATE ${lib})
  endif()
endforeach()
# Qt Gui draws the paper benchmark's plots (offscreen QGuiApplication).
target_link_libraries(wvc-bench PRIVATE wvc_core wvc_cli nlohmann_json::nlohmann_json
  Threads::Threads Qt5::Gui)
# `wvc-bench web`: the browser side's script and the puppeteer-core folder of the web tests.
target_compile_definitions(wvc-bench PRIVATE
  WVC_WEB_BENCH_SCRIPT="${CMAKE_SOURCE_DIR}/bench/WebBenchBrowser.mjs"
  WVC_WEB_NODE_DEFAULT="${CMAKE_BINARY_DIR}/web-node")
