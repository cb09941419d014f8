add_executable(wvc-workstation main.cxx)
target_link_libraries(wvc-workstation PRIVATE wvc_widgets_workstation wvc_cli)
