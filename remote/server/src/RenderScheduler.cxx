#include "RenderScheduler.h"

#include "wvc/core/Error.h"
#include "wvc/protocol/MessageEncoder.h"

#include <algorithm>

namespace wvc {

RenderScheduler::RenderScheduler(RenderWorker& worker, Deliver deliver)
    : worker_(worker), deliver_(std::move(deliver)) {}

void RenderScheduler::add(std::shared_ptr<ClientSession> session) {
    std::lock_guard<std::mutex> lock(sessionsMutex_);
    sessions_.push_back(std::move(session));
}

void RenderScheduler::prune() {
    std::lock_guard<std::mutex> lock(sessionsMutex_);
    sessions_.erase(std::remove_if(sessions_.begin(), sessions_.end(),
                                   [](const auto& s) { return s->closed.load(); }),
                    sessions_.end());
    if (next_ >= sessions_.size())
        next_ = 0;
}

void RenderScheduler::wake() {
    if (scheduled_.exchange(true))
        return;
    std::weak_ptr<RenderScheduler> self = weak_from_this();
    worker_.post([self](FrameSource& source) {
        if (auto s = self.lock())
            s->runOne(source);
    });
}

void RenderScheduler::shutdown() {
    std::lock_guard<std::mutex> lock(activeMutex_);
    stopped_ = true;
}

std::shared_ptr<ClientSession> RenderScheduler::pickNext() {
    std::lock_guard<std::mutex> lock(sessionsMutex_);
    const std::size_t n = sessions_.size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t at = (next_ + i) % n;
        if (sessions_[at]->hasReadyJob()) {
            next_ = (at + 1) % n;
            return sessions_[at];
        }
    }
    return nullptr;
}

bool RenderScheduler::anyReady() {
    std::lock_guard<std::mutex> lock(sessionsMutex_);
    return std::any_of(sessions_.begin(), sessions_.end(),
                       [](const auto& s) { return s->hasReadyJob(); });
}

void RenderScheduler::runOne(FrameSource& source) {
    {
        std::lock_guard<std::mutex> lock(activeMutex_);
        if (stopped_)
            return;
        if (std::shared_ptr<ClientSession> session = pickNext()) {
            FrameJob job;
            if (session->popJob(job))
                process(*session, job, source);
        }
    }
    scheduled_.store(false);
    if (anyReady())
        wake();
}

void RenderScheduler::deliverMessage(ClientSession& session, const protocol::Message& message) {
    auto bytes =
        std::make_shared<std::vector<std::uint8_t>>(protocol::MessageEncoder::encode(message));
    const std::size_t size = bytes->size();
    if (const auto* frame = std::get_if<protocol::Frame>(&message)) {
        session.traffic.record(frame->width, frame->height, size); // before the client has it
        ++session.inFlightFrames;
    }
    session.inFlightBytes += static_cast<std::int64_t>(size);
    deliver_(session.id(), std::move(bytes));
}

void RenderScheduler::deliverReading(ClientSession& session, const FrameSource& source) {
    if (!session.wantsReading())
        return;
    const std::optional<ReadingSummary> summary = source.readingSummary();
    if (!summary)
        return;
    auto fraction = [](double v) { return static_cast<float>(std::clamp(v, 0.0, 1.0)); };
    const protocol::ReadingStatus status{fraction(summary->seen), fraction(summary->forward),
                                         fraction(summary->backward)};
    if (session.lastReadingSent && *session.lastReadingSent == status)
        return;
    session.lastReadingSent = status;
    deliverMessage(session, status);
}

void RenderScheduler::process(ClientSession& session, FrameJob& job, FrameSource& source) {
    if (job.kind == FrameJob::Kind::Error) {
        deliverMessage(session, job.error);
        return;
    }
    if (job.kind == FrameJob::Kind::Done) {
        session.withState([&job](SessionState& s) {
            job.done.framesSent = s.framesForCommand;
            job.done.lastFrameIndex = s.lastFrameIndex;
            s.framesForCommand = 0;
        });
        deliverMessage(session, job.done);
        return;
    }
    protocol::ErrorCode failure = protocol::ErrorCode::RenderFailed;
    try {
        const ComposedFrame frame = source.render(job.state, job.meta.size, job.meta.mainView);
        failure = protocol::ErrorCode::EncodeFailed;
        encoder_.encode(frame, job.meta);
        job.meta.frameIndex = session.commitFrame(job.state, job.meta.stateId);
        deliverMessage(session, job.meta);
        deliverReading(session, source);
    } catch (const std::exception& e) {
        const std::string text = std::string(e.what()).substr(0, protocol::kMaxTextBytes);
        deliverMessage(session, protocol::ErrorReport{failure, job.meta.commandSeq, text});
    }
}

} // namespace wvc
