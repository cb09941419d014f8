# wvc_findings: the radiologist's findings of a study (polyps, masses, bookmarks...), their
# C-RADS category from size, the colon segment from the position along the centerline, and
# STUDY/findings.json (atomic on every change, undo/redo). Plain C++17: no VTK, no Qt.
add_library(wvc_findings STATIC
  src/Finding.cxx
  src/CRads.cxx
  src/ColonSegmentEstimator.cxx
  src/FindingsFile.cxx
  src/FindingsStore.cxx
  src/FileLock.cxx)
target_include_directories(wvc_findings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(wvc_findings PUBLIC wvc_core PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(wvc_findings PROPERTIES POSITION_INDEPENDENT_CODE ON)
