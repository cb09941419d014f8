# remote/codecs: wvc_codecs, the eight image codecs of paper section 7 (raw, zlib, png, jpeg,
# fs, fs-png, ccc, ccc-zlib), the overlay (vector) payload, PSNR and RGB565 helpers.
# Plain C++: no Qt, no VTK, so the handheld client can link it.
file(GLOB WVC_CODECS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cxx)
add_library(wvc_codecs STATIC ${WVC_CODECS_SOURCES})
target_include_directories(wvc_codecs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(wvc_codecs PUBLIC wvc_core PRIVATE ZLIB::ZLIB PNG::PNG PkgConfig::TURBOJPEG)
set_target_properties(wvc_codecs PROPERTIES POSITION_INDEPENDENT_CODE ON)
