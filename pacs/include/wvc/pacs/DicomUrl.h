#pragma once
/// @file DicomUrl.h
/// @brief `dicom://AET@HOST:PORT/SERIES_UID`: a series on a PACS as an input to prepare.

#include "wvc/core/Progress.h"
#include "wvc/pacs/PacsNode.h"

#include <functional>
#include <string>

namespace wvc::pacs {

/// @brief A series on a PACS.
struct DicomUrl {
    PacsNode pacs;
    std::string seriesUid;
    /// "dicom://AET@HOST:PORT/SERIES_UID".
    std::string text() const;
};

/// Whether `input` starts with "dicom://".
bool isDicomUrl(const std::string& input);
/// Parses "dicom://AET@HOST:PORT/SERIES_UID". Throws InputError naming what is wrong.
DicomUrl parseDicomUrl(const std::string& input);

/// @brief How resolveScanInput reaches a PACS.
struct ScanInputOptions {
    std::string callingAeTitle = "WVC"; ///< wvc's AE title
    int timeoutS = 30;
    std::string cacheRoot;                          ///< SeriesCache root; empty: its default
    Progress progress;                              ///< stage "retrieve", cancellation
    std::function<void(const std::string&)> report; ///< one line per step (UIDs, no names)
};

/// @brief A scan input made local.
struct ScanInput {
    std::string path;   ///< what readCtVolume reads: the input itself, or the cached series
    std::string source; ///< what the study records as its source: the input as given
    bool fromPacs = false;
};

/// What a study prepared from `input` records as its source: the dicom:// URL as
/// DicomUrl::text() writes it, or the input itself. Throws InputError for a malformed URL.
std::string scanSourceOf(const std::string& input);

/// A file or folder is returned as it is. A dicom:// URL is retrieved with C-GET into the
/// series cache (or found there) and its cache folder returned. Throws InputError for a
/// malformed URL and the PacsErrors for a PACS that fails.
ScanInput resolveScanInput(const std::string& input, const ScanInputOptions& options = {});

} // namespace wvc::pacs
