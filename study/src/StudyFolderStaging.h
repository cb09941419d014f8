#pragma once
/// @file StudyFolderStaging.h
/// @brief Private: one write of a study folder. Every file goes to a temporary beside its
/// place first; only when all of them are complete are they renamed into place, study.json
/// last. A write that fails (a full disk, a read-only folder) removes its temporaries and
/// any folder it created, and leaves an earlier study in the folder as it was.

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace wvc {

/// @brief Temporaries of one study write and their commit.
class StudyFolderStaging {
public:
    /// Creates `dir` (and missing parents) and checks that files can be created in it;
    /// throws IoError with the system's reason otherwise. Removes temporaries that an
    /// interrupted earlier write left beside the study files `names`.
    StudyFolderStaging(std::string dir, const std::vector<std::string>& names);
    /// Removes what commit() did not take: temporaries, and the folders this write created.
    ~StudyFolderStaging();
    StudyFolderStaging(const StudyFolderStaging&) = delete;
    StudyFolderStaging& operator=(const StudyFolderStaging&) = delete;

    /// The temporary path to write the study file `name` to (one per name).
    std::string stage(const std::string& name);
    /// Stages `name` and calls `writer(temporaryPath)`; an IoError it throws is thrown again
    /// naming the study file rather than its temporary.
    template <class Writer> void write(const std::string& name, Writer&& writer);
    /// {"name": {"bytes", "crc32"}} of every staged file, read back from the disk.
    nlohmann::json manifest() const;
    /// Writes `studyJson` to a temporary, removes the old study.json, then renames every
    /// staged file into place, study.json last. Throws IoError.
    void commit(const std::string& studyJson);

    /// `dir/name`
    std::string pathOf(const std::string& name) const;

private:
    [[noreturn]] void rethrowNaming(const std::string& name, const std::string& tmp,
                                    const std::string& message) const;
    void makeFolders();
    void probeWritable() const;

    std::string dir_;
    std::vector<std::string> createdFolders_;                 ///< deepest last
    std::vector<std::pair<std::string, std::string>> staged_; ///< (name, temporary path)
    bool committed_ = false;
};

template <class Writer> void StudyFolderStaging::write(const std::string& name, Writer&& writer) {
    const std::string tmp = stage(name);
    try {
        writer(tmp);
    } catch (const std::exception& e) {
        rethrowNaming(name, tmp, e.what());
    }
}

} // namespace wvc
