// C-GET: the PACS sends the images back as C-STORE requests on the same association.
#include "Association.h"
#include "InstanceReceiver.h"
#include "NetworkFailure.h"
#include "RetrieveExchange.h"

#include "wvc/pacs/PacsErrors.h"

#include <dcmtk/dcmdata/dcuid.h>

#include <algorithm>
#include <cstring>

namespace wvc::pacs {

namespace {

std::vector<ProposedContext> getContexts() {
    std::vector<ProposedContext> contexts{
        {UID_GETStudyRootQueryRetrieveInformationModel,
         {UID_LittleEndianExplicitTransferSyntax, UID_LittleEndianImplicitTransferSyntax}}};
    for (ProposedContext& c : storageContexts(ASC_SC_ROLE_SCP))
        contexts.push_back(std::move(c));
    return contexts;
}

void sendGetRequest(Association& a, DcmDataset& keys) {
    const T_ASC_PresentationContextID id = a.require(UID_GETStudyRootQueryRetrieveInformationModel,
                                                     "C-GET (retrieve with C-MOVE instead)");
    T_DIMSE_Message message{};
    message.CommandField = DIMSE_C_GET_RQ;
    T_DIMSE_C_GetRQ& request = message.msg.CGetRQ;
    request.MessageID = a.nextMessageId();
    std::strcpy(request.AffectedSOPClassUID, UID_GETStudyRootQueryRetrieveInformationModel);
    request.Priority = DIMSE_PRIORITY_MEDIUM;
    request.DataSetType = DIMSE_DATASET_PRESENT;
    const OFCondition cond = DIMSE_sendMessageUsingMemoryData(a.handle(), id, &message, nullptr,
                                                              &keys, nullptr, nullptr);
    if (cond.bad()) {
        a.abort();
        throwDimseFailure(cond, a.peer(), "C-GET request", a.timeoutS());
    }
}

/// Whether the C-GET response ends the exchange; records its counts.
bool takeGetResponse(const T_DIMSE_C_GetRSP& response, RetrieveOutcome& out) {
    out.completed = response.NumberOfCompletedSubOperations;
    out.failed = response.NumberOfFailedSubOperations;
    out.warning = response.NumberOfWarningSubOperations;
    out.status = response.DimseStatus;
    return !DICOM_PENDING_STATUS(response.DimseStatus);
}

} // namespace

RetrieveOutcome retrieveByGet(const PacsNode& pacs, const PacsClientOptions& options,
                              DcmDataset& keys, const std::string& folder, int expected,
                              const Progress& progress) {
    Association a(pacs, options.callingAeTitle, options.timeoutS, getContexts());
    sendGetRequest(a, keys);
    RetrieveOutcome out;
    for (;;) {
        if (progress.cancelled()) {
            a.abort();
            throw CancelledError();
        }
        T_DIMSE_Message message{};
        T_ASC_PresentationContextID id = 0;
        DcmDataset* detail = nullptr;
        const OFCondition cond = DIMSE_receiveCommand(a.handle(), DIMSE_NONBLOCKING, a.timeoutS(),
                                                      &id, &message, &detail);
        delete detail;
        if (cond.bad()) {
            a.abort();
            throwDimseFailure(cond, pacs, "C-GET", a.timeoutS());
        }
        if (message.CommandField == DIMSE_C_STORE_RQ) {
            try {
                std::string file = receiveInstance(a.handle(), id, message.msg.CStoreRQ, folder,
                                                   pacs, a.timeoutS());
                if (!file.empty())
                    out.files.push_back(std::move(file));
                if (expected > 0 && int(out.files.size()) > 2 * expected + 16)
                    throw PacsError("PACS " + pacs.text() + " sent far more images than the " +
                                    std::to_string(expected) + " it lists for the series");
            } catch (...) {
                a.abort();
                throw;
            }
            if (expected > 0)
                progress("retrieve", std::min(1.0, double(out.files.size()) / expected));
        } else if (message.CommandField == DIMSE_C_GET_RSP) {
            if (takeGetResponse(message.msg.CGetRSP, out))
                return out;
        } else {
            a.abort();
            throw PacsError("PACS " + pacs.text() +
                            " sent an unexpected DIMSE command during the C-GET");
        }
    }
}

} // namespace wvc::pacs
