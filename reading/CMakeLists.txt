# wvc_reading: reading completeness. The colon wall's surface elements (lumen boundary
# voxels), the seen marks per pass, coverage, missed-region patches and the reading files of a
# study folder (reading.json + reading.marks). Plain C++ over study and core: no rendering,
# no widgets, no Qt. The rendering library turns rendered frames into marks through it.
file(GLOB WVC_READING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cxx)
add_library(wvc_reading STATIC ${WVC_READING_SOURCES})
target_include_directories(wvc_reading PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(wvc_reading PUBLIC wvc_study wvc_core glm::glm
  PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB VTK::FiltersCore VTK::CommonDataModel VTK::ImagingGeneral)
