#include "CommandPlanner.h"

#include "wvc/protocol/DragPositions.h"

namespace wvc {

using protocol::Command;
using protocol::CommandKind;
using protocol::CommandStatus;

namespace {
/// Drag pen positions are full-frame pixels: the main view is 480 wide there.
constexpr int kFullMainSide = 480;
} // namespace

bool CommandPlanner::atEnd(const NavigationState& state) const {
    NavigationState probe = state;
    return !stepAlongCenterline(probe, stops_);
}

FrameJob CommandPlanner::renderJob(const SessionState& s, const Command& c, bool still) const {
    FrameJob job;
    job.kind = FrameJob::Kind::Render;
    job.state = s.planned;
    protocol::Frame& m = job.meta;
    m.stateId = s.plannedStateId;
    m.commandSeq = c.seq;
    m.mainView = s.settings.mainView;
    const protocol::FrameSizeMode mode = s.settings.sizeMode;
    const bool full =
        mode == protocol::FrameSizeMode::Full || (mode == protocol::FrameSizeMode::Auto && still);
    m.size = full ? FrameSize::Full : FrameSize::Half;
    m.codec = s.settings.codec;
    m.quality = s.settings.quality;
    m.cameraIndex = s.planned.cameraIndex;
    m.direction = s.planned.direction;
    m.flipped = s.planned.flipped;
    m.flags =
        (still ? protocol::kFrameStill : 0) | (atEnd(s.planned) ? protocol::kFrameEndOfPath : 0);
    return job;
}

void CommandPlanner::pushFrames(SessionState& s, std::vector<FrameJob> frames,
                                std::uint32_t seriesId) const {
    const auto count = static_cast<std::uint16_t>(frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
        protocol::Frame& m = frames[i].meta;
        m.seriesId = seriesId;
        m.seriesPos = static_cast<std::uint16_t>(i + 1);
        m.seriesCount = count;
        if (i + 1 == frames.size())
            m.flags |= protocol::kFrameLastOfCommand;
        s.jobs.push_back(std::move(frames[i]));
        ++s.pendingRenderJobs;
    }
}

void CommandPlanner::pushDone(SessionState& s, const Command& c, CommandStatus status) const {
    FrameJob job;
    job.kind = FrameJob::Kind::Done;
    protocol::CommandDone& d = job.done;
    d.seq = c.seq;
    d.kind = c.kind;
    d.status = status;
    d.cameraIndex = s.planned.cameraIndex;
    d.direction = s.planned.direction;
    d.flipped = s.planned.flipped;
    d.atEnd = atEnd(s.planned);
    d.mainView = s.settings.mainView;
    d.sizeMode = s.settings.sizeMode;
    d.codec = s.settings.codec;
    d.quality = s.settings.quality;
    d.seriesLength = s.settings.seriesLength;
    s.jobs.push_back(std::move(job));
}

void CommandPlanner::pushError(SessionState& s, const Command& c, protocol::ErrorCode code,
                               const std::string& text) const {
    FrameJob job;
    job.kind = FrameJob::Kind::Error;
    job.error = protocol::ErrorReport{code, c.seq, text};
    s.jobs.push_back(std::move(job));
}

bool CommandPlanner::reserveFrames(SessionState& s, const Command& c, std::size_t count) const {
    if (s.pendingRenderJobs + static_cast<long long>(count) <= maxPendingFrames_)
        return true;
    pushError(s, c, protocol::ErrorCode::TooManyPendingFrames,
              "more than " + std::to_string(maxPendingFrames_) + " frames pending");
    pushDone(s, c, CommandStatus::Rejected);
    return false;
}

void CommandPlanner::planPlay(SessionState& s, const Command& c) const {
    const int length = c.seriesLength > 0 ? c.seriesLength : s.settings.seriesLength;
    if (!reserveFrames(s, c, static_cast<std::size_t>(length)))
        return;
    if (c.direction != 0)
        s.planned.direction = c.direction;
    std::vector<FrameJob> frames;
    for (int i = 0; i < length && stepAlongCenterline(s.planned, stops_); ++i) {
        changeState(s);
        frames.push_back(renderJob(s, c, false));
    }
    if (!frames.empty())
        pushFrames(s, std::move(frames), s.nextSeriesId++);
    pushDone(s, c, CommandStatus::Ok);
}

void CommandPlanner::planPause(SessionState& s, const Command& c) const {
    // Frames not rendered yet are moot: the client drops what follows the paused frame.
    std::deque<FrameJob> kept;
    bool cancelled = false;
    for (FrameJob& job : s.jobs) {
        if (job.kind == FrameJob::Kind::Render) {
            cancelled = true;
            continue;
        }
        if (job.kind == FrameJob::Kind::Done && cancelled) {
            job.done.status = CommandStatus::Cancelled;
            cancelled = false;
        }
        kept.push_back(std::move(job));
    }
    s.jobs = std::move(kept);
    s.pendingRenderJobs = 0;
    CommandStatus status = CommandStatus::Ok;
    const auto it = s.history.find(c.frameIndex);
    const HistoryEntry& back = it != s.history.end() ? it->second : s.lastRendered;
    if (it == s.history.end()) {
        status = CommandStatus::Rejected;
        pushError(s, c, protocol::ErrorCode::UnknownFrameIndex,
                  "no frame " + std::to_string(c.frameIndex) + "; paused at the last frame sent");
    }
    s.planned = back.state;
    s.plannedStateId = back.stateId;
    std::vector<FrameJob> frames;
    frames.push_back(renderJob(s, c, true));
    pushFrames(s, std::move(frames), s.nextSeriesId++);
    pushDone(s, c, status);
}

void CommandPlanner::planDrag(SessionState& s, const Command& c) const {
    std::vector<protocol::DragPoint> pen;
    for (const protocol::PenPosition& p : c.pen)
        pen.push_back({static_cast<double>(p.x), static_cast<double>(p.y)});
    const std::vector<protocol::DragPoint> points =
        c.intermediate ? protocol::intermediatePath(pen)
                       : std::vector<protocol::DragPoint>(pen.begin() + 1, pen.end());
    if (!reserveFrames(s, c, points.size()))
        return;
    const bool overview = s.settings.mainView == ViewType::Overview;
    protocol::DragPoint previous = pen.front();
    std::vector<FrameJob> frames;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto dx = static_cast<float>(points[i].x - previous.x);
        const auto dy = static_cast<float>(points[i].y - previous.y);
        if (c.kind == CommandKind::RotateDrag)
            applyRotateDrag(s.planned, overview, dx, dy, kFullMainSide);
        else
            applyZoomDrag(s.planned, overview, dy, kFullMainSide);
        previous = points[i];
        changeState(s);
        FrameJob job = renderJob(s, c, c.penUp && i + 1 == points.size());
        job.meta.flags |= protocol::kFrameHasPen;
        job.meta.penX = static_cast<float>(points[i].x);
        job.meta.penY = static_cast<float>(points[i].y);
        frames.push_back(std::move(job));
    }
    pushFrames(s, std::move(frames), s.nextSeriesId++);
    pushDone(s, c, CommandStatus::Ok);
}

void CommandPlanner::planStill(SessionState& s, const Command& c) const {
    if (!reserveFrames(s, c, 1))
        return;
    if (c.kind == CommandKind::Step) {
        jumpToCamera(s.planned, c.cameraIndex, stops_.cameraCount());
        changeState(s);
    } else if (c.kind == CommandKind::Flip) {
        s.planned.flipped = !s.planned.flipped;
        changeState(s);
    } else if (c.kind == CommandKind::MainView) {
        s.settings.mainView = c.mainView;
    }
    std::vector<FrameJob> frames;
    frames.push_back(renderJob(s, c, true));
    pushFrames(s, std::move(frames), s.nextSeriesId++);
    pushDone(s, c, CommandStatus::Ok);
}

void CommandPlanner::planBookmark(SessionState& s, const Command& c) const {
    const auto it = s.history.find(c.frameIndex);
    ViewerBookmark bookmark;
    bookmark.clientId = s.clientId;
    bookmark.frameIndex = c.frameIndex;
    bookmark.exact = it != s.history.end();
    bookmark.state = bookmark.exact ? it->second.state : s.lastRendered.state;
    bookmark.note = c.note;
    if (onBookmark_)
        onBookmark_(bookmark);
    pushDone(s, c, bookmark.exact ? CommandStatus::Ok : CommandStatus::Rejected);
}

void CommandPlanner::planNextMissed(SessionState& s, const Command& c) const {
    if (!reserveFrames(s, c, 1))
        return;
    const std::optional<NavigationState> aim = aim_ ? aim_(s.planned) : std::nullopt;
    if (!aim) { // no reading here, or no missed region left: nothing to show
        pushDone(s, c, CommandStatus::Rejected);
        return;
    }
    s.planned = *aim;
    changeState(s);
    std::vector<FrameJob> frames;
    frames.push_back(renderJob(s, c, true));
    pushFrames(s, std::move(frames), s.nextSeriesId++);
    pushDone(s, c, CommandStatus::Ok);
}

bool CommandPlanner::applySetting(SessionState& s, const Command& c) const {
    switch (c.kind) {
    case CommandKind::Direction:
        s.planned.direction = c.direction;
        changeState(s);
        return true;
    case CommandKind::FrameSize:
        s.settings.sizeMode = c.sizeMode;
        return true;
    case CommandKind::SeriesLength:
        s.settings.seriesLength = c.seriesLength;
        return true;
    case CommandKind::Codec:
        s.settings.codec = c.codec;
        s.settings.quality = c.quality;
        return true;
    default:
        return false;
    }
}

void CommandPlanner::plan(SessionState& s, const Command& c) const {
    switch (c.kind) {
    case CommandKind::Play:
        planPlay(s, c);
        return;
    case CommandKind::Pause:
        planPause(s, c);
        return;
    case CommandKind::RotateDrag:
    case CommandKind::ZoomDrag:
        planDrag(s, c);
        return;
    case CommandKind::Step:
    case CommandKind::Flip:
    case CommandKind::MainView:
    case CommandKind::Refresh:
        planStill(s, c);
        return;
    case CommandKind::NextMissed:
        planNextMissed(s, c);
        return;
    case CommandKind::Goodbye:
        pushDone(s, c, CommandStatus::Ok);
        return;
    case CommandKind::Bookmark:
        planBookmark(s, c);
        return;
    default:
        if (applySetting(s, c))
            pushDone(s, c, CommandStatus::Ok);
        return;
    }
}

} // namespace wvc
