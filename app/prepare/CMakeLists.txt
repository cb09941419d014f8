# wvc-prepare: CT scan -> study folder (lumen, distance field, centerline, surface). Headless.
if(NOT TARGET wvc_study)
  return()
endif()
add_executable(wvc-prepare main.cxx PrepareOptions.cxx)
target_link_libraries(wvc-prepare PRIVATE wvc_study wvc_core wvc_cli)
