#pragma once
/// @file HandheldApp.h
/// @brief The GUI mode of wvc-client: the handheld viewer window.

#include <string>

namespace wvc {

/// `wvc-client [ADDR:PORT] [--token T] [--qvga] [--codec C] [--quality Q] [--rgb565]
/// [--tls] [--tls-ca CA.pem] [--tls-pin SHA256]`:
/// opens the handheld window (a connection dialog first when no address is given).
int runHandheldApp(int argc, char** argv);

/// What `wvc-client --help-all` prints: the GUI mode's options and Qt's own; `program` is
/// how the program was called (argv[0]).
std::string handheldUsageAll(const std::string& program);

} // namespace wvc
