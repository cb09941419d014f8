# wvc-findings: list, add and remove the findings of a study from scripts (and a CAD later).
if(NOT TARGET wvc_study)
  return()
endif()
add_executable(wvc-findings main.cxx FindingsOptions.cxx)
target_link_libraries(wvc-findings PRIVATE wvc_findings wvc_study wvc_core wvc_cli)
