#include "wvc/pacs/PacsClient.h"

#include "Association.h"
#include "DcmtkSetup.h"
#include "NetworkFailure.h"
#include "QueryExchange.h"
#include "RetrieveExchange.h"

#include "wvc/pacs/PacsErrors.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcuid.h>

#include <algorithm>
#include <chrono>
#include <set>

namespace wvc::pacs {

namespace {

constexpr std::size_t kMaxStudies = 2000; ///< answers kept from one study query
constexpr std::size_t kMaxSeries = 1000;  ///< answers kept from one series query

double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

bool isUid(const std::string& s) {
    try {
        checkUid(s, "UID");
        return true;
    } catch (const InputError&) {
        return false;
    }
}

std::vector<SeriesRecord> seriesOf(Association& a, const std::string& studyUid,
                                   const std::string& modality) {
    auto keys = seriesQueryKeys(studyUid, "", modality);
    std::vector<SeriesRecord> series;
    for (auto& answer : runFind(a, *keys, kMaxSeries)) {
        SeriesRecord s = seriesFromAnswer(*answer);
        if (isUid(s.seriesUid))
            series.push_back(std::move(s));
    }
    std::sort(series.begin(), series.end(), [](const SeriesRecord& x, const SeriesRecord& y) {
        const int nx = std::atoi(x.number.c_str()), ny = std::atoi(y.number.c_str());
        return nx != ny ? nx < ny : x.seriesUid < y.seriesUid;
    });
    return series;
}

void checkComplete(const PacsNode& pacs, const std::string& uid, int expected,
                   const RetrieveOutcome& out) {
    const int received = int(std::set<std::string>(out.files.begin(), out.files.end()).size());
    if (received == 0 && out.completed == 0 && expected <= 0)
        throw PacsNotFoundError("PACS " + pacs.text() + " sent no image of series " + uid);
    const int wanted = std::max(expected, out.completed + out.failed + out.warning);
    if (received < wanted || out.failed > 0)
        throw PacsIncompleteError(
            "incomplete retrieve of series " + uid + " from PACS " + pacs.text() + ": " +
            std::to_string(received) + " of " + std::to_string(wanted) + " images arrived" +
            (out.failed > 0 ? " (" + std::to_string(out.failed) + " failed on the PACS)" : "") +
            "; nothing was kept");
}

} // namespace

PacsClient::PacsClient(PacsNode pacs, PacsClientOptions options)
    : pacs_(std::move(pacs)), options_(std::move(options)) {
    setUpDcmtk();
    checkAeTitle(pacs_.aeTitle, "the PACS's AE title");
    checkAeTitle(options_.callingAeTitle, "wvc's AE title");
    if (options_.timeoutS < 1 || options_.timeoutS > 3600)
        throw InputError("the timeout must be from 1 to 3600 s, not " +
                         std::to_string(options_.timeoutS));
}

double PacsClient::echo() {
    const auto start = std::chrono::steady_clock::now();
    Association a(pacs_, options_.callingAeTitle, options_.timeoutS,
                  {{UID_VerificationSOPClass, uncompressedTransferSyntaxes()}});
    a.require(UID_VerificationSOPClass, "C-ECHO");
    DIC_US status = 0;
    DcmDataset* detail = nullptr;
    const OFCondition cond = DIMSE_echoUser(a.handle(), a.nextMessageId(), DIMSE_NONBLOCKING,
                                            a.timeoutS(), &status, &detail);
    delete detail;
    if (cond.bad()) {
        a.abort();
        throwDimseFailure(cond, pacs_, "C-ECHO", a.timeoutS());
    }
    if (status != STATUS_Success)
        throw PacsRefusedError("PACS " + pacs_.text() + " answered the C-ECHO with status " +
                               statusText(status));
    return secondsSince(start);
}

std::vector<StudyRecord> PacsClient::findStudies(const FindQuery& query) {
    Association a(pacs_, options_.callingAeTitle, options_.timeoutS, {findContext()});
    auto keys = studyQueryKeys(query);
    std::vector<StudyRecord> studies;
    for (auto& answer : runFind(a, *keys, kMaxStudies)) {
        StudyRecord s = studyFromAnswer(*answer);
        if (isUid(s.studyUid))
            studies.push_back(std::move(s));
    }
    std::sort(studies.begin(), studies.end(), [](const StudyRecord& x, const StudyRecord& y) {
        return x.date != y.date ? x.date < y.date : x.studyUid < y.studyUid;
    });
    for (StudyRecord& s : studies)
        s.series = seriesOf(a, s.studyUid, query.modality);
    return studies;
}

SeriesRecord PacsClient::findSeries(const std::string& seriesUid) {
    checkUid(seriesUid, "the series UID");
    Association a(pacs_, options_.callingAeTitle, options_.timeoutS, {findContext()});
    auto keys = seriesQueryKeys("", seriesUid, "");
    for (auto& answer : runFind(a, *keys, 4)) {
        SeriesRecord s = seriesFromAnswer(*answer);
        if (s.seriesUid == seriesUid)
            return s;
    }
    throw PacsNotFoundError("PACS " + pacs_.text() + " holds no series " + seriesUid);
}

RetrieveReport PacsClient::retrieveSeries(const std::string& seriesUid, const std::string& folder,
                                          const RetrieveOptions& options,
                                          const Progress& progress) {
    const auto start = std::chrono::steady_clock::now();
    const SeriesRecord series = findSeries(seriesUid);
    if (series.imageCount == 0)
        throw PacsNotFoundError("PACS " + pacs_.text() + " lists no image in series " + seriesUid);
    DcmDataset keys;
    keys.putAndInsertString(DCM_QueryRetrieveLevel, "SERIES");
    keys.putAndInsertString(DCM_StudyInstanceUID, series.studyUid.c_str());
    keys.putAndInsertString(DCM_SeriesInstanceUID, seriesUid.c_str());
    progress("retrieve", 0.0);
    const RetrieveOutcome out =
        options.movePort > 0
            ? retrieveByMove(pacs_, options_, keys, folder, series.imageCount, options.movePort,
                             progress)
            : retrieveByGet(pacs_, options_, keys, folder, series.imageCount, progress);
    checkComplete(pacs_, seriesUid, series.imageCount, out);
    progress("retrieve", 1.0);
    RetrieveReport report;
    report.seriesUid = seriesUid;
    report.expected = std::max(series.imageCount, out.completed + out.warning);
    report.files = out.files;
    std::sort(report.files.begin(), report.files.end());
    report.files.erase(std::unique(report.files.begin(), report.files.end()), report.files.end());
    report.received = int(report.files.size());
    report.seconds = secondsSince(start);
    return report;
}

} // namespace wvc::pacs
