// retrieveSeriesInto: a retrieve that leaves either the whole series at its folder or nothing.
#include "wvc/pacs/PacsClient.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"

#include <filesystem>
#include <system_error>

namespace wvc::pacs {

namespace fs = std::filesystem;

RetrieveReport retrieveSeriesInto(PacsClient& client, const std::string& seriesUid,
                                  const std::string& folder, const RetrieveOptions& options,
                                  const Progress& progress) {
    fs::path target = fs::path(folder).lexically_normal();
    if (target.filename().empty()) // "DIR/"
        target = target.parent_path();
    std::error_code ec;
    if (fs::exists(target, ec) && !(fs::is_directory(target, ec) && fs::is_empty(target, ec)))
        throw IoError("cannot retrieve into " + folder + ": it exists and is not an empty folder");
    const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
    if (!fs::is_directory(parent, ec))
        throw IoError("cannot retrieve into " + folder + ": folder " + parent.string() +
                      " does not exist");
    const fs::path tmp(temporaryPathBeside(target.string()));
    if (!fs::create_directory(tmp, ec))
        throw IoError("cannot create " + tmp.string() + ": " + ec.message());
    try {
        RetrieveReport report = client.retrieveSeries(seriesUid, tmp.string(), options, progress);
        if (fs::exists(target, ec))
            fs::remove(target, ec); // the empty folder it replaces
        fs::rename(tmp, target, ec);
        if (ec)
            throw IoError("cannot rename " + tmp.string() + " to " + folder + ": " + ec.message());
        for (std::string& f : report.files)
            f = (target / fs::path(f).filename()).string();
        return report;
    } catch (...) {
        fs::remove_all(tmp, ec);
        throw;
    }
}

} // namespace wvc::pacs
