# wvc_core: plain C++ shared by every library: the project exception, progress/cancel,
# RGB images, overlay vectors, frame layout, atomic file writes. No VTK, no Qt.
add_library(wvc_core STATIC
  src/AtomicFile.cxx
  src/CenterlineStops.cxx
  src/FrameLayout.cxx
  src/NavigationState.cxx)
target_include_directories(wvc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(wvc_core PUBLIC cxx_std_17)
set_target_properties(wvc_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
