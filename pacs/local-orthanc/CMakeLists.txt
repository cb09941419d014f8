# wvc_local_orthanc: a real Orthanc started on 127.0.0.1 with free ports, a generated
# configuration and a temporary storage folder, and its REST API; for the pacs tests and
# `wvc-bench pacs`. No program links it.
add_library(wvc_local_orthanc STATIC src/LocalOrthanc.cxx src/OrthancRest.cxx)
target_include_directories(wvc_local_orthanc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(wvc_local_orthanc PUBLIC wvc_pacs wvc_core
  PRIVATE nlohmann_json::nlohmann_json)
