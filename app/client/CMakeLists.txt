# wvc-client: the handheld viewer. `--headless` runs the scripted client (tests, benchmarks)
# on the same wvc_client library as the GUI; the GUI mode comes with the handheld issue.
add_executable(wvc-client main.cxx HeadlessOptions.cxx HeadlessClient.cxx FrameSaver.cxx
  HandheldApp.cxx)
set_target_properties(wvc-client PROPERTIES AUTOMOC ON)
target_link_libraries(wvc-client PRIVATE wvc_client wvc_widgets_handheld wvc_cli Qt5::Widgets
  Qt5::Gui Qt5::Network)
