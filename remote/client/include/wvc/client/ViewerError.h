#pragma once
/// @file ViewerError.h
/// @brief Why a viewer session ended in failure, for clear messages and exit codes.

namespace wvc {

/// @brief Failure classes a RemoteSession reports through its failed() signal.
enum class ViewerErrorKind {
    Refused,         ///< the server refused us (bad token, server full, ...)
    VersionMismatch, ///< the server speaks another protocol version
    ServerGone,      ///< the server closed a channel or could not be reached
    Timeout,         ///< no answer in time
    Protocol,        ///< the server sent bytes we cannot accept (parse error, bad frame)
    Tls              ///< certificate verification failed
};

/// "refused", "version mismatch", ...
const char* viewerErrorName(ViewerErrorKind kind);

} // namespace wvc
