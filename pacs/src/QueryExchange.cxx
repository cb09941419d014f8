#include "QueryExchange.h"

#include "NetworkFailure.h"

#include "wvc/pacs/PacsErrors.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmnet/dimse.h>

#include <cstdlib>
#include <cstring>

namespace wvc::pacs {

namespace {

constexpr std::size_t kMaxValueChars = 1024; ///< a hostile answer cannot grow a record

void put(DcmDataset& keys, const DcmTagKey& tag, const std::string& value) {
    keys.putAndInsertString(tag, value.c_str());
}

std::string get(DcmDataset& answer, const DcmTagKey& tag) {
    OFString value;
    if (answer.findAndGetOFStringArray(tag, value).bad())
        return {};
    std::string s(value.c_str(), std::min<std::size_t>(value.length(), kMaxValueChars));
    const auto first = s.find_first_not_of(" \t\r\n");
    const auto last = s.find_last_not_of(" \t\r\n");
    return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

bool isAscii(const std::string& s) {
    for (char c : s)
        if (static_cast<unsigned char>(c) >= 0x80)
            return false;
    return true;
}

/// @brief Collects the pending answers of one C-FIND.
struct FindAnswers {
    std::vector<std::unique_ptr<DcmDataset>> answers;
    std::size_t limit = 0;
};

void onFindAnswer(void* data, T_DIMSE_C_FindRQ*, int, T_DIMSE_C_FindRSP*, DcmDataset* ids) {
    auto* collected = static_cast<FindAnswers*>(data);
    if (ids && collected->answers.size() < collected->limit)
        collected->answers.push_back(std::make_unique<DcmDataset>(*ids));
}

} // namespace

std::vector<std::string> uncompressedTransferSyntaxes() {
    return {UID_LittleEndianExplicitTransferSyntax, UID_LittleEndianImplicitTransferSyntax};
}

ProposedContext findContext() {
    return {UID_FINDStudyRootQueryRetrieveInformationModel, uncompressedTransferSyntaxes()};
}

std::unique_ptr<DcmDataset> studyQueryKeys(const FindQuery& query) {
    auto keys = std::make_unique<DcmDataset>();
    if (!isAscii(query.patientName))
        put(*keys, DCM_SpecificCharacterSet, "ISO_IR 192");
    put(*keys, DCM_QueryRetrieveLevel, "STUDY");
    put(*keys, DCM_StudyInstanceUID, "");
    put(*keys, DCM_PatientName, query.patientName);
    put(*keys, DCM_PatientID, query.patientId);
    put(*keys, DCM_StudyDate, query.dateRange);
    put(*keys, DCM_StudyTime, "");
    put(*keys, DCM_StudyDescription, "");
    put(*keys, DCM_AccessionNumber, "");
    put(*keys, DCM_ModalitiesInStudy, query.modality);
    put(*keys, DCM_NumberOfStudyRelatedSeries, "");
    return keys;
}

std::unique_ptr<DcmDataset> seriesQueryKeys(const std::string& studyUid,
                                            const std::string& seriesUid,
                                            const std::string& modality) {
    auto keys = std::make_unique<DcmDataset>();
    put(*keys, DCM_QueryRetrieveLevel, "SERIES");
    put(*keys, DCM_StudyInstanceUID, studyUid);
    put(*keys, DCM_SeriesInstanceUID, seriesUid);
    put(*keys, DCM_Modality, modality);
    put(*keys, DCM_SeriesNumber, "");
    put(*keys, DCM_SeriesDescription, "");
    put(*keys, DCM_PatientPosition, "");
    put(*keys, DCM_BodyPartExamined, "");
    put(*keys, DCM_NumberOfSeriesRelatedInstances, "");
    return keys;
}

StudyRecord studyFromAnswer(DcmDataset& answer) {
    answer.convertToUTF8(); // stays as it is when DCMTK cannot convert
    StudyRecord s;
    s.studyUid = get(answer, DCM_StudyInstanceUID);
    s.patientName = get(answer, DCM_PatientName);
    s.patientId = get(answer, DCM_PatientID);
    s.date = get(answer, DCM_StudyDate);
    s.time = get(answer, DCM_StudyTime);
    s.description = get(answer, DCM_StudyDescription);
    s.accession = get(answer, DCM_AccessionNumber);
    return s;
}

SeriesRecord seriesFromAnswer(DcmDataset& answer) {
    answer.convertToUTF8();
    SeriesRecord s;
    s.seriesUid = get(answer, DCM_SeriesInstanceUID);
    s.studyUid = get(answer, DCM_StudyInstanceUID);
    s.number = get(answer, DCM_SeriesNumber);
    s.modality = get(answer, DCM_Modality);
    s.description = get(answer, DCM_SeriesDescription);
    s.patientPosition = get(answer, DCM_PatientPosition);
    s.bodyPart = get(answer, DCM_BodyPartExamined);
    const std::string count = get(answer, DCM_NumberOfSeriesRelatedInstances);
    char* end = nullptr;
    const long n = std::strtol(count.c_str(), &end, 10);
    if (!count.empty() && *end == '\0' && n >= 0 && n < 1000000)
        s.imageCount = int(n);
    return s;
}

std::vector<std::unique_ptr<DcmDataset>> runFind(Association& association, DcmDataset& keys,
                                                 std::size_t limit) {
    const T_ASC_PresentationContextID id =
        association.require(UID_FINDStudyRootQueryRetrieveInformationModel, "C-FIND");
    T_DIMSE_C_FindRQ request{};
    request.MessageID = association.nextMessageId();
    std::strcpy(request.AffectedSOPClassUID, UID_FINDStudyRootQueryRetrieveInformationModel);
    request.DataSetType = DIMSE_DATASET_PRESENT;
    request.Priority = DIMSE_PRIORITY_MEDIUM;
    FindAnswers collected;
    collected.limit = limit;
    T_DIMSE_C_FindRSP response{};
    DcmDataset* detail = nullptr;
    int count = 0;
    const OFCondition cond =
        DIMSE_findUser(association.handle(), id, &request, &keys, count, onFindAnswer, &collected,
                       DIMSE_NONBLOCKING, association.timeoutS(), &response, &detail);
    delete detail;
    if (cond.bad()) {
        association.abort();
        throwDimseFailure(cond, association.peer(), "C-FIND", association.timeoutS());
    }
    if (response.DimseStatus != STATUS_Success)
        throw PacsRefusedError("PACS " + association.peer().text() +
                               " refused the query (C-FIND status " +
                               statusText(response.DimseStatus) + ")");
    return std::move(collected.answers);
}

} // namespace wvc::pacs
