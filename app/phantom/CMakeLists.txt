# wvc-phantom: writes the synthetic CT colonography phantom and its ground truth.
add_executable(wvc-phantom main.cxx)
target_link_libraries(wvc-phantom PRIVATE wvc_phantom wvc_cli)
