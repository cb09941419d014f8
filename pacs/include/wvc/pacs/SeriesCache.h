#pragma once
/// @file SeriesCache.h
/// @brief Series retrieved from a PACS, kept on disk keyed by Series Instance UID.

#include "wvc/core/Progress.h"
#include "wvc/pacs/PacsClient.h"

#include <string>

namespace wvc::pacs {

/// @brief A folder of retrieved series, `<root>/<Series Instance UID>/`, each holding the
/// series' files and `wvc-series.json` (the PACS, the image count, the files). A series
/// folder appears only complete: it is retrieved into a temporary folder beside it, its count
/// checked against the PACS's, and renamed into place (a temporary folder left by a process
/// that died is removed by the next fetch of that series). A cached series is used again
/// without asking the PACS.
class SeriesCache {
public:
    /// `root` is created when the first series is retrieved. Empty: defaultRoot().
    explicit SeriesCache(std::string root = {});

    /// $WVC_PACS_CACHE, else $XDG_CACHE_HOME/wvc/pacs, else $HOME/.cache/wvc/pacs.
    static std::string defaultRoot();
    const std::string& root() const { return root_; }

    /// Where the series goes (whether or not it is there). Throws InputError for a bad UID.
    std::string folderFor(const std::string& seriesUid) const;
    /// Whether the series is cached complete (its manifest lists files that are all there).
    bool contains(const std::string& seriesUid) const;
    /// The series' folder: the cached one, or retrieved now (C-GET unless options say
    /// C-MOVE). `retrieved`, when given, is set to whether the PACS was asked.
    std::string fetch(PacsClient& client, const std::string& seriesUid,
                      const RetrieveOptions& options = {}, const Progress& progress = {},
                      bool* retrieved = nullptr);

private:
    std::string root_;
};

} // namespace wvc::pacs
