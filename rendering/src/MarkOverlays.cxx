#include "wvc/rendering/SceneMarks.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wvc {

namespace {

/// Seven segments of a digit cell 0..1 wide, 0..2 high (y down): a top, b top right,
/// c bottom right, d bottom, e bottom left, f top left, g middle.
constexpr float kSegments[7][4] = {{0, 0, 1, 0}, {1, 0, 1, 1}, {1, 1, 1, 2}, {0, 2, 1, 2},
                                   {0, 1, 0, 2}, {0, 0, 0, 1}, {0, 1, 1, 1}};
constexpr unsigned char kDigitSegments[10] = {0x3f, 0x06, 0x5b, 0x4f, 0x66,
                                              0x6d, 0x7d, 0x07, 0x7f, 0x6f};

OverlayPolyline stroke(OverlayColor color, const OverlayClip& clip, float width,
                       std::vector<std::array<float, 2>> points) {
    OverlayPolyline line;
    line.color = color;
    line.clip = clip;
    line.width = width;
    line.points = std::move(points);
    return line;
}

OverlayMarker marker(OverlayMarker::Shape shape, OverlayColor color, const OverlayClip& clip,
                     glm::dvec2 at, float size) {
    OverlayMarker m;
    m.shape = shape;
    m.color = color;
    m.clip = clip;
    m.x = static_cast<float>(at.x);
    m.y = static_cast<float>(at.y);
    m.size = size;
    return m;
}

std::string lengthText(double mm) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f mm", mm);
    return text;
}

glm::dvec2 inTile(glm::dvec2 p, const OverlayClip& tile) {
    return {p.x + tile.x, p.y + tile.y};
}

} // namespace

double SceneRuler::lengthMm() const {
    return complete ? glm::distance(aMm, bMm) : 0.0;
}

void MarkOverlays::addText(const std::string& text, float x, float y, float heightPx,
                           OverlayColor color, const OverlayClip& clip, OverlayList& out) {
    const float unit = heightPx / 2.0f; // a digit cell is unit wide, 2 units high
    const float width = std::max(1.0f, heightPx / 8.0f);
    float cursor = x;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c >= '0' && c <= '9') {
            for (int s = 0; s < 7; ++s)
                if (kDigitSegments[c - '0'] & (1u << s))
                    out.polylines.push_back(
                        stroke(color, clip, width,
                               {{cursor + kSegments[s][0] * unit, y + kSegments[s][1] * unit},
                                {cursor + kSegments[s][2] * unit, y + kSegments[s][3] * unit}}));
            cursor += 1.6f * unit;
        } else if (c == '.') {
            out.markers.push_back(
                marker(OverlayMarker::Shape::Dot, color, clip, {cursor, y + 2.0f * unit}, width));
            cursor += 0.7f * unit;
        } else if (text.compare(i, 2, "mm") == 0) { // two small m's, each a stroked arch
            for (int m = 0; m < 2; ++m, cursor += 1.3f * unit)
                out.polylines.push_back(stroke(color, clip, width,
                                               {{cursor, y + 2 * unit},
                                                {cursor, y + unit},
                                                {cursor + 0.5f * unit, y + unit},
                                                {cursor + 0.5f * unit, y + 2 * unit},
                                                {cursor + 0.5f * unit, y + unit},
                                                {cursor + unit, y + unit},
                                                {cursor + unit, y + 2 * unit}}));
            ++i;
        } else {
            cursor += 0.8f * unit;
        }
    }
}

void MarkOverlays::addToSlice(const SceneMarks& marks, const SlicePlane& plane,
                              const OverlayClip& tile, OverlayList& out) {
    const glm::dvec3 n = plane.normal();
    const float textPx = std::max(8.0f, tile.width / 24.0f);
    for (const SceneMark& m : marks.marks) {
        const double off = std::abs(glm::dot(m.positionMm - plane.origin, n));
        if (off > m.radiusMm + kSliceToleranceMm)
            continue;
        const glm::dvec2 p = inTile(plane.toPixel(m.positionMm), tile);
        const double inPlaneMm = std::sqrt(std::max(0.0, m.radiusMm * m.radiusMm - off * off));
        const float r = std::max(kMinMarkerPx, float(inPlaneMm / plane.pixelMm) + 2.0f);
        const OverlayColor c = m.selected ? SceneMarkColors::kSelected : SceneMarkColors::kFinding;
        out.markers.push_back(marker(OverlayMarker::Shape::Circle, c, tile, p, r));
        if (m.label > 0)
            addText(std::to_string(m.label), float(p.x + r + 2), float(p.y - r - textPx), textPx, c,
                    tile, out);
    }
    for (const SceneRuler& ruler : marks.rulers) {
        const double offA = std::abs(glm::dot(ruler.aMm - plane.origin, n));
        const double offB = std::abs(glm::dot(ruler.bMm - plane.origin, n));
        if (offA > kSliceToleranceMm || (ruler.complete && offB > kSliceToleranceMm))
            continue;
        const glm::dvec2 a = inTile(plane.toPixel(ruler.aMm), tile);
        out.markers.push_back(
            marker(OverlayMarker::Shape::Cross, SceneMarkColors::kRuler, tile, a, kMinMarkerPx));
        if (!ruler.complete)
            continue;
        const glm::dvec2 b = inTile(plane.toPixel(ruler.bMm), tile);
        out.markers.push_back(
            marker(OverlayMarker::Shape::Cross, SceneMarkColors::kRuler, tile, b, kMinMarkerPx));
        out.polylines.push_back(stroke(SceneMarkColors::kRuler, tile, 1.5f,
                                       {{float(a.x), float(a.y)}, {float(b.x), float(b.y)}}));
        const glm::dvec2& end = a.x > b.x ? a : b; // beside an end: a marker may sit mid-way
        addText(lengthText(ruler.lengthMm()), float(end.x + 6), float(end.y - 0.5 * textPx), textPx,
                SceneMarkColors::kRuler, tile, out);
    }
    if (marks.focusMm) {
        const glm::dvec2 f = inTile(plane.toPixel(*marks.focusMm), tile);
        const float gap = 6.0f;
        const float x0 = float(tile.x), x1 = float(tile.x + tile.width);
        const float y0 = float(tile.y), y1 = float(tile.y + tile.height);
        const auto c = SceneMarkColors::kCrosshair;
        const float fx = float(f.x), fy = float(f.y);
        out.polylines.push_back(stroke(c, tile, 1.0f, {{x0, fy}, {fx - gap, fy}}));
        out.polylines.push_back(stroke(c, tile, 1.0f, {{fx + gap, fy}, {x1, fy}}));
        out.polylines.push_back(stroke(c, tile, 1.0f, {{fx, y0}, {fx, fy - gap}}));
        out.polylines.push_back(stroke(c, tile, 1.0f, {{fx, fy + gap}, {fx, y1}}));
    }
}

void MarkOverlays::addToView(const SceneMarks& marks, const Projector& project,
                             const Visibility& visible, const OverlayClip& tile, OverlayList& out) {
    const float r = std::max(kMinMarkerPx + 1.0f, tile.width / 40.0f);
    const float textPx = std::max(8.0f, tile.width / 24.0f);
    for (const SceneMark& m : marks.marks) {
        const auto p = project(m.positionMm);
        if (!p || !visible(m))
            continue;
        const glm::dvec2 at = inTile(*p, tile);
        const OverlayColor c = m.selected ? SceneMarkColors::kSelected : SceneMarkColors::kFinding;
        out.markers.push_back(marker(OverlayMarker::Shape::Circle, c, tile, at, r));
        out.markers.push_back(marker(OverlayMarker::Shape::Dot, c, tile, at, 1.5f));
        if (m.label > 0)
            addText(std::to_string(m.label), float(at.x + r + 2), float(at.y - r - textPx), textPx,
                    c, tile, out);
    }
    if (marks.focusMm) { // the 2D/3D correlation point: a crosshair where it is in sight
        const SceneMark focus{*marks.focusMm, 0.0, 0, false};
        if (const auto p = project(focus.positionMm); p && visible(focus))
            out.markers.push_back(marker(OverlayMarker::Shape::Cross, SceneMarkColors::kCrosshair,
                                         tile, inTile(*p, tile), r));
    }
    for (const SceneRuler& ruler : marks.rulers) {
        const auto a = project(ruler.aMm);
        if (!a)
            continue;
        const glm::dvec2 pa = inTile(*a, tile);
        out.markers.push_back(
            marker(OverlayMarker::Shape::Cross, SceneMarkColors::kRuler, tile, pa, kMinMarkerPx));
        const auto b = ruler.complete ? project(ruler.bMm) : std::nullopt;
        if (!b)
            continue;
        const glm::dvec2 pb = inTile(*b, tile);
        out.markers.push_back(
            marker(OverlayMarker::Shape::Cross, SceneMarkColors::kRuler, tile, pb, kMinMarkerPx));
        out.polylines.push_back(stroke(SceneMarkColors::kRuler, tile, 2.0f,
                                       {{float(pa.x), float(pa.y)}, {float(pb.x), float(pb.y)}}));
        const glm::dvec2& end = pa.x > pb.x ? pa : pb; // beside an end: not over the marker
        addText(lengthText(ruler.lengthMm()), float(end.x + 6), float(end.y - 0.5 * textPx), textPx,
                SceneMarkColors::kRuler, tile, out);
    }
}

} // namespace wvc
