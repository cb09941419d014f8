/// @file ViewerError.cxx
#include "wvc/client/ViewerError.h"

namespace wvc {

const char* viewerErrorName(ViewerErrorKind kind) {
    switch (kind) {
    case ViewerErrorKind::Refused:
        return "refused";
    case ViewerErrorKind::VersionMismatch:
        return "version mismatch";
    case ViewerErrorKind::ServerGone:
        return "server gone";
    case ViewerErrorKind::Timeout:
        return "timeout";
    case ViewerErrorKind::Protocol:
        return "protocol error";
    case ViewerErrorKind::Tls:
        return "tls error";
    }
    return "error";
}

} // namespace wvc
