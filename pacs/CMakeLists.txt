# wvc_pacs: wvc and a PACS over DICOM networking (DCMTK): C-ECHO, C-FIND, C-GET, C-MOVE to
# wvc's own storage SCP, C-STORE; the local cache of retrieved series; dicom:// inputs.
# Public headers hold no DCMTK type. Uses core only (and DCMTK, privately).
file(GLOB WVC_PACS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cxx)
add_library(wvc_pacs STATIC ${WVC_PACS_SOURCES})
target_include_directories(wvc_pacs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(wvc_pacs PUBLIC wvc_core
  PRIVATE DCMTK::dcmnet DCMTK::dcmdata DCMTK::oflog DCMTK::ofstd nlohmann_json::nlohmann_json
  Threads::Threads)
add_subdirectory(local-orthanc)
