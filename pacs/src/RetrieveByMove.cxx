// C-MOVE: the PACS sends the images to wvc's own storage SCP (StorageListener) on another
// association, which it opens to the address it has configured for wvc's AE title.
#include "Association.h"
#include "NetworkFailure.h"
#include "RetrieveExchange.h"
#include "StorageListener.h"

#include "wvc/pacs/PacsErrors.h"

#include <dcmtk/dcmdata/dcuid.h>

#include <algorithm>
#include <cstring>

namespace wvc::pacs {

namespace {

/// @brief What the move callback needs: the listener's count for progress, the cancel flag.
struct MoveWatch {
    const StorageListener* listener;
    const Progress* progress;
    int expected;
    Association* association;
    bool cancelled = false;
};

void onMoveResponse(void* data, T_DIMSE_C_MoveRQ*, int, T_DIMSE_C_MoveRSP*) {
    auto* watch = static_cast<MoveWatch*>(data);
    if (watch->expected > 0)
        (*watch->progress)(
            "retrieve", std::min(1.0, double(watch->listener->files().size()) / watch->expected));
    if (watch->progress->cancelled() && !watch->cancelled) {
        watch->cancelled = true;
        watch->association->abort(); // the move stops; DIMSE_moveUser returns an error
    }
}

} // namespace

RetrieveOutcome retrieveByMove(const PacsNode& pacs, const PacsClientOptions& options,
                               DcmDataset& keys, const std::string& folder, int expected, int port,
                               const Progress& progress) {
    StorageListener listener(port, options.callingAeTitle, pacs, folder, options.timeoutS,
                             expected);
    listener.start();
    Association a(
        pacs, options.callingAeTitle, options.timeoutS,
        {{UID_MOVEStudyRootQueryRetrieveInformationModel,
          {UID_LittleEndianExplicitTransferSyntax, UID_LittleEndianImplicitTransferSyntax}}});
    const T_ASC_PresentationContextID id =
        a.require(UID_MOVEStudyRootQueryRetrieveInformationModel, "C-MOVE");
    T_DIMSE_C_MoveRQ request{};
    request.MessageID = a.nextMessageId();
    std::strcpy(request.AffectedSOPClassUID, UID_MOVEStudyRootQueryRetrieveInformationModel);
    request.Priority = DIMSE_PRIORITY_MEDIUM;
    request.DataSetType = DIMSE_DATASET_PRESENT;
    std::strncpy(request.MoveDestination, options.callingAeTitle.c_str(),
                 sizeof request.MoveDestination - 1);
    MoveWatch watch{&listener, &progress, expected, &a};
    T_DIMSE_C_MoveRSP response{};
    DcmDataset* detail = nullptr;
    DcmDataset* identifiers = nullptr;
    const OFCondition cond =
        DIMSE_moveUser(a.handle(), id, &request, &keys, onMoveResponse, &watch, DIMSE_NONBLOCKING,
                       a.timeoutS(), nullptr, nullptr, nullptr, &response, &detail, &identifiers);
    delete detail;
    delete identifiers;
    listener.stop();
    if (watch.cancelled || progress.cancelled())
        throw CancelledError();
    if (cond.bad()) {
        a.abort();
        throwDimseFailure(cond, pacs, "C-MOVE", a.timeoutS());
    }
    if (!listener.failure().empty())
        throw PacsError("wvc's storage SCP failed during the C-MOVE: " + listener.failure());
    RetrieveOutcome out;
    out.files = listener.files();
    out.completed = response.NumberOfCompletedSubOperations;
    out.failed = response.NumberOfFailedSubOperations;
    out.warning = response.NumberOfWarningSubOperations;
    out.status = response.DimseStatus;
    if (response.DimseStatus == STATUS_MOVE_Refused_MoveDestinationUnknown)
        throw PacsRefusedError("PACS " + pacs.text() + " does not know where to send images for " +
                               options.callingAeTitle +
                               " (move destination unknown): it must list wvc's AE title with "
                               "this host and port " +
                               std::to_string(port));
    return out;
}

} // namespace wvc::pacs
