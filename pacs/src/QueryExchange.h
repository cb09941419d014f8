#pragma once
/// @file QueryExchange.h
/// @brief C-FIND in the Study Root model: the query keys wvc sends and what it reads back.

#include "Association.h"

#include "wvc/pacs/PacsRecords.h"

#include <dcmtk/config/osconfig.h>

#include <dcmtk/dcmdata/dcdatset.h>

#include <memory>
#include <string>
#include <vector>

namespace wvc::pacs {

/// Keys of a study-level query: the matching keys of `query` and the return keys wvc lists.
std::unique_ptr<DcmDataset> studyQueryKeys(const FindQuery& query);
/// Keys of a series-level query within a study (or, with an empty study UID, of one series).
std::unique_ptr<DcmDataset> seriesQueryKeys(const std::string& studyUid,
                                            const std::string& seriesUid,
                                            const std::string& modality);
/// A study answer as a record (its series empty). Values trimmed; text converted to UTF-8
/// when the answer names another character set.
StudyRecord studyFromAnswer(DcmDataset& answer);
SeriesRecord seriesFromAnswer(DcmDataset& answer);

/// Sends one C-FIND and collects the answers (at most `limit`; more are dropped). Throws the
/// PacsErrors (PacsRefusedError for a failure status).
std::vector<std::unique_ptr<DcmDataset>> runFind(Association& association, DcmDataset& keys,
                                                 std::size_t limit);

/// The Study Root C-FIND context (and Verification, so echo can share it).
ProposedContext findContext();
/// Uncompressed transfer syntaxes, explicit first.
std::vector<std::string> uncompressedTransferSyntaxes();

} // namespace wvc::pacs
