# wvc-render: snapshot export of any view or the composed frame as PNG files.
if(NOT TARGET wvc_rendering OR NOT TARGET wvc_study)
  return()
endif()
add_executable(wvc-render main.cxx RenderOptions.cxx)
target_link_libraries(wvc-render PRIVATE wvc_rendering wvc_study wvc_core wvc_cli)
