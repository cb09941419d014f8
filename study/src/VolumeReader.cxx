#include "wvc/study/VolumeReader.h"

#include "DicomSeriesReader.h"
#include "VolumeFileReader.h"
#include "VolumeReaderMessages.h"

#include "wvc/core/Error.h"

#include <cerrno>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

namespace wvc {
namespace {

/// Throws InputError when `path` is missing, unreadable or neither a file nor a folder.
void checkAccessible(const std::string& path) {
    if (path.empty())
        throw InputError("no input scan given");
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0)
        throw InputError("cannot open " + path + ": " + std::strerror(errno));
    const bool folder = S_ISDIR(info.st_mode);
    if (!folder && !S_ISREG(info.st_mode))
        throw InputError(path + " is neither a file nor a folder");
    if (::access(path.c_str(), folder ? (R_OK | X_OK) : R_OK) != 0)
        throw InputError("cannot read " + path + ": " + std::strerror(errno));
    if (!folder && info.st_size == 0)
        throw InputError(path + " is an empty file");
}

} // namespace

std::vector<DicomSeriesInfo> listDicomSeries(const std::string& folder) {
    checkAccessible(folder);
    struct stat info {};
    if (::stat(folder.c_str(), &info) != 0 || !S_ISDIR(info.st_mode))
        throw InputError(folder + " is not a folder");
    VolumeReaderMessages messages;
    return DicomSeriesReader(folder, messages).listSeries();
}

LoadedVolume readCtVolume(const std::string& path, const Progress& progress,
                          const VolumeReadOptions& options) {
    checkAccessible(path);
    VolumeReaderMessages messages;
    VolumeFileReader::Format format;
    if (VolumeFileReader::formatOf(path, &format)) {
        struct stat info {};
        if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
            throw InputError(path + " is a folder, not a volume file");
        if (!options.dicomSeries.empty())
            throw InputError("a series (" + options.dicomSeries + ") can only be chosen in a " +
                             "DICOM folder, and " + path + " is a volume file");
        return VolumeFileReader(path, format, messages).read(progress);
    }
    return DicomSeriesReader(path, messages, options.dicomSeries).read(progress);
}

} // namespace wvc
