cmake_minimum_required(VERSION 3.16)
# C is needed: Debian's VTK pulls in MPI::MPI_C.
project(wvc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(WVC_BUILD_TESTS "Build the test suite" ON)
option(WVC_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra)

# Sanitizer builds (scripts/test.sh --sanitize address|thread) go to build folders of their
# own: "address" is ASan + UBSan (any UB aborts), "thread" is TSan.
set(WVC_SANITIZE "" CACHE STRING "address (ASan+UBSan), thread (TSan) or empty")
if(WVC_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(WVC_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(WVC_SANITIZE)
  message(FATAL_ERROR "WVC_SANITIZE must be address, thread or empty, not ${WVC_SANITIZE}")
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(WvcDependencies)
include(WvcTesting)
include(WvcFuzzing)

# Libraries, lowest first. Who may use whom: docs/ARCHITECTURE.md.
add_subdirectory(core)
add_subdirectory(findings)
add_subdirectory(study)
add_subdirectory(phantom)
add_subdirectory(corrections)
add_subdirectory(pacs)
add_subdirectory(reading)
add_subdirectory(remote)
add_subdirectory(rendering)
add_subdirectory(report)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(bench)
if(WVC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
