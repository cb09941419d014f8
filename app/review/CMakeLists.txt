# wvc-review: the headless review of a study's reading completeness (coverage.json, the
# overview with the unseen wall). Needs a display, like wvc-render.
if(NOT TARGET wvc_rendering OR NOT TARGET wvc_cli)
  return()
endif()
add_executable(wvc-review main.cxx ReviewOptions.cxx ReviewFlight.cxx)
target_link_libraries(wvc-review PRIVATE wvc_rendering wvc_reading wvc_study wvc_cli wvc_core
  nlohmann_json::nlohmann_json)
