#pragma once
/// @file PacsErrors.h
/// @brief The ways talking to a PACS fails, each its own type (all exit code 5, Protocol).

#include "wvc/core/Error.h"

#include <string>

namespace wvc::pacs {

/// @brief Base of every PACS failure: the network, the association or the archive's answer.
class PacsError : public ProtocolError {
public:
    explicit PacsError(const std::string& m) : ProtocolError(m) {}
};

/// @brief The PACS is down: nothing listens at its address, or the host is unknown.
class PacsUnreachableError : public PacsError {
public:
    explicit PacsUnreachableError(const std::string& m) : PacsError(m) {}
};

/// @brief The PACS did not answer within the timeout.
class PacsTimeoutError : public PacsError {
public:
    explicit PacsTimeoutError(const std::string& m) : PacsError(m) {}
};

/// @brief The PACS rejected the association (for a reason other than an AE title).
class PacsRejectedError : public PacsError {
public:
    explicit PacsRejectedError(const std::string& m) : PacsError(m) {}
};

/// @brief The PACS does not know an AE title: its own (called) or wvc's (calling).
class PacsAeTitleError : public PacsRejectedError {
public:
    explicit PacsAeTitleError(const std::string& m) : PacsRejectedError(m) {}
};

/// @brief The PACS accepted the association but refused or failed a request.
class PacsRefusedError : public PacsError {
public:
    explicit PacsRefusedError(const std::string& m) : PacsError(m) {}
};

/// @brief The PACS holds no series (or study) with the UID asked for.
class PacsNotFoundError : public PacsError {
public:
    explicit PacsNotFoundError(const std::string& m) : PacsError(m) {}
};

/// @brief A retrieve delivered fewer images than the PACS lists for the series.
class PacsIncompleteError : public PacsError {
public:
    explicit PacsIncompleteError(const std::string& m) : PacsError(m) {}
};

} // namespace wvc::pacs
