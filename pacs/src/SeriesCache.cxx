#include "wvc/pacs/SeriesCache.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/types.h>
#include <system_error>

namespace wvc::pacs {

namespace fs = std::filesystem;

namespace {

const char* const kManifest = "wvc-series.json";

std::string env(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
}

void writeManifest(const fs::path& folder, const PacsClient& client, const RetrieveReport& report) {
    nlohmann::json j;
    j["seriesInstanceUid"] = report.seriesUid;
    j["pacs"] = client.pacs().text();
    j["images"] = report.received;
    nlohmann::json files = nlohmann::json::array();
    for (const std::string& f : report.files)
        files.push_back(fs::path(f).filename().string());
    j["files"] = files;
    writeFileAtomically((folder / kManifest).string(), j.dump(1) + "\n");
}

/// Removes temporary folders of this series that a process which has since died left behind
/// ("<uid>.tmp-<pid>-<n>", see temporaryPathBeside).
void removeStaleTemporaries(const fs::path& root, const std::string& seriesUid) {
    const std::string stem = seriesUid + ".tmp-";
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(root, ec)) {
        const std::string name = e.path().filename().string();
        if (name.rfind(stem, 0) != 0)
            continue;
        const long pid = std::strtol(name.c_str() + stem.size(), nullptr, 10);
        if (pid > 0 && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH)
            fs::remove_all(e.path(), ec);
    }
}

} // namespace

SeriesCache::SeriesCache(std::string root) : root_(root.empty() ? defaultRoot() : root) {}

std::string SeriesCache::defaultRoot() {
    if (!env("WVC_PACS_CACHE").empty())
        return env("WVC_PACS_CACHE");
    if (!env("XDG_CACHE_HOME").empty())
        return env("XDG_CACHE_HOME") + "/wvc/pacs";
    if (!env("HOME").empty())
        return env("HOME") + "/.cache/wvc/pacs";
    return (fs::temp_directory_path() / "wvc-pacs-cache").string();
}

std::string SeriesCache::folderFor(const std::string& seriesUid) const {
    checkUid(seriesUid, "the series UID");
    return (fs::path(root_) / seriesUid).string();
}

bool SeriesCache::contains(const std::string& seriesUid) const {
    const fs::path folder = folderFor(seriesUid);
    std::ifstream in(folder / kManifest);
    if (!in)
        return false;
    try {
        const nlohmann::json j = nlohmann::json::parse(in);
        if (j.at("seriesInstanceUid").get<std::string>() != seriesUid)
            return false;
        const auto& files = j.at("files");
        const auto& images = j.at("images");
        if (!files.is_array() || files.empty() || !images.is_number_integer() ||
            images.get<std::int64_t>() != std::int64_t(files.size()))
            return false;
        std::error_code ec;
        for (const auto& f : files)
            if (!fs::is_regular_file(folder / f.get<std::string>(), ec))
                return false;
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

std::string SeriesCache::fetch(PacsClient& client, const std::string& seriesUid,
                               const RetrieveOptions& options, const Progress& progress,
                               bool* retrieved) {
    const fs::path folder = folderFor(seriesUid);
    if (retrieved)
        *retrieved = false;
    if (contains(seriesUid))
        return folder.string();
    std::error_code ec;
    fs::create_directories(root_, ec);
    if (!fs::is_directory(root_, ec))
        throw IoError("cannot create the PACS cache folder " + root_);
    if (fs::exists(folder, ec))
        fs::remove_all(folder, ec); // not complete (its manifest is missing or wrong)
    removeStaleTemporaries(root_, seriesUid);
    const fs::path tmp(temporaryPathBeside(folder.string()));
    if (!fs::create_directory(tmp, ec))
        throw IoError("cannot create " + tmp.string() + ": " + ec.message());
    try {
        const RetrieveReport report =
            client.retrieveSeries(seriesUid, tmp.string(), options, progress);
        writeManifest(tmp, client, report);
        fs::rename(tmp, folder, ec);
        if (ec && !contains(seriesUid)) // another process may have put it there meanwhile
            throw IoError("cannot rename " + tmp.string() + " to " + folder.string() + ": " +
                          ec.message());
        if (ec)
            fs::remove_all(tmp, ec);
    } catch (...) {
        fs::remove_all(tmp, ec);
        throw;
    }
    if (retrieved)
        *retrieved = true;
    return folder.string();
}

} // namespace wvc::pacs
