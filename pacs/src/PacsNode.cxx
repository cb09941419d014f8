#include "wvc/pacs/PacsNode.h"

#include "wvc/core/Error.h"

#include <cctype>
#include <cstdlib>

namespace wvc::pacs {

std::string PacsNode::text() const {
    const bool v6 = host.find(':') != std::string::npos;
    return aeTitle + "@" + (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

void checkAeTitle(const std::string& aeTitle, const std::string& what) {
    bool printable = !aeTitle.empty() && aeTitle.size() <= 16;
    bool onlySpaces = true;
    for (char c : aeTitle) {
        const auto u = static_cast<unsigned char>(c);
        printable = printable && u >= 0x20 && u < 0x7f && c != '\\';
        onlySpaces = onlySpaces && c == ' ';
    }
    if (!printable || onlySpaces)
        throw InputError(what + " '" + aeTitle +
                         "' is not an AE title (1 to 16 printable ASCII characters, no "
                         "backslash)");
}

void checkUid(const std::string& uid, const std::string& what) {
    bool ok = !uid.empty() && uid.size() <= 64 && uid.front() != '.' && uid.back() != '.';
    for (char c : uid)
        ok = ok && (std::isdigit(static_cast<unsigned char>(c)) || c == '.');
    if (!ok)
        throw InputError(what + " '" + uid.substr(0, 80) +
                         "' is not a DICOM UID (up to 64 digits and dots)");
}

PacsNode parsePacsNode(const std::string& text) {
    const char* const form = " (expected AET@HOST:PORT, e.g. ORTHANC@pacs.example.org:4242)";
    const auto at = text.find('@');
    if (at == std::string::npos || at == 0)
        throw InputError("'" + text + "' names no AE title" + form);
    PacsNode node;
    node.aeTitle = text.substr(0, at);
    checkAeTitle(node.aeTitle, "the PACS's AE title");
    std::string rest = text.substr(at + 1);
    std::string port;
    if (!rest.empty() && rest.front() == '[') { // [IPv6]:port
        const auto close = rest.find(']');
        if (close == std::string::npos || close + 1 >= rest.size() || rest[close + 1] != ':')
            throw InputError("'" + text + "' has a malformed [address]:port" + form);
        node.host = rest.substr(1, close - 1);
        port = rest.substr(close + 2);
    } else {
        const auto colon = rest.rfind(':');
        if (colon == std::string::npos)
            throw InputError("'" + text + "' names no port" + form);
        node.host = rest.substr(0, colon);
        port = rest.substr(colon + 1);
    }
    if (node.host.empty())
        throw InputError("'" + text + "' names no host" + form);
    char* end = nullptr;
    const long p = std::strtol(port.c_str(), &end, 10);
    if (port.empty() || *end != '\0' || p < 1 || p > 65535)
        throw InputError("'" + text + "': the port must be a number from 1 to 65535" + form);
    node.port = int(p);
    return node;
}

} // namespace wvc::pacs
