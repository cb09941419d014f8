#pragma once
/// @file PacsClient.h
/// @brief wvc as a DICOM service class user of one PACS: C-ECHO, C-FIND, C-GET or C-MOVE
/// (to wvc's own storage SCP) and C-STORE, over DCMTK. One association per call.

#include "wvc/core/Progress.h"
#include "wvc/pacs/PacsNode.h"
#include "wvc/pacs/PacsRecords.h"

#include <string>
#include <vector>

namespace wvc::pacs {

/// @brief How wvc presents itself and how long it waits.
struct PacsClientOptions {
    std::string callingAeTitle = "WVC"; ///< wvc's own AE title, as the PACS knows it
    int timeoutS = 30;                  ///< for connecting and for each answer of the PACS
};

/// @brief How to retrieve a series.
struct RetrieveOptions {
    /// 0: C-GET on the one association (needs nothing configured on the PACS). Else C-MOVE:
    /// the PACS sends the images to wvc's own storage SCP listening on this port, which the
    /// PACS must know under wvc's AE title.
    int movePort = 0;
};

/// @brief What a retrieve delivered.
struct RetrieveReport {
    std::string seriesUid;
    int expected = 0;               ///< images the PACS lists for the series
    int received = 0;               ///< images written
    std::vector<std::string> files; ///< their paths, named <SOP Instance UID>.dcm
    double seconds = 0;
};

/// @brief What a store sent.
struct StoreReport {
    int sent = 0;   ///< instances the PACS stored (success or warning)
    int warned = 0; ///< of those, stored with a warning status (e.g. coerced)
    double seconds = 0;
};

/// @brief Talks to one PACS. Every call opens its own association and closes it; failures
/// throw the types of PacsErrors.h with one sentence naming the PACS. Logs nothing but UIDs
/// (DCMTK's own log is silenced). Not thread-safe: one call at a time per object.
class PacsClient {
public:
    PacsClient(PacsNode pacs, PacsClientOptions options = {});

    const PacsNode& pacs() const { return pacs_; }
    const PacsClientOptions& options() const { return options_; }

    /// C-ECHO. Returns the round trip in seconds (association included).
    double echo();
    /// Studies matching `query`, each with its series (one C-FIND at study level, then one at
    /// series level per study, with image counts), ordered by date then UID.
    std::vector<StudyRecord> findStudies(const FindQuery& query);
    /// The series with this UID (one C-FIND at series level). Throws PacsNotFoundError.
    SeriesRecord findSeries(const std::string& seriesUid);
    /// Retrieves every image of the series into `folder` (an existing empty folder), as
    /// `<SOP Instance UID>.dcm`, exactly as the PACS sent them. Reports stage "retrieve"
    /// with the fraction of images received; honours progress.cancel between images
    /// (CancelledError). Throws PacsNotFoundError for an unknown UID, PacsIncompleteError
    /// when fewer images arrived than the PACS lists; the folder then holds what came and
    /// the caller throws it away (SeriesCache and retrieveSeriesInto do).
    RetrieveReport retrieveSeries(const std::string& seriesUid, const std::string& folder,
                                  const RetrieveOptions& options = {},
                                  const Progress& progress = {});
    /// C-STORE of DICOM files (Part 10). Reports stage "store". Throws InputError for a file
    /// that is not DICOM (before anything is sent), PacsRefusedError when the PACS refuses one.
    StoreReport store(const std::vector<std::string>& files, const Progress& progress = {});

private:
    PacsNode pacs_;
    PacsClientOptions options_;
};

/// Retrieves the series into `folder`, which must not exist or be empty: into a temporary
/// folder beside it, checked complete, then renamed onto it. On any failure nothing new is
/// left at `folder`. Throws IoError when `folder` holds files.
RetrieveReport retrieveSeriesInto(PacsClient& client, const std::string& seriesUid,
                                  const std::string& folder, const RetrieveOptions& options = {},
                                  const Progress& progress = {});

} // namespace wvc::pacs
