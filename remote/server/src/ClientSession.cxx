#include "ClientSession.h"

namespace wvc {

ClientSession::ClientSession(std::uint32_t id, const protocol::Secret& secret,
                             SessionSettings settings, NavigationState start,
                             const ServerLimits& limits, std::uint8_t features)
    : id_(id), secret_(secret), limits_(limits), features_(features) {
    state_.clientId = id;
    state_.settings = settings;
    state_.planned = start;
    state_.lastRendered = HistoryEntry{start, state_.plannedStateId};
}

bool ClientSession::hasReadyJob() {
    if (closed.load() || backpressured())
        return false;
    std::lock_guard<std::mutex> lock(mutex_);
    return !state_.jobs.empty();
}

bool ClientSession::popJob(FrameJob& out) {
    if (closed.load() || backpressured())
        return false;
    std::lock_guard<std::mutex> lock(mutex_);
    if (state_.jobs.empty())
        return false;
    out = std::move(state_.jobs.front());
    state_.jobs.pop_front();
    if (out.kind == FrameJob::Kind::Render)
        --state_.pendingRenderJobs;
    return true;
}

std::uint32_t ClientSession::commitFrame(const NavigationState& state, std::uint32_t stateId) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::uint32_t index = state_.nextFrameIndex++;
    state_.lastFrameIndex = index;
    state_.lastRendered = HistoryEntry{state, stateId};
    state_.history[index] = state_.lastRendered;
    while (state_.history.size() > static_cast<std::size_t>(limits_.historyFrames))
        state_.history.erase(state_.history.begin());
    ++state_.framesForCommand;
    return index;
}

} // namespace wvc
