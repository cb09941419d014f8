#include "wvc/pacs/DicomUrl.h"

#include "wvc/core/Error.h"
#include "wvc/pacs/SeriesCache.h"

#include <filesystem>

namespace wvc::pacs {

namespace {
const char* const kScheme = "dicom://";
const char* const kForm = " (expected dicom://AET@HOST:PORT/SERIES_UID)";
} // namespace

std::string DicomUrl::text() const {
    return kScheme + pacs.text() + "/" + seriesUid;
}

bool isDicomUrl(const std::string& input) {
    return input.rfind(kScheme, 0) == 0;
}

DicomUrl parseDicomUrl(const std::string& input) {
    if (!isDicomUrl(input))
        throw InputError("'" + input + "' is not a dicom:// URL" + kForm);
    const std::string rest = input.substr(std::string(kScheme).size());
    const auto slash = rest.find('/');
    if (slash == std::string::npos || slash + 1 >= rest.size())
        throw InputError("'" + input + "' names no series UID" + kForm);
    DicomUrl url;
    try {
        url.pacs = parsePacsNode(rest.substr(0, slash));
    } catch (const InputError& e) {
        throw InputError(std::string(e.what()) + "; in " + input);
    }
    url.seriesUid = rest.substr(slash + 1);
    while (!url.seriesUid.empty() && url.seriesUid.back() == '/')
        url.seriesUid.pop_back();
    checkUid(url.seriesUid, "the series UID of " + input);
    return url;
}

std::string scanSourceOf(const std::string& input) {
    return isDicomUrl(input) ? parseDicomUrl(input).text() : input;
}

ScanInput resolveScanInput(const std::string& input, const ScanInputOptions& options) {
    if (!isDicomUrl(input))
        return {input, input, false};
    const DicomUrl url = parseDicomUrl(input);
    PacsClientOptions client;
    client.callingAeTitle = options.callingAeTitle;
    client.timeoutS = options.timeoutS;
    PacsClient pacs(url.pacs, client);
    SeriesCache cache(options.cacheRoot);
    const bool cached = cache.contains(url.seriesUid);
    if (options.report)
        options.report(cached ? "series " + url.seriesUid + " is in the cache " + cache.root()
                              : "retrieving series " + url.seriesUid + " from " + url.pacs.text() +
                                    " (C-GET as " + client.callingAeTitle + ") into the cache " +
                                    cache.root());
    bool retrieved = false;
    const std::string folder = cache.fetch(pacs, url.seriesUid, {}, options.progress, &retrieved);
    if (options.report && retrieved) {
        std::size_t images = 0;
        std::error_code ec;
        for (const auto& e : std::filesystem::directory_iterator(folder, ec))
            images += e.path().extension() == ".dcm" ? 1 : 0;
        options.report("retrieved " + std::to_string(images) + " images of series " +
                       url.seriesUid + " into " + folder);
    }
    return {folder, url.text(), true};
}

} // namespace wvc::pacs
