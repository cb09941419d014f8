#pragma once
/// @file HandheldApp.h
/// @brief The GUI mode of wvc-client: the handheld viewer window.

namespace wvc {

/// `wvc-client [ADDR:PORT] [--token T] [--qvga] [--codec C] [--quality Q] [--rgb565]`:
/// opens the handheld window (a connection dialog first when no address is given).
int runHandheldApp(int argc, char** argv);

} // namespace wvc
