#pragma once
/// @file PacsNode.h
/// @brief A DICOM application entity on the network: AE title, host and port.

#include <string>

namespace wvc::pacs {

/// @brief Where a PACS listens and the AE title it answers to.
struct PacsNode {
    std::string aeTitle; ///< the PACS's own (called) AE title, e.g. "ORTHANC"
    std::string host;    ///< name or address
    int port = 104;      ///< its DICOM port

    /// "AET@HOST:PORT", the form the command line takes.
    std::string text() const;
    bool operator==(const PacsNode& o) const {
        return aeTitle == o.aeTitle && host == o.host && port == o.port;
    }
};

/// Parses "AET@HOST:PORT" (an IPv6 host in brackets: "AET@[::1]:104"). Throws InputError
/// with one sentence naming what is wrong.
PacsNode parsePacsNode(const std::string& text);

/// Throws InputError unless `aeTitle` is a valid AE title: 1 to 16 characters of printable
/// ASCII without a backslash, not only spaces. `what` names it in the message.
void checkAeTitle(const std::string& aeTitle, const std::string& what);

/// Throws InputError unless `uid` is a DICOM UID: 1 to 64 characters of digits and dots.
void checkUid(const std::string& uid, const std::string& what);

} // namespace wvc::pacs
