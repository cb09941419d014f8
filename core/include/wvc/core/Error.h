#pragma once
/// @file Error.h
/// @brief The one project exception and its typed children.

#include <stdexcept>
#include <string>

namespace wvc {

/// @brief Base of every exception the wvc libraries throw; `main` maps it to a message and
/// the exit code of its kind.
class Error : public std::runtime_error {
public:
    enum class Kind {
        Input = 2,     ///< bad or unsupported input file, wrong arguments
        NoColon = 3,   ///< input is a valid CT but no colon was found
        Io = 4,        ///< a file could not be read or written
        Protocol = 5,  ///< a network peer broke the protocol or refused us
        Rendering = 6, ///< OpenGL / VTK could not render
        Cancelled = 7, ///< the user cancelled a long operation
        Internal = 70  ///< a bug
    };
    Error(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
    Kind kind() const noexcept { return kind_; }
    /// Process exit code for this kind of failure.
    int exitCode() const noexcept { return static_cast<int>(kind_); }

private:
    Kind kind_;
};

/// @brief Unreadable, malformed or unsupported input (a file or a command line).
class InputError : public Error {
public:
    explicit InputError(const std::string& m) : Error(Kind::Input, m) {}
};

/// @brief The scan is readable CT but preparation found no colon in it.
class NoColonError : public Error {
public:
    explicit NoColonError(const std::string& m) : Error(Kind::NoColon, m) {}
};

/// @brief A file or folder could not be read or written.
class IoError : public Error {
public:
    explicit IoError(const std::string& m) : Error(Kind::Io, m) {}
};

/// @brief A peer broke the wire protocol, or refused the connection.
class ProtocolError : public Error {
public:
    explicit ProtocolError(const std::string& m) : Error(Kind::Protocol, m) {}
};

/// @brief Rendering failed (no OpenGL context, shader compile error, ...).
class RenderingError : public Error {
public:
    explicit RenderingError(const std::string& m) : Error(Kind::Rendering, m) {}
};

/// @brief A long operation stopped because the user asked it to.
class CancelledError : public Error {
public:
    CancelledError() : Error(Kind::Cancelled, "cancelled") {}
};

} // namespace wvc
