# wvc_protocol: the remote protocol's messages, encoder and incremental parser with hard
# limits (docs/PROTOCOL.md). Plain C++17 on wvc_core only (no Qt, no VTK), so the libFuzzer
# target in tests/fuzz can compile these sources with clang.
set(WVC_PROTOCOL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/DragPositions.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/src/FieldChecks.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/src/MessageEncoder.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/src/MessageParser.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/src/Messages.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/src/PayloadDecoder.cxx
  ${CMAKE_CURRENT_SOURCE_DIR}/src/Wire.cxx)
set(WVC_PROTOCOL_SOURCES ${WVC_PROTOCOL_SOURCES} CACHE INTERNAL "wvc_protocol sources")
set(WVC_PROTOCOL_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include CACHE INTERNAL "")
add_library(wvc_protocol STATIC ${WVC_PROTOCOL_SOURCES})
target_include_directories(wvc_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(wvc_protocol PUBLIC wvc_core)
target_compile_features(wvc_protocol PUBLIC cxx_std_17)
set_target_properties(wvc_protocol PROPERTIES POSITION_INDEPENDENT_CODE ON)
