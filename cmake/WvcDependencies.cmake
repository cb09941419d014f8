# Every third-party package is found here, once.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc CommonSystem CommonTransforms
  ImagingCore ImagingGeneral ImagingMath ImagingMorphological ImagingStencil ImagingStatistics
  IOImage IOXML IOLegacy IOGeometry
  FiltersCore FiltersGeneral FiltersModeling FiltersSources FiltersGeometry FiltersHybrid
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2 RenderingFreeType
  RenderingAnnotation InteractionStyle InteractionWidgets GUISupportQt)
find_package(DICOM REQUIRED)   # vtk-dicom (Debian libvtk-dicom-dev), decodes through GDCM
find_package(Qt5 5.12 REQUIRED COMPONENTS Core Gui Widgets Network Test Concurrent)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
find_package(glm REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
find_package(nlohmann_json 3 REQUIRED)
find_package(DCMTK REQUIRED CONFIG) # Debian libdcmtk-dev: DICOM networking with a PACS (pacs/)
find_package(CLI11 2 REQUIRED)   # Debian libcli11-dev: every program's options (app/cli)
# Debian libqt5websockets5-dev: the browser viewer's socket (remote/server, --web-port).
find_package(Qt5 5.12 REQUIRED COMPONENTS WebSockets)
