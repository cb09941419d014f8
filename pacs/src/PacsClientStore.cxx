// PacsClient::store: C-STORE of Part 10 files, each on a context of its SOP class that keeps
// its transfer syntax when the PACS accepts it (the file is then sent as it is).
#include "wvc/pacs/PacsClient.h"

#include "Association.h"
#include "NetworkFailure.h"

#include "wvc/pacs/PacsErrors.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcmetinf.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmdata/dcxfer.h>

#include <chrono>
#include <cstring>
#include <map>
#include <set>

namespace wvc::pacs {

namespace {

/// @brief What C-STORE needs to know of a file before it is sent.
struct FileToStore {
    std::string path, sopClass, sopInstance, transferSyntax;
};

FileToStore inspect(const std::string& path) {
    DcmFileFormat file;
    // Only the meta header and the data set's small elements are read; pixel data waits.
    const OFCondition cond = file.loadFile(path.c_str(), EXS_Unknown, EGL_noChange, 4096);
    if (cond.bad())
        throw InputError(path + " is not a DICOM file (" + cond.text() + ")");
    FileToStore f{path, {}, {}, {}};
    OFString value;
    if (file.getMetaInfo()->findAndGetOFString(DCM_MediaStorageSOPClassUID, value).good())
        f.sopClass = value.c_str();
    if (file.getMetaInfo()->findAndGetOFString(DCM_MediaStorageSOPInstanceUID, value).good())
        f.sopInstance = value.c_str();
    if (file.getMetaInfo()->findAndGetOFString(DCM_TransferSyntaxUID, value).good())
        f.transferSyntax = value.c_str();
    if (f.sopClass.empty() && file.getDataset()->findAndGetOFString(DCM_SOPClassUID, value).good())
        f.sopClass = value.c_str();
    if (f.sopInstance.empty() &&
        file.getDataset()->findAndGetOFString(DCM_SOPInstanceUID, value).good())
        f.sopInstance = value.c_str();
    if (f.transferSyntax.empty())
        f.transferSyntax = DcmXfer(file.getDataset()->getOriginalXfer()).getXferID();
    if (f.sopClass.empty() || f.sopInstance.empty())
        throw InputError(path + " is not a DICOM instance (no SOP Class or Instance UID)");
    checkUid(f.sopInstance, path + ": SOP Instance UID");
    return f;
}

std::vector<ProposedContext> contextsFor(const std::vector<FileToStore>& files) {
    std::map<std::string, std::set<std::string>> syntaxes; // SOP class -> transfer syntaxes
    for (const FileToStore& f : files)
        syntaxes[f.sopClass].insert(f.transferSyntax);
    std::vector<ProposedContext> contexts;
    for (const auto& [sop, kinds] : syntaxes) {
        for (const std::string& ts : kinds) // one context per kind keeps each file as it is
            contexts.push_back({sop, {ts}});
        contexts.push_back(
            {sop,
             {UID_LittleEndianExplicitTransferSyntax, UID_LittleEndianImplicitTransferSyntax}});
    }
    if (contexts.size() > 128)
        throw InputError("the files are of too many kinds (SOP class and transfer syntax) "
                         "for one association");
    return contexts;
}

/// Sends one file on the context accepted for its SOP class; returns the response status.
DIC_US storeOne(Association& a, const FileToStore& f) {
    const T_ASC_PresentationContextID id = a.accepted(f.sopClass, f.transferSyntax);
    if (id == 0)
        throw PacsRefusedError("PACS " + a.peer().text() + " does not accept " + f.sopClass +
                               " objects (" + f.path + ")");
    T_DIMSE_C_StoreRQ request{};
    request.MessageID = a.nextMessageId();
    std::strncpy(request.AffectedSOPClassUID, f.sopClass.c_str(),
                 sizeof request.AffectedSOPClassUID - 1);
    std::strncpy(request.AffectedSOPInstanceUID, f.sopInstance.c_str(),
                 sizeof request.AffectedSOPInstanceUID - 1);
    request.DataSetType = DIMSE_DATASET_PRESENT;
    request.Priority = DIMSE_PRIORITY_MEDIUM;
    T_DIMSE_C_StoreRSP response{};
    DcmDataset* detail = nullptr;
    OFCondition cond;
    if (a.transferSyntaxOf(id) == f.transferSyntax) { // as it is on disk
        cond = DIMSE_storeUser(a.handle(), id, &request, f.path.c_str(), nullptr, nullptr, nullptr,
                               DIMSE_NONBLOCKING, a.timeoutS(), &response, &detail);
    } else { // re-encoded into what the PACS accepted (uncompressed)
        DcmFileFormat file;
        cond = file.loadFile(f.path.c_str());
        const E_TransferSyntax ts = DcmXfer(a.transferSyntaxOf(id).c_str()).getXfer();
        if (cond.good())
            cond = file.getDataset()->chooseRepresentation(ts, nullptr);
        if (cond.bad())
            throw PacsRefusedError("cannot send " + f.path + " in a transfer syntax PACS " +
                                   a.peer().text() + " accepts (" + cond.text() + ")");
        cond = DIMSE_storeUser(a.handle(), id, &request, nullptr, file.getDataset(), nullptr,
                               nullptr, DIMSE_NONBLOCKING, a.timeoutS(), &response, &detail);
    }
    delete detail;
    if (cond.bad()) {
        a.abort();
        throwDimseFailure(cond, a.peer(), "C-STORE of " + f.sopInstance, a.timeoutS());
    }
    return response.DimseStatus;
}

bool isWarning(DIC_US status) {
    return status == 0x0001 || (status & 0xf000) == 0xb000;
}

} // namespace

StoreReport PacsClient::store(const std::vector<std::string>& paths, const Progress& progress) {
    const auto start = std::chrono::steady_clock::now();
    if (paths.empty())
        throw InputError("no files to store");
    std::vector<FileToStore> files;
    for (const std::string& p : paths)
        files.push_back(inspect(p));
    Association a(pacs_, options_.callingAeTitle, options_.timeoutS, contextsFor(files));
    StoreReport report;
    for (std::size_t i = 0; i < files.size(); ++i) {
        if (progress.cancelled()) {
            a.abort();
            throw CancelledError();
        }
        const DIC_US status = storeOne(a, files[i]);
        if (status != STATUS_Success && !isWarning(status))
            throw PacsRefusedError("PACS " + pacs_.text() + " refused to store " +
                                   files[i].sopInstance + " (" + files[i].path + ", status " +
                                   statusText(status) + "); " + std::to_string(report.sent) +
                                   " of " + std::to_string(files.size()) + " were stored");
        ++report.sent;
        report.warned += isWarning(status) ? 1 : 0;
        progress("store", double(i + 1) / double(files.size()));
    }
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
}

} // namespace wvc::pacs
