/// @file OverlayCodec.cxx
/// @brief The vector payload: compact binary overlay list, zlib-compressed.

#include "wvc/codecs/OverlayCodec.h"

#include "ByteReader.h"
#include "ByteWriter.h"
#include "wvc/codecs/Zlib.h"
#include "wvc/core/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace wvc {
namespace {
using codecs::ByteReader;
using codecs::ByteWriter;

constexpr std::uint8_t kOverlayFormatVersion = 1;
constexpr int kOverlayZlibLevel = 6;
constexpr std::int64_t kMaxCoordinateEighths = static_cast<std::int64_t>(kOverlayMaxCoordinate) * 8;
constexpr std::int64_t kMaxExtentEighths = static_cast<std::int64_t>(kOverlayMaxExtent) * 8;

std::int64_t eighths(float v, float limit, const char* what) {
    if (!std::isfinite(v))
        throw InputError(std::string("overlay: ") + what + " is not finite");
    return std::llround(static_cast<double>(std::clamp(v, -limit, limit)) * 8.0);
}

std::uint64_t extentEighths(float v, const char* what) {
    return static_cast<std::uint64_t>(
        std::max<std::int64_t>(0, eighths(v, kOverlayMaxExtent, what)));
}

float fromEighths(std::int64_t q) {
    return static_cast<float>(q) / 8.0f;
}

void writeColor(ByteWriter& w, const OverlayColor& c) {
    w.u8(c.r);
    w.u8(c.g);
    w.u8(c.b);
    w.u8(c.a);
}

void writeClip(ByteWriter& w, const OverlayClip& c) {
    w.svarint(c.x);
    w.svarint(c.y);
    w.svarint(c.width);
    w.svarint(c.height);
}

void writePolyline(ByteWriter& w, const OverlayPolyline& line) {
    writeColor(w, line.color);
    w.varint(extentEighths(line.width, "line width"));
    writeClip(w, line.clip);
    w.varint(line.points.size());
    std::int64_t px = 0, py = 0;
    for (const auto& p : line.points) {
        const std::int64_t x = eighths(p[0], kOverlayMaxCoordinate, "point");
        const std::int64_t y = eighths(p[1], kOverlayMaxCoordinate, "point");
        w.svarint(x - px);
        w.svarint(y - py);
        px = x;
        py = y;
    }
}

void writeMarker(ByteWriter& w, const OverlayMarker& m) {
    w.u8(static_cast<std::uint8_t>(m.shape));
    writeColor(w, m.color);
    writeClip(w, m.clip);
    w.svarint(eighths(m.x, kOverlayMaxCoordinate, "marker x"));
    w.svarint(eighths(m.y, kOverlayMaxCoordinate, "marker y"));
    w.varint(extentEighths(m.size, "marker size"));
}

OverlayColor readColor(ByteReader& in) {
    OverlayColor c;
    c.r = in.u8();
    c.g = in.u8();
    c.b = in.u8();
    c.a = in.u8();
    return c;
}

int readClipValue(ByteReader& in) {
    const std::int64_t v = in.svarint();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
        in.fail("clip value out of range");
    return static_cast<int>(v);
}

OverlayClip readClip(ByteReader& in) {
    OverlayClip c;
    c.x = readClipValue(in);
    c.y = readClipValue(in);
    c.width = readClipValue(in);
    c.height = readClipValue(in);
    return c;
}

std::int64_t readCoordinate(ByteReader& in, std::int64_t base) {
    const std::int64_t delta = in.svarint();
    if (delta < -2 * kMaxCoordinateEighths || delta > 2 * kMaxCoordinateEighths)
        in.fail("coordinate out of range");
    const std::int64_t v = base + delta;
    if (v < -kMaxCoordinateEighths || v > kMaxCoordinateEighths)
        in.fail("coordinate out of range");
    return v;
}

float readExtent(ByteReader& in) {
    const std::uint64_t v = in.varint();
    if (v > static_cast<std::uint64_t>(kMaxExtentEighths))
        in.fail("width or size out of range");
    return fromEighths(static_cast<std::int64_t>(v));
}

OverlayPolyline readPolyline(ByteReader& in, std::size_t& pointBudget) {
    OverlayPolyline line;
    line.color = readColor(in);
    line.width = readExtent(in);
    line.clip = readClip(in);
    const std::uint64_t count = in.varint();
    // Each point takes at least 2 bytes, which bounds the allocation by the input size too.
    if (count > pointBudget || count > in.remaining() / 2)
        in.fail("too many points");
    pointBudget -= static_cast<std::size_t>(count);
    line.points.resize(static_cast<std::size_t>(count));
    std::int64_t x = 0, y = 0;
    for (auto& p : line.points) {
        x = readCoordinate(in, x);
        y = readCoordinate(in, y);
        p = {fromEighths(x), fromEighths(y)};
    }
    return line;
}

OverlayMarker readMarker(ByteReader& in) {
    OverlayMarker m;
    const std::uint8_t shape = in.u8();
    if (shape > static_cast<std::uint8_t>(OverlayMarker::Shape::Dot))
        in.fail("unknown marker shape " + std::to_string(shape));
    m.shape = static_cast<OverlayMarker::Shape>(shape);
    m.color = readColor(in);
    m.clip = readClip(in);
    m.x = fromEighths(readCoordinate(in, 0));
    m.y = fromEighths(readCoordinate(in, 0));
    m.size = readExtent(in);
    return m;
}

std::size_t readCount(ByteReader& in, const char* what) {
    const std::uint64_t n = in.varint();
    if (n > kOverlayMaxItems || n > in.remaining())
        in.fail(std::string("too many ") + what);
    return static_cast<std::size_t>(n);
}

} // namespace

std::vector<std::uint8_t> encodeOverlays(const OverlayList& overlays) {
    if (overlays.polylines.size() > kOverlayMaxItems || overlays.markers.size() > kOverlayMaxItems)
        throw InputError("overlay: more than " + std::to_string(kOverlayMaxItems) + " items");
    std::size_t points = 0;
    for (const auto& line : overlays.polylines)
        points += line.points.size();
    if (points > kOverlayMaxPoints)
        throw InputError("overlay: more than " + std::to_string(kOverlayMaxPoints) + " points");
    std::vector<std::uint8_t> body;
    ByteWriter w(body);
    w.u8(kOverlayFormatVersion);
    w.varint(overlays.polylines.size());
    for (const auto& line : overlays.polylines)
        writePolyline(w, line);
    w.varint(overlays.markers.size());
    for (const auto& marker : overlays.markers)
        writeMarker(w, marker);
    return zlibCompress(body.data(), body.size(), kOverlayZlibLevel);
}

OverlayList decodeOverlays(const std::uint8_t* data, std::size_t size) {
    const std::vector<std::uint8_t> body = zlibDecompress(data, size, kOverlayMaxBodyBytes);
    ByteReader in(body.data(), body.size(), "overlay");
    const std::uint8_t version = in.u8();
    if (version != kOverlayFormatVersion)
        in.fail("unknown format version " + std::to_string(version));
    OverlayList list;
    std::size_t pointBudget = kOverlayMaxPoints;
    list.polylines.resize(readCount(in, "polylines"));
    for (auto& line : list.polylines)
        line = readPolyline(in, pointBudget);
    list.markers.resize(readCount(in, "markers"));
    for (auto& marker : list.markers)
        marker = readMarker(in);
    in.expectEnd();
    return list;
}

} // namespace wvc
