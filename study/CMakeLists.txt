# wvc_study: read scans, prepare them (lumen + cleansing, distance field, centerline,
# surface), read and write the study folder. VTK (common, imaging, IO, filters) and vtk-dicom.
file(GLOB WVC_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cxx)
if(NOT WVC_STUDY_SOURCES)
  return()  # nothing written yet
endif()
add_library(wvc_study STATIC ${WVC_STUDY_SOURCES})
target_include_directories(wvc_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(wvc_study PUBLIC wvc_core
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonTransforms
  VTK::ImagingCore VTK::ImagingGeneral VTK::ImagingMorphological VTK::ImagingStencil
  VTK::ImagingMath VTK::ImagingStatistics VTK::IOImage VTK::IOXML VTK::IOLegacy
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling VTK::FiltersGeometry
  VTK::FiltersSources VTK::DICOM
  PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB Threads::Threads)
