#include "FieldChecks.h"

namespace wvc::protocol {

bool validView(std::uint8_t v) {
    return v < kViewTypeCount;
}

bool validSizeMode(std::uint8_t v) {
    return v <= static_cast<std::uint8_t>(FrameSizeMode::Auto);
}

namespace {
bool validSeriesLength(std::uint16_t n) {
    return n >= 1 && n <= kMaxSeriesLength;
}
bool validQuality(std::uint8_t q) {
    return q >= 1 && q <= 100;
}
} // namespace

std::string helloProblem(const Hello& h) {
    if (h.token.size() > kMaxTokenBytes)
        return "token too long";
    if (h.clientName.size() > kMaxTextBytes)
        return "client name too long";
    if (!validSizeMode(static_cast<std::uint8_t>(h.sizeMode)))
        return "bad size mode";
    if (h.codec >= kCodecCount)
        return "bad codec";
    if (!validQuality(h.quality))
        return "quality not in 1..100";
    if (!validView(static_cast<std::uint8_t>(h.mainView)))
        return "bad main view";
    if (!validSeriesLength(h.seriesLength))
        return "series length not in 1..64";
    return {};
}

namespace {
std::string dragProblem(const Command& c) {
    if (c.pen.size() < 2 || c.pen.size() > kMaxPenPositions)
        return "drag needs 2..64 pen positions";
    return {};
}
} // namespace

std::string commandProblem(const Command& c) {
    switch (c.kind) {
    case CommandKind::Play:
        if (c.direction < -1 || c.direction > 1)
            return "play direction not in -1..1";
        if (c.seriesLength > kMaxSeriesLength)
            return "series length above 64";
        return {};
    case CommandKind::Direction:
        return (c.direction == 1 || c.direction == -1) ? "" : "direction must be +1 or -1";
    case CommandKind::MainView:
        return validView(static_cast<std::uint8_t>(c.mainView)) ? "" : "bad main view";
    case CommandKind::RotateDrag:
    case CommandKind::ZoomDrag:
        return dragProblem(c);
    case CommandKind::FrameSize:
        return validSizeMode(static_cast<std::uint8_t>(c.sizeMode)) ? "" : "bad size mode";
    case CommandKind::SeriesLength:
        return validSeriesLength(c.seriesLength) ? "" : "series length not in 1..64";
    case CommandKind::Codec:
        if (c.codec >= kCodecCount)
            return "bad codec";
        return validQuality(c.quality) ? "" : "quality not in 1..100";
    case CommandKind::Pause:
    case CommandKind::Step:
    case CommandKind::Flip:
    case CommandKind::Refresh:
    case CommandKind::Goodbye:
    case CommandKind::NextMissed:
        return {};
    case CommandKind::Bookmark:
        return c.note.size() <= kMaxTextBytes ? "" : "bookmark note longer than 1024 bytes";
    }
    return "unknown command kind";
}

std::string readingStatusProblem(const ReadingStatus& s) {
    for (float v : {s.seen, s.forward, s.backward})
        if (!(v >= 0.0f && v <= 1.0f)) // NaN fails too
            return "seen fraction not in 0..1";
    return {};
}

std::string frameProblem(const Frame& f) {
    if (!validView(static_cast<std::uint8_t>(f.mainView)))
        return "bad main view";
    if (static_cast<std::uint8_t>(f.size) > 1)
        return "bad frame size";
    if (f.codec >= kCodecCount)
        return "bad codec";
    if (f.direction != 1 && f.direction != -1)
        return "direction must be +1 or -1";
    if (f.seriesPos < 1 || f.seriesPos > f.seriesCount)
        return "series position not in 1..count";
    if (f.vector.size() > kMaxVectorPayload)
        return "vector payload too large";
    return {};
}

} // namespace wvc::protocol
