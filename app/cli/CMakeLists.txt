# wvc_cli: the one command-line parser of every wvc program (CLI11, Debian libcli11-dev),
# with the project's conventions: --help prints the usage and exits 0, a bad command line
# is one wvc::InputError sentence (exit code 2).
add_library(wvc_cli STATIC src/CommandLine.cxx)
target_include_directories(wvc_cli PUBLIC include)
target_link_libraries(wvc_cli PUBLIC wvc_core CLI11::CLI11)
