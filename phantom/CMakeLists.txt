# wvc_phantom: synthetic CT colonography phantoms with ground truth, and voxelization of a
# real colon surface into a phantom CT. Uses study (for the volume types) and VTK.
file(GLOB WVC_PHANTOM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cxx)
if(WVC_PHANTOM_SOURCES)
  add_library(wvc_phantom STATIC ${WVC_PHANTOM_SOURCES})
  target_include_directories(wvc_phantom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(wvc_phantom PUBLIC wvc_study wvc_core
    PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
endif()
