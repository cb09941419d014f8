# widgets/: Qt widgets. handheld/ links the client library and Qt only (no VTK);
# workstation/ adds rendering and VTK's Qt widget.
foreach(child handheld workstation)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
    add_subdirectory(${child})
  endif()
endforeach()
