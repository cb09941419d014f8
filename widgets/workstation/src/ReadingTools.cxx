#include "wvc/workstation/ReadingTools.h"

#include "wvc/findings/ColonSegmentEstimator.h"
#include "wvc/rendering/EndoscopicCamera.h"
#include "wvc/rendering/FindingMarks.h"
#include "wvc/rendering/StudyFrameSource.h"
#include "wvc/report/ReportBuilder.h"
#include "wvc/report/ReportPdf.h"
#include "wvc/report/SecondaryCaptureExport.h"
#include "wvc/workstation/FindingsController.h"
#include "wvc/workstation/FindingsPanel.h"
#include "wvc/workstation/NavigationController.h"
#include "wvc/workstation/SceneViewWidget.h"
#include "wvc/workstation/ServePanel.h"
#include "wvc/workstation/SliceImageWidget.h"
#include "wvc/workstation/SnapshotExporter.h"
#include "wvc/workstation/StudyViews.h"
#include "wvc/workstation/ViewOverlayWidget.h"
#include "wvc/workstation/WorkstationWindow.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QStatusBar>
#include <QTimer>

#include <glm/geometric.hpp>

#include <cmath>

namespace wvc {

namespace {

std::array<double, 3> arr(const glm::dvec3& v) {
    return {v.x, v.y, v.z};
}

/// The patient direction a world direction points to most: "L", "R", "P", "A", "S", "I".
QString letterOf(const glm::dvec3& d, const PatientAxes& axes) {
    const double c[3] = {glm::dot(d, axes.left), glm::dot(d, axes.posterior),
                         glm::dot(d, axes.superior)};
    const char* names[3][2] = {{"L", "R"}, {"P", "A"}, {"S", "I"}};
    int best = 0;
    for (int a = 1; a < 3; ++a)
        if (std::abs(c[a]) > std::abs(c[best]))
            best = a;
    return names[best][c[best] >= 0 ? 0 : 1];
}

bool inLumen(const Study& s, const glm::dvec3& p) {
    int ijk[3];
    for (int c = 0; c < 3; ++c) {
        ijk[c] = int(std::lround((p[c] - s.info.originMm[c]) / s.info.spacingMm[c]));
        if (ijk[c] < 0 || ijk[c] >= s.info.dims[c])
            return false;
    }
    return *static_cast<unsigned char*>(s.lumen->GetScalarPointer(ijk)) != 0;
}

} // namespace

ReadingTools::ReadingTools(WorkstationWindow* window)
    : QObject(window), window_(window), findings_(new FindingsController(this)),
      panel_(new FindingsPanel(findings_, window)),
      endoscopicOverlay_(new ViewOverlayWidget(window->endoscopicWidget())),
      overviewOverlay_(new ViewOverlayWidget(window->overviewWidget())) {
    window->addDockWidget(Qt::RightDockWidgetArea, panel_);
    connect(window, &WorkstationWindow::studyOpened, this, &ReadingTools::onStudyOpened);
    connect(window, &WorkstationWindow::viewsUpdated, this, &ReadingTools::updateOverlays);
    connect(findings_, &FindingsController::changed, this, &ReadingTools::onMarksChanged);
    connect(panel_, &FindingsPanel::goTo, this, &ReadingTools::goTo);
    connect(window->endoscopicWidget(), &SceneViewWidget::clicked, this,
            [this](QPoint p) { clickEndoscopic(p); });
    connect(window->servePanel(), &ServePanel::viewerBookmarked, this, &ReadingTools::addBookmark);
    for (int i = 0; i < 4; ++i) {
        SliceImageWidget* slice = window->sliceWidget(SliceKind(i));
        connect(slice, &SliceImageWidget::windowLevelDragged, this,
                &ReadingTools::adjustWindowLevel);
        connect(slice, &SliceImageWidget::scrolled, this,
                [this, i](int steps) { scrollSlice(SliceKind(i), steps); });
    }
    for (SceneViewWidget* view : {window->endoscopicWidget(), window->overviewWidget()})
        connect(view, &SceneViewWidget::contextClicked, this,
                [this, view](QPoint p) { showContextMenu(view, p); });
    for (int i = 0; i < 4; ++i) {
        QWidget* view = window->sliceWidget(SliceKind(i));
        view->setContextMenuPolicy(Qt::CustomContextMenu);
        connect(view, &QWidget::customContextMenuRequested, this,
                [this, view](QPoint p) { showContextMenu(view, p); });
    }
}

void ReadingTools::buildMenu(QMenu* menu) {
    menu->addAction(tr("&Mark finding"), this, &ReadingTools::markFinding, QKeySequence(Qt::Key_M))
        ->setObjectName("markFinding");
    rulerAction_ = menu->addAction(tr("&Ruler (two clicks on the wall or a slice)"));
    rulerAction_->setObjectName("ruler");
    rulerAction_->setCheckable(true);
    rulerAction_->setShortcut(QKeySequence(Qt::Key_L));
    connect(rulerAction_, &QAction::toggled, this,
            [this](bool on) { setTool(on ? Tool::Ruler : Tool::Navigate); });
    menu->addAction(
        tr("Slices follow the &camera"), this, [this] { findings_->setFocus(std::nullopt); },
        QKeySequence(Qt::Key_C));
    menu->addSeparator();
    menu->addAction(tr("&Undo finding change"), findings_, &FindingsController::undo,
                    QKeySequence::Undo);
    menu->addAction(tr("&Redo finding change"), findings_, &FindingsController::redo,
                    QKeySequence::Redo);
    menu->addSeparator();
    menu->addAction(reportAction());
    menu->addAction(panel_->toggleViewAction());
}

QAction* ReadingTools::reportAction() {
    if (!reportAction_) {
        reportAction_ = new QAction(tr("Export &report (PDF and DICOM)..."), this);
        reportAction_->setObjectName("exportReport");
        reportAction_->setShortcut(QKeySequence(tr("Ctrl+R")));
        connect(reportAction_, &QAction::triggered, this, &ReadingTools::exportReport);
    }
    return reportAction_;
}

void ReadingTools::setTool(Tool tool) {
    tool_ = tool;
    if (rulerAction_ && rulerAction_->isChecked() != (tool == Tool::Ruler))
        rulerAction_->setChecked(tool == Tool::Ruler);
    if (tool == Tool::Ruler)
        findings_->clearRuler();
    window_->statusBar()->showMessage(tool == Tool::Ruler
                                          ? tr("Ruler: click two points on the wall or a slice")
                                          : tr("Navigate: click the wall to correlate"),
                                      4000);
}

void ReadingTools::onStudyOpened(const QString& folder) {
    studyDir_ = folder;
    findings_->open(folder);
    if (!findings_->error().isEmpty())
        window_->statusBar()->showMessage(findings_->error());
}

void ReadingTools::onMarksChanged() {
    if (!window_->views())
        return;
    if (auto* source = dynamic_cast<StudyFrameSource*>(window_->exporter()->frameSource()))
        source->setMarks(findings_->marks());              // the composed frames and the handhelds
    if (window_->views()->focus() == findings_->focus()) { // the marks are vectors on top
        updateOverlays();
        return;
    }
    window_->views()->setFocus(findings_->focus()); // the slices move: render them again
    if (rerenderPending_) // the list shows a change at once; the views follow, once per burst
        return;
    rerenderPending_ = true;
    QTimer::singleShot(0, this, [this] {
        rerenderPending_ = false;
        if (window_->views())
            window_->rerender();
    });
}

std::optional<glm::dvec3> ReadingTools::clickEndoscopic(QPoint pos) {
    StudyViews* views = window_->views();
    auto* source =
        views ? dynamic_cast<StudyFrameSource*>(window_->exporter()->frameSource()) : nullptr;
    if (!source)
        return std::nullopt;
    SceneViewWidget* w = window_->endoscopicWidget();
    const auto hit = source->pickWall(window_->navigation()->state(), w->width(), w->height(),
                                      {pos.x() + 0.5, pos.y() + 0.5});
    if (!hit) {
        window_->statusBar()->showMessage(tr("No wall under the cursor"), 3000);
        return std::nullopt;
    }
    if (tool_ == Tool::Ruler)
        findings_->addRulerPoint(*hit);
    else
        findings_->setFocus(*hit);
    window_->statusBar()->showMessage(
        findings_->rulerLengthMm() > 0 && tool_ == Tool::Ruler
            ? tr("Ruler: %1 mm").arg(findings_->rulerLengthMm(), 0, 'f', 1)
            : tr("Wall point %1, %2, %3 mm")
                  .arg(hit->x, 0, 'f', 1)
                  .arg(hit->y, 0, 'f', 1)
                  .arg(hit->z, 0, 'f', 1),
        8000);
    return hit;
}

void ReadingTools::clickSlice(SliceKind kind, QPointF pixel) {
    StudyViews* views = window_->views();
    if (!views)
        return;
    const glm::dvec3 world = views->lastPlane(kind).toWorld(glm::dvec2(pixel.x(), pixel.y()));
    if (tool_ == Tool::Ruler) {
        findings_->addRulerPoint(world);
        if (findings_->rulerLengthMm() > 0)
            window_->statusBar()->showMessage(
                tr("Ruler: %1 mm").arg(findings_->rulerLengthMm(), 0, 'f', 1), 8000);
        return;
    }
    const int index = views->nearestCamera(world);
    const EndoscopicCamera camera(views->study().path);
    window_->navigation()->setState(camera.aimAt(window_->navigation()->state(), index, world));
}

int ReadingTools::markFinding() {
    StudyViews* views = window_->views();
    if (!views || !findings_->isOpen())
        return 0;
    std::optional<glm::dvec3> at = findings_->focus();
    if (!at) {
        SceneViewWidget* w = window_->endoscopicWidget();
        at = clickEndoscopic(QPoint(w->width() / 2, w->height() / 2));
    }
    if (!at)
        return 0;
    const NavigationState state = window_->navigation()->state();
    Finding f = FindingMarks::bookmark(views->study(), state, "workstation", "");
    f.type = FindingType::Polyp;
    f.positionMm = arr(*at);
    std::vector<std::array<double, 3>> path;
    for (const CenterlinePoint& p : views->study().path)
        path.push_back(p.xyzMm);
    f.segment = ColonSegmentEstimator(path, views->study().info.axesLps).segmentOf(f.positionMm);
    if (const auto ruler = findings_->ruler(); ruler && ruler->complete) {
        f.sizeMm = ruler->lengthMm();
        f.ruler = Ruler{arr(ruler->aMm), arr(ruler->bMm)};
        findings_->clearRuler();
    }
    const int id = findings_->add(f);
    window_->statusBar()->showMessage(
        tr("Marked finding %1 (%2)").arg(id).arg(colonSegmentName(f.segment)), 6000);
    return id;
}

void ReadingTools::goTo(int id) {
    StudyViews* views = window_->views();
    const Finding* f = findings_->find(id);
    if (!views || !f)
        return;
    if (findings_->selected() != id)
        findings_->select(id);
    window_->navigation()->setState(ReportBuilder::viewOf(views->study(), *f));
    findings_->setFocus(glm::dvec3(f->positionMm[0], f->positionMm[1], f->positionMm[2]));
}

void ReadingTools::addBookmark(const ViewerBookmark& b) {
    if (!window_->views())
        return;
    const int id = findings_->add(FindingMarks::bookmark(
        window_->views()->study(), b.state, "handheld " + std::to_string(b.clientId), b.note));
    window_->statusBar()->showMessage(
        tr("Handheld %1 bookmarked a view (finding %2)").arg(b.clientId).arg(id), 6000);
}

void ReadingTools::adjustWindowLevel(int dx, int dy) {
    if (!window_->views())
        return;
    SliceViews& slices = window_->views()->slices();
    WindowLevel wl = slices.windowLevel();
    wl.window = std::clamp(wl.window + 4.0 * dx, 1.0, 6000.0);
    wl.level = std::clamp(wl.level + 2.0 * dy, -1500.0, 3000.0);
    slices.setWindowLevel(wl);
    window_->rerender();
}

void ReadingTools::scrollSlice(SliceKind kind, int steps) {
    StudyViews* views = window_->views();
    if (!views)
        return;
    const auto& s = views->study().info.spacingMm;
    const double step = std::min({s[0], s[1], s[2]});
    views->setSliceOffset(kind, views->sliceOffset(kind) + steps * step);
    window_->rerender();
}

void ReadingTools::showContextMenu(QWidget* view, QPoint pos) {
    if (!window_->views())
        return;
    QMenu menu;
    const bool endoscopic = view == window_->endoscopicWidget();
    menu.addAction(tr("Mark finding here"), this, [this, view, pos, endoscopic] {
        if (endoscopic)
            clickEndoscopic(pos);
        else if (auto* slice = qobject_cast<SliceImageWidget*>(view))
            for (int i = 0; i < 4; ++i)
                if (window_->sliceWidget(SliceKind(i)) == slice)
                    findings_->setFocus(window_->views()
                                            ->lastPlane(SliceKind(i))
                                            .toWorld(glm::dvec2(slice->toImagePixel(pos).x(),
                                                                slice->toImagePixel(pos).y())));
        markFinding();
    });
    menu.addAction(rulerAction_);
    menu.exec(view->mapToGlobal(pos));
}

void ReadingTools::updateOverlays() {
    StudyViews* views = window_->views();
    if (!views)
        return;
    updateSliceDecorations();
    const Study& study = views->study();
    const SceneMarks marks = findings_->marks();
    SceneViewWidget* e = window_->endoscopicWidget();
    vtkCamera* cam = views->endoscopic().renderer()->GetActiveCamera();
    const int w = e->width(), h = e->height();
    double pos[3];
    cam->GetPosition(pos);
    const glm::dvec3 eye{pos[0], pos[1], pos[2]};
    const auto project = [&](const glm::dvec3& p) -> std::optional<glm::dvec2> {
        vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(double(w) / h, -1, 1);
        const double in[4] = {p.x, p.y, p.z, 1.0};
        double c[4];
        m->MultiplyPoint(in, c);
        if (c[3] <= 0.5)
            return std::nullopt;
        return glm::dvec2{(c[0] / c[3] + 1) * 0.5 * w, (1 - c[1] / c[3]) * 0.5 * h};
    };
    const auto visible = [&](const SceneMark& m) { // the lumen mask between eye and mark
        const glm::dvec3& p = m.positionMm;
        const double len = glm::distance(eye, p);
        for (double t = 0.5; t < len - m.radiusMm - 2.0; t += 0.5)
            if (!inLumen(study, eye + (p - eye) * (t / len)))
                return false;
        return true;
    };
    OverlayList endo, over;
    MarkOverlays::addToView(marks, project, visible, {0, 0, w, h}, endo);
    endoscopicOverlay_->setOverlays(endo);
    SceneViewWidget* o = window_->overviewWidget();
    const auto projectOverview = [&](const glm::dvec3& p) -> std::optional<glm::dvec2> {
        return views->overview().project(p, o->width(), o->height());
    };
    MarkOverlays::addToView(
        marks, projectOverview, [](const SceneMark&) { return true; },
        {0, 0, o->width(), o->height()}, over);
    overviewOverlay_->setOverlays(over);
}

void ReadingTools::updateSliceDecorations() {
    StudyViews* views = window_->views();
    const SceneMarks marks = findings_->marks();
    const PatientAxes& axes = views->slices().patientAxes();
    const WindowLevel wl = views->slices().windowLevel();
    for (int i = 0; i < 4; ++i) {
        const SlicePlane& plane = views->lastPlane(SliceKind(i));
        SliceImageWidget* slice = window_->sliceWidget(SliceKind(i));
        OverlayList overlays;
        MarkOverlays::addToSlice(marks, plane, {0, 0, plane.width, plane.height}, overlays);
        slice->setMarks(overlays);
        slice->setOrientationLetters(letterOf(-plane.xAxis, axes), letterOf(plane.xAxis, axes),
                                     letterOf(plane.yAxis, axes), letterOf(-plane.yAxis, axes));
        const double offset = views->sliceOffset(SliceKind(i));
        slice->setCaption(
            QString("W%1 L%2").arg(wl.window, 0, 'f', 0).arg(wl.level, 0, 'f', 0) +
            (offset != 0.0 ? QString("  %1%2 mm").arg(offset > 0 ? "+" : "").arg(offset, 0, 'f', 1)
                           : QString()));
    }
}

QString ReadingTools::exportReportTo(const QString& dir, bool pdf, bool dicom) {
    StudyViews* views = window_->views();
    auto* source =
        views ? dynamic_cast<StudyFrameSource*>(window_->exporter()->frameSource()) : nullptr;
    if (!source)
        return tr("no study is open");
    try {
        if (!QDir().mkpath(dir))
            return tr("cannot create %1").arg(dir);
        const ReportData report = ReportBuilder::build(views->study(), studyDir_.toStdString(),
                                                       findings_->findings(), *source);
        source->setMarks(findings_->marks());
        if (pdf)
            ReportPdf::write(report, QDir(dir).filePath("report.pdf").toStdString());
        if (dicom)
            SecondaryCaptureExport::write(report, QDir(dir).filePath("dicom").toStdString());
    } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

void ReadingTools::exportReport() {
    if (!window_->views())
        return;
    const QString dir = QFileDialog::getExistingDirectory(window_, tr("Folder for the report"));
    if (dir.isEmpty())
        return;
    const QString error = exportReportTo(dir);
    if (!error.isEmpty()) {
        QMessageBox::warning(window_, tr("Export report"), error);
        return;
    }
    window_->statusBar()->showMessage(
        tr("Wrote %1 and its DICOM images in %2").arg("report.pdf", dir + "/dicom"), 15000);
}

} // namespace wvc
