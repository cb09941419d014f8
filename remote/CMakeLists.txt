# remote/: codecs and protocol (no VTK), then server and client on Qt Network.
add_subdirectory(codecs)
add_subdirectory(protocol)
add_subdirectory(client)
add_subdirectory(server)
