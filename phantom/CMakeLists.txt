# wvc_phantom: synthetic CT colonography phantoms with ground truth, and voxelization of a
# real colon surface into a phantom CT. Uses core and VTK (data model, imaging, NIfTI IO,
# polydata-to-stencil, vtk-dicom for the DICOM series); it does not need wvc_study.
file(GLOB WVC_PHANTOM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cxx)
if(WVC_PHANTOM_SOURCES)
  add_library(wvc_phantom STATIC ${WVC_PHANTOM_SOURCES})
  target_include_directories(wvc_phantom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(wvc_phantom PUBLIC wvc_core
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonMath
    VTK::ImagingCore VTK::ImagingStencil VTK::IOImage VTK::IOLegacy VTK::IOXML
    VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling
    PRIVATE VTK::DICOM nlohmann_json::nlohmann_json ZLIB::ZLIB Threads::Threads)
endif()
