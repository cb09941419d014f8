#pragma once
/// @file GlDriverPin.h
/// @brief Keeps the OpenGL driver that libGL loaded in the process until it exits.

namespace wvc {

/// @brief Pins the loaded Mesa DRI drivers (`*_dri.so`, e.g. llvmpipe's swrast_dri.so) with
/// RTLD_NODELETE. libGL unloads its driver when the last X display using it closes (a
/// render window's Finalize): the memory the driver keeps in its own globals then becomes
/// unreachable, and LeakSanitizer reports it at exit under no name (the library is gone, so
/// the report shows only an address, attributed to libasan). Call it only when the process
/// makes no further OpenGL context (at shutdown): a driver kept loaded and initialized again
/// for a new context does not always come up (then VTK reports a bad X server connection).
class GlDriverPin {
public:
    /// Pins every DRI driver loaded now.
    static void pinLoadedDrivers();
};

} // namespace wvc
