#pragma once
/// @file NetworkFailure.h
/// @brief DCMTK conditions turned into the typed PACS errors, one sentence each.

#include <dcmtk/config/osconfig.h>

#include <dcmtk/dcmnet/assoc.h>
#include <dcmtk/ofstd/ofcond.h>

#include <string>

namespace wvc::pacs {

struct PacsNode;

/// Throws the error for a failed association request to `peer`: PacsAeTitleError (called or
/// calling AE title not recognized), PacsRejectedError (any other rejection),
/// PacsUnreachableError (refused connection, unknown host), PacsTimeoutError, PacsError.
[[noreturn]] void throwAssociationFailure(const OFCondition& cond, T_ASC_Parameters* params,
                                          const PacsNode& peer, const std::string& callingAet,
                                          int timeoutS);

/// Throws the error for a DIMSE exchange (`what`, e.g. "C-FIND") that failed on an open
/// association: PacsTimeoutError when the PACS stopped answering, PacsError otherwise.
[[noreturn]] void throwDimseFailure(const OFCondition& cond, const PacsNode& peer,
                                    const std::string& what, int timeoutS);

/// "0xA700" for a DIMSE status.
std::string statusText(unsigned status);

} // namespace wvc::pacs
