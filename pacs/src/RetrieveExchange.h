#pragma once
/// @file RetrieveExchange.h
/// @brief The two ways of retrieving a series: C-GET on one association, or C-MOVE to
/// wvc's own storage SCP.

#include "wvc/core/Progress.h"
#include "wvc/pacs/PacsClient.h"

#include <dcmtk/config/osconfig.h>

#include <dcmtk/dcmdata/dcdatset.h>

#include <string>
#include <vector>

namespace wvc::pacs {

/// @brief What the PACS said and what arrived.
struct RetrieveOutcome {
    std::vector<std::string> files; ///< written, in order of arrival
    int completed = 0;              ///< sub-operations the PACS reports completed
    int failed = 0;                 ///< ... failed
    int warning = 0;                ///< ... completed with a warning
    unsigned status = 0;            ///< status of the final response
};

/// C-GET of `keys` (series level) into `folder`; `expected` (-1 unknown) drives progress.
/// Throws the PacsErrors, CancelledError (after aborting the association).
RetrieveOutcome retrieveByGet(const PacsNode& pacs, const PacsClientOptions& options,
                              DcmDataset& keys, const std::string& folder, int expected,
                              const Progress& progress);

/// C-MOVE of `keys` to wvc's AE title, received by a storage SCP on `port` for the time of
/// the move (it accepts only the PACS's AE title calling wvc's).
RetrieveOutcome retrieveByMove(const PacsNode& pacs, const PacsClientOptions& options,
                               DcmDataset& keys, const std::string& folder, int expected, int port,
                               const Progress& progress);

} // namespace wvc::pacs
