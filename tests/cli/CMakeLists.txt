wvc_add_test(NAME test_command_line LABEL unit SOURCES test_command_line.cxx
  LIBS wvc_cli GTest::gtest_main)

# Each program's options parsed by its own parse function (the program's sources compiled in).
if(TARGET wvc_client AND TARGET wvc_phantom AND TARGET wvc-bench)
  wvc_add_test(NAME test_program_options LABEL unit TIMEOUT 60
    SOURCES test_prepare_options.cxx test_render_options.cxx test_server_options.cxx
      test_headless_options.cxx test_bench_options.cxx
      ${CMAKE_SOURCE_DIR}/app/prepare/PrepareOptions.cxx
      ${CMAKE_SOURCE_DIR}/app/render/RenderOptions.cxx
      ${CMAKE_SOURCE_DIR}/app/server/ServerOptions.cxx
      ${CMAKE_SOURCE_DIR}/app/client/HeadlessOptions.cxx
      ${CMAKE_SOURCE_DIR}/bench/BenchOptions.cxx ${CMAKE_SOURCE_DIR}/bench/PaperBenchLink.cxx
    LIBS wvc_cli wvc_client wvc_protocol wvc_codecs wvc_phantom wvc_rendering Qt5::Core
      Qt5::Network GTest::gtest_main)
  target_include_directories(test_program_options PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_SOURCE_DIR}/app/prepare ${CMAKE_SOURCE_DIR}/app/render
    ${CMAKE_SOURCE_DIR}/app/server ${CMAKE_SOURCE_DIR}/app/client ${CMAKE_SOURCE_DIR}/bench)
endif()

# Every program run for real with --help and with a bad command line.
set(wvc_programs wvc-prepare wvc-render wvc-server wvc-client wvc-workstation wvc-bench
  wvc-phantom wvc-pacs)
set(wvc_all_programs TRUE)
foreach(p IN LISTS wvc_programs)
  if(NOT TARGET ${p})
    set(wvc_all_programs FALSE)
  endif()
endforeach()
if(wvc_all_programs)
  wvc_add_test(NAME test_program_command_lines LABEL app TIMEOUT 120
    SOURCES test_program_command_lines.cxx LIBS GTest::gtest_main)
  add_dependencies(test_program_command_lines ${wvc_programs})
endif()
