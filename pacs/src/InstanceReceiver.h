#pragma once
/// @file InstanceReceiver.h
/// @brief Receiving one C-STORE into a file, as the peer sent it (no re-encoding), and
/// answering it. Shared by C-GET and wvc's storage SCP for C-MOVE.

#include "Association.h"

#include <dcmtk/config/osconfig.h>

#include <dcmtk/dcmnet/dimse.h>

#include <string>
#include <vector>

namespace wvc::pacs {

/// Storage contexts wvc accepts images on (CT, MR, PET, secondary capture, ...), each with
/// the uncompressed and the lossless compressed transfer syntaxes; `role` ASC_SC_ROLE_SCP
/// for C-GET (wvc proposes), default for the storage SCP (the peer proposes).
std::vector<ProposedContext> storageContexts(T_ASC_SC_ROLE role);
/// Their abstract syntaxes.
std::vector<std::string> storageSopClasses();
/// Their transfer syntaxes, in wvc's order of preference (uncompressed first).
std::vector<std::string> storageTransferSyntaxes();

/// Receives the data set of `request` into `<folder>/<SOP Instance UID>.dcm` (a Part 10 file
/// with the meta header of the context's transfer syntax) and sends the C-STORE response.
/// Returns the file's path, or "" when the request named no valid SOP Instance UID (then
/// the data set is skipped and the response is a failure). Throws the PacsErrors for a
/// network failure (the file is removed), IoError when the file cannot be written.
std::string receiveInstance(T_ASC_Association* assoc, T_ASC_PresentationContextID presId,
                            const T_DIMSE_C_StoreRQ& request, const std::string& folder,
                            const PacsNode& peer, int timeoutS);

} // namespace wvc::pacs
