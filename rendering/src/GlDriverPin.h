#pragma once
/// @file GlDriverPin.h
/// @brief Keeps the OpenGL driver that libGL loaded in the process until it exits. Private to
/// wvc_rendering.

namespace wvc {

/// @brief Pins the loaded Mesa DRI drivers (`*_dri.so`, e.g. llvmpipe's swrast_dri.so) with
/// RTLD_NODELETE. libGL unloads its driver when the last X display using it closes (a
/// render window's Finalize): the memory the driver keeps in its own globals then becomes
/// unreachable, which LeakSanitizer reports at exit under no name (the library is gone, so
/// the report shows only an address, attributed to libasan), and a later render window
/// loads and initializes the whole driver (LLVM included) again. Pinned, the driver stays
/// as it was until the process exits.
class GlDriverPin {
public:
    /// Pins every DRI driver loaded now; cheap after the first driver was pinned.
    static void pinLoadedDrivers();
};

} // namespace wvc
