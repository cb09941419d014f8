# wvc_rendering: the distance-field ray-cast mapper and its GLSL, slices, overview, the
# frame composer (implements wvc::FrameSource), navigation camera. study + VTK rendering.
include(${VTK_DIR}/vtkEncodeString.cmake)
file(GLOB WVC_RENDERING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cxx)
file(GLOB WVC_GLSL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glsl/*.glsl)
set(WVC_GLSL_GENERATED)
foreach(glsl IN LISTS WVC_GLSL_SOURCES)
  # glsl/foo.glsl -> <build>/foo.h declaring `extern const char* foo;` (include "foo.h")
  vtk_encode_string(INPUT ${glsl} SOURCE_OUTPUT glsl_src HEADER_OUTPUT glsl_hdr)
  list(APPEND WVC_GLSL_GENERATED ${glsl_src})
endforeach()
if(NOT WVC_RENDERING_SOURCES)
  return()  # nothing written yet
endif()
add_library(wvc_rendering STATIC ${WVC_RENDERING_SOURCES} ${WVC_GLSL_GENERATED})
target_include_directories(wvc_rendering PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(wvc_rendering PUBLIC wvc_reading wvc_study wvc_findings wvc_core
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2
  VTK::RenderingFreeType VTK::RenderingAnnotation VTK::InteractionStyle VTK::ImagingCore
  VTK::FiltersSources VTK::FiltersCore VTK::IOImage VTK::IOXML glm::glm)
vtk_module_autoinit(TARGETS wvc_rendering MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
  VTK::RenderingFreeType VTK::InteractionStyle)
