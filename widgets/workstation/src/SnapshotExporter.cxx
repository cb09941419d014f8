#include "wvc/workstation/SnapshotExporter.h"

#include "wvc/rendering/StudyFrameSource.h"
#include "wvc/widgets/QtImageConversion.h"
#include "wvc/widgets/QtOverlayPainter.h"
#include "wvc/workstation/NavigationController.h"
#include "wvc/workstation/SceneViewWidget.h"
#include "wvc/workstation/SliceImageWidget.h"
#include "wvc/workstation/StudyViews.h"
#include "wvc/workstation/WorkstationWindow.h"

#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSaveFile>
#include <QSettings>
#include <QStatusBar>

namespace wvc {

SnapshotExporter::SnapshotExporter(WorkstationWindow* window) : QObject(window), window_(window) {}

SnapshotExporter::~SnapshotExporter() = default;

FrameSource* SnapshotExporter::frameSource() {
    if (!frameSource_ && window_->views()) {
        frameSource_ = std::make_unique<StudyFrameSource>(window_->views()->study());
        frameSource_->setReading(reading_);
        setTransferFunctionPreset(look_);
        setWallSmoothing(smoothing_);
    }
    return frameSource_.get();
}

void SnapshotExporter::setTransferFunctionPreset(TransferFunctionPreset preset) {
    look_ = preset;
    if (frameSource_)
        applyTransferFunctionPreset(*frameSource_->endoscopic().volume()->GetProperty(), preset);
}

void SnapshotExporter::setWallSmoothing(WallSmoothingPreset preset) {
    smoothing_ = preset;
    if (frameSource_)
        frameSource_->endoscopic().setWallSmoothing(preset);
}

void SnapshotExporter::setReading(StudyReading* reading) {
    reading_ = reading;
    if (frameSource_)
        frameSource_->setReading(reading);
}

void SnapshotExporter::resetFrameSource() {
    frameSource_.reset();
}

QImage SnapshotExporter::grabView(ViewType view) const {
    switch (view) {
    case ViewType::Endoscopic:
        return window_->endoscopicWidget()->grabFramebuffer();
    case ViewType::Overview:
        return window_->overviewWidget()->grabFramebuffer();
    case ViewType::Axial:
        return window_->sliceWidget(SliceKind::Axial)->image();
    case ViewType::Coronal:
        return window_->sliceWidget(SliceKind::Coronal)->image();
    case ViewType::Sagittal:
        return window_->sliceWidget(SliceKind::Sagittal)->image();
    case ViewType::Cross:
        return window_->sliceWidget(SliceKind::Cross)->image();
    }
    return {};
}

QImage SnapshotExporter::composedFrame(FrameSize size, ViewType mainView, bool overlay) {
    FrameSource* source = frameSource();
    if (!source)
        return {};
    const ComposedFrame frame = source->render(window_->navigation()->state(), size, mainView);
    const QImage image = toQImage(frame.image);
    return overlay ? QtOverlayPainter::burnIn(image, frame.overlays) : image;
}

QString SnapshotExporter::savePng(const QImage& image, const QString& path, bool overwrite) {
    if (image.isNull())
        return tr("nothing to export: no study is open");
    if (!overwrite && QFileInfo::exists(path))
        return tr("%1 exists; not overwritten").arg(path);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return tr("cannot write %1: %2").arg(path, file.errorString());
    if (!image.save(&file, "PNG")) {
        file.cancelWriting();
        return tr("cannot encode %1 as PNG").arg(path);
    }
    if (!file.commit())
        return tr("cannot write %1: %2").arg(path, file.errorString());
    return {};
}

QImage SnapshotExporter::grabFor(int what) {
    if (what == kComposed)
        return composedFrame(FrameSize::Full, ViewType::Endoscopic, true);
    return grabView(static_cast<ViewType>(what));
}

QString SnapshotExporter::saveSequence(const QString& dir, int first, int last, int what,
                                       bool overwrite,
                                       const std::function<bool(int, int)>& progress) {
    if (!window_->views())
        return tr("nothing to export: no study is open");
    const int count = window_->navigation()->cameraCount();
    first = std::max(0, first);
    last = std::min(count, last);
    if (first >= last)
        return tr("empty range %1:%2 (the study has %3 positions)").arg(first).arg(last).arg(count);
    if (!QDir().mkpath(dir))
        return tr("cannot create %1").arg(dir);
    auto* nav = window_->navigation();
    const NavigationState saved = nav->state();
    QString error;
    for (int i = first; i < last && error.isEmpty(); ++i) {
        nav->jumpTo(i);
        QApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
        const QString path = QDir(dir).filePath(QString::asprintf("frame_%05d.png", i));
        error = savePng(grabFor(what), path, overwrite);
        if (progress && !progress(i - first + 1, last - first))
            break;
    }
    nav->setState(saved);
    return error;
}

namespace {
const char* const kExportDirKey = "lastExportDir";

/// `name` in the folder the user exported to last (the working folder at first).
QString suggestedPath(const QString& name) {
    const QString dir = QSettings().value(kExportDirKey).toString();
    return dir.isEmpty() ? name : QDir(dir).filePath(name);
}

void rememberExportDir(const QString& dir) {
    QSettings().setValue(kExportDirKey, dir);
}
} // namespace

void SnapshotExporter::reportSaved(const QString& error, const QString& done) {
    if (!error.isEmpty()) {
        window_->statusBar()->showMessage(tr("Export failed: %1").arg(error));
        QMessageBox::warning(window_, tr("Export"), error);
        return;
    }
    window_->statusBar()->showMessage(done, 15000);
}

void SnapshotExporter::exportViewSnapshot() {
    if (!window_->views())
        return;
    QStringList names;
    for (int i = 0; i < kViewTypeCount; ++i)
        names << viewTypeName(static_cast<ViewType>(i));
    bool ok = false;
    const QString view =
        QInputDialog::getItem(window_, tr("Export snapshot"), tr("View:"), names, 0, false, &ok);
    if (!ok)
        return;
    const QString path = QFileDialog::getSaveFileName(
        window_, tr("Save snapshot"), suggestedPath(view + ".png"), tr("PNG images (*.png)"));
    if (path.isEmpty())
        return;
    rememberExportDir(QFileInfo(path).absolutePath());
    const auto type = parseViewType(view.toStdString());
    const QImage image = grabView(*type);
    reportSaved(savePng(image, path, true), // the dialog asked already
                tr("Saved the %1 view (%2 x %3) to %4")
                    .arg(view)
                    .arg(image.width())
                    .arg(image.height())
                    .arg(path));
}

void SnapshotExporter::exportComposedFrame() {
    if (!window_->views())
        return;
    const QString path =
        QFileDialog::getSaveFileName(window_, tr("Save composed frame"),
                                     suggestedPath("composed.png"), tr("PNG images (*.png)"));
    if (path.isEmpty())
        return;
    rememberExportDir(QFileInfo(path).absolutePath());
    reportSaved(savePng(composedFrame(FrameSize::Full, ViewType::Endoscopic, true), path, true),
                tr("Saved the composed frame (480 x 576, six views) to %1").arg(path));
}

void SnapshotExporter::exportSequence() {
    if (!window_->views())
        return;
    const int count = window_->navigation()->cameraCount();
    const int here = window_->navigation()->state().cameraIndex;
    bool ok = false;
    const int n =
        QInputDialog::getInt(window_, tr("Export fly-through"),
                             tr("Endoscopic frames to export, from camera %1 on:").arg(here), 50, 1,
                             count - here, 1, &ok);
    if (!ok)
        return;
    const QString dir = QFileDialog::getExistingDirectory(
        window_, tr("Folder for the frames"), QSettings().value(kExportDirKey).toString());
    if (dir.isEmpty())
        return;
    bool overwrite = false;
    if (!QDir(dir).entryList({"frame_*.png"}).isEmpty()) {
        if (QMessageBox::question(
                window_, tr("Export"),
                tr("%1 already holds frame_*.png files. Overwrite them?").arg(dir)) !=
            QMessageBox::Yes)
            return;
        overwrite = true;
    }
    rememberExportDir(dir);
    QProgressDialog dialog(tr("Exporting %1 frames to %2...").arg(n).arg(dir), tr("Stop"), 0, n,
                           window_);
    dialog.setWindowModality(Qt::WindowModal);
    dialog.setMinimumDuration(0);
    int written = 0;
    const QString error = saveSequence(dir, here, here + n, static_cast<int>(ViewType::Endoscopic),
                                       overwrite, [&dialog, &written](int done, int) {
                                           written = done;
                                           dialog.setValue(done);
                                           return !dialog.wasCanceled();
                                       });
    reportSaved(error, tr("Exported %1 of %2 frames (frame_%3.png to frame_%4.png) to %5")
                           .arg(written)
                           .arg(n)
                           .arg(here, 5, 10, QChar('0'))
                           .arg(here + std::max(0, written - 1), 5, 10, QChar('0'))
                           .arg(dir));
}

} // namespace wvc
