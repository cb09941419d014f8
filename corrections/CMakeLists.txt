# wvc_corrections: the radiologist's corrections of a prepared study (regions included or
# excluded, waypoints), kept in STUDY/corrections.json with an undo history, and applied by
# recomputing the distance field, the centerline and the surface without re-segmenting.
# Uses study (the prepared study, its regions and the preparation stages) and core.
add_library(wvc_corrections STATIC
  src/Corrections.cxx src/CorrectionHistory.cxx src/CorrectionsApplier.cxx src/CorrectionsCache.cxx
  src/LumenEditor.cxx)
target_include_directories(wvc_corrections PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(wvc_corrections PUBLIC wvc_study wvc_core
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
