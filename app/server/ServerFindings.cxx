#include "ServerFindings.h"

#include "wvc/core/Error.h"
#include "wvc/rendering/FindingMarks.h"
#include "wvc/rendering/StudyFrameSource.h"
#include "wvc/server/RenderWorker.h"

#include <iostream>

namespace wvc {

ServerFindings::ServerFindings(const std::string& studyDir, const Study& study) : study_(study) {
    try {
        store_ = std::make_unique<FindingsStore>(studyDir);
    } catch (const Error& e) {
        std::cerr << "wvc-server: findings not shown or saved: " << e.what() << std::endl;
    }
}

SceneMarks ServerFindings::marks() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return store_ ? FindingMarks::of(store_->findings()) : SceneMarks{};
}

void ServerFindings::add(const ViewerBookmark& bookmark) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!store_)
            return;
        try {
            const int id = store_->add(FindingMarks::bookmark(
                study_, bookmark.state, "handheld " + std::to_string(bookmark.clientId),
                bookmark.note));
            std::cerr << "wvc-server: client " << bookmark.clientId << " bookmarked camera "
                      << bookmark.state.cameraIndex << " as finding " << id << std::endl;
        } catch (const Error& e) {
            std::cerr << "wvc-server: bookmark not saved: " << e.what() << std::endl;
            return;
        }
    }
    if (worker_)
        worker_->post([marks = this->marks()](FrameSource& source) {
            if (auto* study = dynamic_cast<StudyFrameSource*>(&source))
                study->setMarks(marks);
        });
}

} // namespace wvc
