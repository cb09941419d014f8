#pragma once
/// @file FindingsStore.h
/// @brief The findings of one study folder, kept in STUDY/findings.json: every change is
/// written atomically at once, several programs may change it (the workstation, wvc-server
/// for handheld bookmarks, wvc-findings), and the changes of this store can be undone.

#include "wvc/findings/FindingsFile.h"

#include <string>
#include <vector>

namespace wvc {

/// @brief Reads, changes and writes STUDY/findings.json.
///
/// Each change runs under an exclusive lock of STUDY/findings.json.lock (flock): it reads the
/// file again when another program changed it since (so no one's finding is lost), applies
/// the change, and writes the whole file with writeFileAtomically (a temporary beside it,
/// fsync, rename): after a crash or kill -9 the file holds either the state before the change
/// in flight or after it, never a torn one. A missing file is an empty list.
///
/// Undo and redo replay this store's own changes as operations (add, remove, replace) on the
/// current list, so a finding another program added meanwhile stays. The history lives in
/// memory only: it starts empty when a store is opened.
class FindingsStore {
public:
    /// Opens the findings of `studyDir` (the file need not exist). Throws InputError when
    /// findings.json is unreadable (its content is left as it is), IoError when the folder
    /// cannot be read.
    explicit FindingsStore(std::string studyDir);

    const std::string& path() const { return path_; }
    const std::vector<Finding>& findings() const { return doc_.findings; }
    /// The whole file as last read or written (findings and the next id).
    const FindingsDocument& document() const { return doc_; }
    /// The finding with `id`, or nullptr.
    const Finding* find(int id) const;

    /// Reads the file again if another program changed it; true when the list changed.
    bool reload();

    /// Adds `finding` with a new id (returned) and writes the file.
    int add(Finding finding);
    /// Removes finding `id`; throws InputError when there is none.
    void remove(int id);
    /// Replaces the finding with `finding.id`; throws InputError when there is none.
    void update(const Finding& finding);

    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    /// What undo / redo would do, e.g. "add finding 3" (empty when nothing).
    std::string undoText() const;
    std::string redoText() const;
    /// Undoes this store's last change still in effect. Returns false when there is none or
    /// another program removed what it concerns (the step is then dropped).
    bool undo();
    bool redo();

private:
    /// @brief One change, and how to take it back.
    struct Operation {
        enum class Kind { Add, Remove, Replace } kind = Kind::Add;
        Finding before; ///< Remove, Replace: the finding before the change
        Finding after;  ///< Add, Replace: the finding after it
        std::string text() const;
        Operation inverse() const;
    };
    /// Applies `op` to the list under the lock and writes; false when it no longer applies.
    bool apply(Operation& op);
    bool applyTo(FindingsDocument& doc, Operation& op) const;
    void readLocked();
    void write();

    std::string dir_;
    std::string path_;
    std::string lockPath_;
    FindingsDocument doc_;
    std::string lastText_; ///< the file as last read or written ("" when absent)
    std::vector<Operation> undo_;
    std::vector<Operation> redo_;
};

} // namespace wvc
