#include "NetworkFailure.h"

#include "wvc/pacs/PacsErrors.h"
#include "wvc/pacs/PacsNode.h"

#include <dcmtk/dcmnet/cond.h>
#include <dcmtk/dcmnet/diutil.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace wvc::pacs {

namespace {

bool mentions(const std::string& text, const char* what) {
    return text.find(what) != std::string::npos;
}

std::string rejectionText(const T_ASC_RejectParameters& rej) {
    switch (rej.reason) {
    case ASC_REASON_SU_APPCONTEXTNAMENOTSUPPORTED:
        return "application context name not supported";
    case ASC_REASON_SU_NOREASON:
    case ASC_REASON_SP_ACSE_NOREASON:
        return "no reason given";
    case ASC_REASON_SP_ACSE_PROTOCOLVERSIONNOTSUPPORTED:
        return "protocol version not supported";
    case ASC_REASON_SP_PRES_TEMPORARYCONGESTION:
        return "temporary congestion";
    case ASC_REASON_SP_PRES_LOCALLIMITEXCEEDED:
        return "local limit exceeded";
    default:
        return "reason " + statusText(unsigned(rej.reason));
    }
}

[[noreturn]] void throwRejection(T_ASC_Parameters* params, const PacsNode& peer,
                                 const std::string& callingAet) {
    T_ASC_RejectParameters rej{};
    ASC_getRejectParameters(params, &rej);
    const std::string who = "PACS " + peer.text();
    if (rej.reason == ASC_REASON_SU_CALLEDAETITLENOTRECOGNIZED)
        throw PacsAeTitleError("the PACS at " + peer.host + ":" + std::to_string(peer.port) +
                               " does not answer to the AE title " + peer.aeTitle +
                               " (called AE title not recognized)");
    if (rej.reason == ASC_REASON_SU_CALLINGAETITLENOTRECOGNIZED)
        throw PacsAeTitleError(who + " does not know wvc's AE title " + callingAet +
                               " (calling AE title not recognized): it must be listed on the "
                               "PACS as a modality at this host");
    const bool transient = rej.result == ASC_RESULT_REJECTEDTRANSIENT;
    throw PacsRejectedError(who + " rejected the association" + (transient ? " for now (" : " (") +
                            rejectionText(rej) + ")");
}

} // namespace

std::string statusText(unsigned status) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%04X", status & 0xffffu);
    return text;
}

void throwAssociationFailure(const OFCondition& cond, T_ASC_Parameters* params,
                             const PacsNode& peer, const std::string& callingAet, int timeoutS) {
    if (cond == DUL_ASSOCIATIONREJECTED)
        throwRejection(params, peer, callingAet);
    const std::string who = "PACS " + peer.text();
    const std::string text = cond.text() ? cond.text() : "";
    if (mentions(text, std::strerror(ECONNREFUSED)))
        throw PacsUnreachableError(who + " is down: nothing listens at " + peer.host + ":" +
                                   std::to_string(peer.port) + " (connection refused)");
    if (mentions(text, std::strerror(EHOSTUNREACH)) || mentions(text, std::strerror(ENETUNREACH)))
        throw PacsUnreachableError(who + " cannot be reached (" + text + ")");
    if (mentions(text, "Unknown host") || mentions(text, "unknown host") ||
        mentions(text, "getaddrinfo") || mentions(text, "Name or service not known"))
        throw PacsUnreachableError(who + ": the host " + peer.host + " is unknown");
    if (cond == DUL_READTIMEOUT || mentions(text, std::strerror(ETIMEDOUT)) ||
        mentions(text, "timeout") || mentions(text, "timed out"))
        throw PacsTimeoutError(who + " did not answer within " + std::to_string(timeoutS) +
                               " s (association request)");
    if (cond == DUL_PEERABORTEDASSOCIATION)
        throw PacsRejectedError(who + " aborted the association request");
    throw PacsError(who + ": association failed (" + text + ")");
}

void throwDimseFailure(const OFCondition& cond, const PacsNode& peer, const std::string& what,
                       int timeoutS) {
    const std::string who = "PACS " + peer.text();
    if (cond == DIMSE_NODATAAVAILABLE || cond == DUL_READTIMEOUT)
        throw PacsTimeoutError(who + " did not answer the " + what + " within " +
                               std::to_string(timeoutS) + " s");
    if (cond == DUL_PEERABORTEDASSOCIATION)
        throw PacsError(who + " aborted the association during the " + what);
    if (cond == DUL_PEERREQUESTEDRELEASE)
        throw PacsError(who + " closed the association during the " + what);
    throw PacsError(who + ": " + what + " failed (" + (cond.text() ? cond.text() : "") + ")");
}

} // namespace wvc::pacs
