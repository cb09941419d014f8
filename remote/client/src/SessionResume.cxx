#include "wvc/client/SessionResume.h"

#include "wvc/client/RemoteSession.h"

namespace wvc {

void SessionResume::record(const protocol::CommandDone& done) {
    done_ = done;
    haveDone_ = true;
    direction_ = done.direction < 0 ? -1 : 1;
    flipped_ = done.flipped != 0;
}

void SessionResume::record(const DecodedFrame& frame) {
    if (!frame.error.empty())
        return;
    cameraIndex_ = frame.info.cameraIndex;
    direction_ = frame.info.direction < 0 ? -1 : 1;
    flipped_ = frame.info.flipped != 0;
}

void SessionResume::clear() {
    *this = SessionResume();
}

ViewerSettings SessionResume::helloSettings(ViewerSettings base) const {
    if (!haveDone_)
        return base;
    base.mainView = done_.mainView;
    base.sizeMode = done_.sizeMode;
    base.seriesLength = done_.seriesLength;
    if (const auto codec = codecIdFromWire(done_.codec))
        base.codec = *codec;
    base.quality = done_.quality;
    return base;
}

void SessionResume::apply(RemoteSession& session) const {
    if (empty()) {
        session.refresh();
        return;
    }
    if (direction_ < 0)
        session.setDirection(-1);
    const int camera = cameraIndex_ >= 0 ? cameraIndex_ : done_.cameraIndex;
    session.step(camera);
    if (flipped_)
        session.flip();
}

} // namespace wvc
