#include "InstanceReceiver.h"

#include "NetworkFailure.h"

#include "wvc/core/Error.h"
#include "wvc/pacs/PacsNode.h"

#include <dcmtk/dcmdata/dcostrmf.h>
#include <dcmtk/dcmdata/dcuid.h>

#include <cstdio>
#include <cstring>

namespace wvc::pacs {

namespace {

bool validUid(const char* uid) {
    try {
        checkUid(uid, "SOP Instance UID");
        return true;
    } catch (const InputError&) {
        return false;
    }
}

void respond(T_ASC_Association* assoc, T_ASC_PresentationContextID presId,
             const T_DIMSE_C_StoreRQ& request, DIC_US status, const PacsNode& peer, int timeoutS) {
    T_DIMSE_C_StoreRSP response{};
    response.MessageIDBeingRespondedTo = request.MessageID;
    response.DimseStatus = status;
    response.DataSetType = DIMSE_DATASET_NULL;
    std::strcpy(response.AffectedSOPClassUID, request.AffectedSOPClassUID);
    std::strcpy(response.AffectedSOPInstanceUID, request.AffectedSOPInstanceUID);
    response.opts = O_STORE_AFFECTEDSOPCLASSUID | O_STORE_AFFECTEDSOPINSTANCEUID;
    const OFCondition cond = DIMSE_sendStoreResponse(assoc, presId, &request, &response, nullptr);
    if (cond.bad())
        throwDimseFailure(cond, peer, "C-STORE response", timeoutS);
}

} // namespace

std::vector<std::string> storageSopClasses() {
    return {UID_CTImageStorage,
            UID_EnhancedCTImageStorage,
            UID_LegacyConvertedEnhancedCTImageStorage,
            UID_MRImageStorage,
            UID_EnhancedMRImageStorage,
            UID_PositronEmissionTomographyImageStorage,
            UID_SecondaryCaptureImageStorage,
            UID_MultiframeGrayscaleByteSecondaryCaptureImageStorage,
            UID_MultiframeGrayscaleWordSecondaryCaptureImageStorage,
            UID_MultiframeTrueColorSecondaryCaptureImageStorage,
            UID_GrayscaleSoftcopyPresentationStateStorage,
            UID_BasicTextSRStorage,
            UID_EnhancedSRStorage,
            UID_ComprehensiveSRStorage,
            UID_KeyObjectSelectionDocumentStorage,
            UID_EncapsulatedPDFStorage};
}

std::vector<std::string> storageTransferSyntaxes() {
    return {UID_LittleEndianExplicitTransferSyntax, UID_LittleEndianImplicitTransferSyntax,
            UID_JPEGProcess14SV1TransferSyntax,     UID_JPEGLSLosslessTransferSyntax,
            UID_JPEG2000LosslessOnlyTransferSyntax, UID_RLELosslessTransferSyntax};
}

std::vector<ProposedContext> storageContexts(T_ASC_SC_ROLE role) {
    std::vector<ProposedContext> contexts;
    for (const std::string& sop : storageSopClasses())
        contexts.push_back({sop, storageTransferSyntaxes(), role});
    return contexts;
}

std::string receiveInstance(T_ASC_Association* assoc, T_ASC_PresentationContextID presId,
                            const T_DIMSE_C_StoreRQ& request, const std::string& folder,
                            const PacsNode& peer, int timeoutS) {
    if (!validUid(request.AffectedSOPInstanceUID)) {
        DIC_UL bytes = 0, pdvs = 0;
        const OFCondition cond =
            DIMSE_ignoreDataSet(assoc, DIMSE_NONBLOCKING, timeoutS, &bytes, &pdvs);
        if (cond.bad())
            throwDimseFailure(cond, peer, "C-STORE", timeoutS);
        respond(assoc, presId, request, STATUS_STORE_Error_CannotUnderstand, peer, timeoutS);
        return {};
    }
    const std::string path = folder + "/" + request.AffectedSOPInstanceUID + ".dcm";
    DcmOutputFileStream* stream = nullptr;
    OFCondition cond =
        DIMSE_createFilestream(path.c_str(), &request, assoc, presId, OFTrue, &stream);
    if (cond.bad())
        throw IoError("cannot write " + path + " (" + cond.text() + ")");
    T_ASC_PresentationContextID dataId = presId;
    cond = DIMSE_receiveDataSetInFile(assoc, DIMSE_NONBLOCKING, timeoutS, &dataId, stream, nullptr,
                                      nullptr);
    const bool written = stream->good();
    delete stream;
    if (cond.bad() || !written) {
        std::remove(path.c_str());
        if (cond.bad())
            throwDimseFailure(cond, peer, "C-STORE of an image", timeoutS);
        throw IoError("cannot write " + path + " (disk full?)");
    }
    respond(assoc, presId, request, STATUS_Success, peer, timeoutS);
    return path;
}

} // namespace wvc::pacs
