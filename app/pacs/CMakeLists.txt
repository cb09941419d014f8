# wvc-pacs: echo, find, get and store against a PACS from the command line.
add_executable(wvc-pacs main.cxx PacsCommands.cxx FindListing.cxx)
target_link_libraries(wvc-pacs PRIVATE wvc_pacs wvc_cli wvc_core nlohmann_json::nlohmann_json)
