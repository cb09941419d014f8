#pragma once
/// @file ServerFindings.h
/// @brief wvc-server's findings: the study's findings.json drawn on every frame, and the
/// viewers' bookmarks added to it (so the workstation lists them when it opens the study, or
/// at once when it has it open: it watches the file).

#include "wvc/findings/FindingsStore.h"
#include "wvc/rendering/SceneMarks.h"
#include "wvc/server/ViewerBookmark.h"
#include "wvc/study/Study.h"

#include <memory>
#include <mutex>
#include <string>

namespace wvc {

class RenderWorker;

/// @brief Keeps STUDY/findings.json and the render worker's marks in step.
class ServerFindings {
public:
    /// Reads the study's findings (an unreadable findings.json is one stderr line: the
    /// server then draws none and keeps bookmarks to itself rather than overwrite it).
    ServerFindings(const std::string& studyDir, const Study& study);
    SceneMarks marks() const;
    /// From now on, changes are posted to `worker`'s frame source (a StudyFrameSource).
    void attach(RenderWorker& worker) { worker_ = &worker; }
    /// Adds a viewer's bookmark to findings.json (command thread) and redraws the marks.
    void add(const ViewerBookmark& bookmark);

private:
    const Study& study_;
    std::unique_ptr<FindingsStore> store_; ///< null when findings.json is unreadable
    mutable std::mutex mutex_;
    RenderWorker* worker_ = nullptr;
};

} // namespace wvc
