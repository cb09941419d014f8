#include "wvc/rendering/StudyFrameSource.h"

#include "CenterlineVisibility.h"
#include "ViewCanvas.h"
#include "wvc/core/Error.h"
#include "wvc/rendering/NavigationMarkColors.h"
#include "wvc/rendering/OverviewScene.h"
#include "wvc/rendering/ReadingMarker.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cstring>

namespace wvc {

namespace {
constexpr OverlayColor kCenterlineColor = NavigationMarkColors::kCenterline;
constexpr OverlayColor kSliceMarkerColor = NavigationMarkColors::kSliceCamera;
constexpr OverlayColor kOverviewMarkerColor = NavigationMarkColors::kOverviewCamera;
/// How far behind the wall's depth a centerline point may lie and still count as visible.
constexpr double kDepthToleranceMm = 0.75;
/// The overview repaints the unseen wall at most this often while frames come.
constexpr double kUnseenPaintIntervalS = 0.5;

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

bool isSlice(ViewType v) {
    return v == ViewType::Cross || v == ViewType::Axial || v == ViewType::Coronal ||
           v == ViewType::Sagittal;
}

glm::dvec3 pathPoint(const Study& s, int i) {
    const auto& p = s.path[static_cast<size_t>(i)].xyzMm;
    return {p[0], p[1], p[2]};
}

void paste(RgbImage& frame, const RgbImage& tileImage, const OverlayClip& rect) {
    const size_t rowBytes = static_cast<size_t>(rect.width) * 3;
    for (int y = 0; y < rect.height; ++y)
        std::memcpy(frame.row(rect.y + y) + static_cast<size_t>(rect.x) * 3, tileImage.row(y),
                    rowBytes);
}

float lineWidthFor(int side) {
    return std::max(1.5f, side / 160.0f);
}
float markerSizeFor(int side) {
    return std::max(3.0f, side / 24.0f);
}
} // namespace

StudyFrameSource::StudyFrameSource(const Study& study, MapperKind mapper,
                                   WallSmoothingPreset smoothing)
    : study_(study), camera_(study.path), slices_(study),
      endoscopic_(std::make_unique<EndoscopicScene>(study, mapper, smoothing)),
      overview_(std::make_unique<OverviewScene>(study)), canvas_(std::make_unique<ViewCanvas>()) {
    if (study.path.size() < 2)
        throw InputError("the study has fewer than two camera positions");
    endoscopic_->setCenterlineVisible(false); // the centerline is an overlay vector
    canvas_->reserve(480, 576);               // the full frame; half frames use its top left
}

StudyFrameSource::~StudyFrameSource() = default;

int StudyFrameSource::cameraCount() const {
    return static_cast<int>(study_.path.size());
}

std::vector<bool> StudyFrameSource::cameraStops() const {
    return camerasInsideLumen(study_); // the worker makes them CenterlineStops
}

void StudyFrameSource::setReading(StudyReading* reading) {
    reading_ = reading;
    if (!reading_)
        overview_->clearUnseenPainting();
}

void StudyFrameSource::setOverviewPaintsUnseen(bool on) {
    paintUnseen_ = on;
    if (!on)
        overview_->clearUnseenPainting();
}

std::optional<ReadingSummary> StudyFrameSource::readingSummary() const {
    if (!reading_)
        return std::nullopt;
    return reading_->summary();
}

std::optional<NavigationState> StudyFrameSource::missedRegionView(const NavigationState& from) {
    if (!reading_)
        return std::nullopt;
    const std::optional<MissedRegion> region = reading_->takeNextMissedRegion();
    if (!region)
        return std::nullopt;
    return regionView(from, *region);
}

std::optional<NavigationState> StudyFrameSource::regionView(const NavigationState& from,
                                                            const MissedRegion& region) const {
    if (region.cameraIndex < 0)
        return std::nullopt;
    return camera_.aimAt(from, region.cameraIndex, region.aimMm);
}

void StudyFrameSource::setSkipping(bool on) {
    endoscopic_->setSkipping(on);
}

void StudyFrameSource::setSlicePreset(WindowLevelPreset preset) {
    slices_.setPreset(preset);
}

ComposedFrame StudyFrameSource::render(const NavigationState& state, FrameSize size,
                                       ViewType mainView) {
    const FrameLayout layout(size, mainView);
    std::vector<Tile> tiles;
    for (int v = 0; v < kViewTypeCount; ++v)
        tiles.push_back({static_cast<ViewType>(v), layout.tile(static_cast<ViewType>(v))});
    return renderTiles(state, layout.width(), layout.height(), tiles);
}

ComposedFrame StudyFrameSource::renderView(const NavigationState& state, ViewType view, int width,
                                           int height) {
    if (width <= 0 || height <= 0 || width > 4096 || height > 4096)
        throw InputError("view size must be between 1x1 and 4096x4096");
    return renderTiles(state, width, height, {{view, {0, 0, width, height}}});
}

SlicePlane StudyFrameSource::slicePlane(ViewType view, const NavigationState& state, int width,
                                        int height) const {
    const int index = std::clamp(state.cameraIndex, 0, cameraCount() - 1);
    const glm::dvec3 here = pathPoint(study_, index);
    switch (view) {
    case ViewType::Axial:
        return slices_.orthogonalPlane(SliceKind::Axial, here, width, height);
    case ViewType::Coronal:
        return slices_.orthogonalPlane(SliceKind::Coronal, here, width, height);
    case ViewType::Sagittal:
        return slices_.orthogonalPlane(SliceKind::Sagittal, here, width, height);
    case ViewType::Cross: {
        const CameraPose pose = camera_.pose(state);
        return slices_.crossPlane(here, camera_.tangent(index), pose.focal - pose.eye, pose.up,
                                  width, height);
    }
    default:
        throw InputError(std::string("not a slice view: ") + viewTypeName(view));
    }
}

ComposedFrame StudyFrameSource::renderTiles(const NavigationState& state, int width, int height,
                                            const std::vector<Tile>& tiles) {
    NavigationState s = state;
    s.cameraIndex = std::clamp(s.cameraIndex, 0, cameraCount() - 1);
    ComposedFrame frame;
    frame.image = RgbImage(width, height);
    renderSceneTiles(s, tiles, frame); // fills renderMs and composeMs for the 3D views
    for (const Tile& tile : tiles) {
        if (!isSlice(tile.view))
            continue;
        const auto t0 = Clock::now();
        const SlicePlane plane = slicePlane(tile.view, s, tile.rect.width, tile.rect.height);
        const RgbImage image = slices_.render(plane);
        frame.renderMs += msSince(t0);
        const auto t1 = Clock::now();
        paste(frame.image, image, tile.rect);
        addSliceMarker(plane, pathPoint(study_, s.cameraIndex), tile, frame);
        MarkOverlays::addToSlice(marks_, plane, tile.rect, frame.overlays);
        frame.composeMs += msSince(t1);
    }
    return frame;
}

void StudyFrameSource::renderSceneTiles(const NavigationState& state,
                                        const std::vector<Tile>& tiles, ComposedFrame& frame) {
    const auto t0 = Clock::now();
    const Tile* endo = nullptr;
    const Tile* over = nullptr;
    for (const Tile& t : tiles) {
        if (t.view == ViewType::Endoscopic)
            endo = &t;
        if (t.view == ViewType::Overview)
            over = &t;
    }
    if (!endo && !over)
        return;
    if (endo) {
        endoscopic_->setNavigation(state);
        canvas_->place(endoscopic_->renderer(), endo->rect);
    } else {
        canvas_->hide(endoscopic_->renderer());
    }
    if (over) {
        overview_->setNavigation(state);
        if (reading_ && paintUnseen_)
            overview_->paintUnseen(*reading_, kUnseenPaintIntervalS);
        canvas_->place(overview_->renderer(), over->rect);
    } else {
        canvas_->hide(overview_->renderer());
    }
    canvas_->render();
    RgbImage endoImage, overImage;
    if (endo)
        endoImage = canvas_->readColors(endo->rect);
    if (over)
        overImage = canvas_->readColors(over->rect);
    frame.renderMs += msSince(t0);
    const auto t1 = Clock::now();
    if (endo) {
        paste(frame.image, endoImage, endo->rect);
        // The wvc mapper writes the depth of the first opaque hit; VTK's stock mapper none.
        std::vector<float> depths;
        if (endoscopic_->mapperKind() == MapperKind::Wvc)
            depths = canvas_->readDepths(endo->rect);
        addEndoscopicCenterline(*endo, depths, frame);
        addEndoscopicMarks(*endo, frame);
        if (reading_ && !depths.empty())
            ReadingMarker::mark(*reading_, endoscopic_->renderer()->GetActiveCamera(),
                                endo->rect.width, endo->rect.height, depths, state);
    }
    if (over) {
        paste(frame.image, overImage, over->rect);
        addOverviewOverlays(*over, frame);
        addOverviewMarks(*over, frame);
    }
    frame.composeMs += msSince(t1);
}

void StudyFrameSource::addEndoscopicCenterline(const Tile& tile, const std::vector<float>& wall,
                                               ComposedFrame& frame) {
    std::vector<glm::dvec3> points;
    points.reserve(study_.path.size());
    for (int i = 0; i < cameraCount(); ++i)
        points.push_back(pathPoint(study_, i));
    vtkCamera* cam = endoscopic_->renderer()->GetActiveCamera();
    // Without the mapper's depths (VTK's stock mapper) the wall's depth comes from the lumen
    // mask instead.
    std::vector<float> fromMask;
    if (wall.empty())
        fromMask = CenterlineVisibility::lumenDepths(points, cam, tile.rect.width, tile.rect.height,
                                                     study_.lumen);
    const std::vector<float>& depths = wall.empty() ? fromMask : wall;
    const auto runs = CenterlineVisibility::visibleRuns(
        points, cam, tile.rect.width, tile.rect.height, depths, kDepthToleranceMm);
    for (const auto& run : runs) {
        OverlayPolyline line;
        line.color = kCenterlineColor;
        line.width = lineWidthFor(tile.rect.width);
        line.clip = tile.rect;
        line.points.reserve(run.size());
        for (const auto& p : run)
            line.points.push_back({p[0] + tile.rect.x, p[1] + tile.rect.y});
        frame.overlays.polylines.push_back(std::move(line));
    }
}

void StudyFrameSource::addOverviewOverlays(const Tile& tile, ComposedFrame& frame) const {
    OverlayPolyline line;
    line.color = kCenterlineColor;
    line.width = std::max(1.0f, lineWidthFor(tile.rect.width) * 0.75f);
    line.clip = tile.rect;
    for (const glm::dvec2& p : overview_->projectCenterline(tile.rect.width, tile.rect.height))
        line.points.push_back(
            {static_cast<float>(p.x + tile.rect.x), static_cast<float>(p.y + tile.rect.y)});
    frame.overlays.polylines.push_back(std::move(line));
    const glm::dvec2 c =
        overview_->project(overview_->cameraPositionMm(), tile.rect.width, tile.rect.height);
    OverlayMarker marker;
    marker.shape = OverlayMarker::Shape::Dot;
    marker.color = kOverviewMarkerColor;
    marker.clip = tile.rect;
    marker.x = static_cast<float>(c.x + tile.rect.x);
    marker.y = static_cast<float>(c.y + tile.rect.y);
    marker.size = std::max(2.0f, tile.rect.width / 80.0f);
    frame.overlays.markers.push_back(marker);
}

void StudyFrameSource::addSliceMarker(const SlicePlane& plane, const glm::dvec3& cameraMm,
                                      const Tile& tile, ComposedFrame& frame) const {
    const glm::dvec2 p = plane.toPixel(cameraMm);
    OverlayMarker marker;
    marker.shape = OverlayMarker::Shape::Cross;
    marker.color = kSliceMarkerColor;
    marker.clip = tile.rect;
    marker.x = static_cast<float>(p.x + tile.rect.x);
    marker.y = static_cast<float>(p.y + tile.rect.y);
    marker.size = markerSizeFor(tile.rect.width);
    frame.overlays.markers.push_back(marker);
}

} // namespace wvc
