#include "wvc/workstation/ReadingController.h"

#include "wvc/core/Error.h"
#include "wvc/rendering/EndoscopicScene.h"
#include "wvc/rendering/OverviewScene.h"
#include "wvc/rendering/ReadingMarker.h"
#include "wvc/workstation/SceneViewWidget.h"

#include <QTimer>

namespace wvc {

namespace {
constexpr int kPollMs = 1000;
constexpr double kAutosaveS = 5.0;
constexpr double kOverviewPaintS = 0.5;

QString percent(double fraction) {
    return QString::number(100.0 * fraction, 'f', 1) + " %";
}
} // namespace

ReadingController::ReadingController(QObject* parent) : QObject(parent), poll_(new QTimer(this)) {
    poll_->setInterval(kPollMs);
    connect(poll_, &QTimer::timeout, this, &ReadingController::poll);
}

ReadingController::~ReadingController() {
    close();
}

void ReadingController::open(const Study& study, const QString& folder) {
    close();
    reading_ = std::make_unique<StudyReading>(study, folder.toStdString());
    reported_ = reading_->generation();
    poll_->start();
    emit opened(QString::fromStdString(reading_->note()));
    emit readingChanged();
}

void ReadingController::close() {
    if (!reading_)
        return;
    poll_->stop();
    const QString error = save();
    if (!error.isEmpty())
        emit saveFailed(error);
    reading_.reset();
}

QString ReadingController::save() {
    if (!reading_)
        return {};
    try {
        reading_->save();
    } catch (const Error& e) {
        return tr("The reading could not be saved: %1").arg(e.what());
    }
    return {};
}

void ReadingController::reset() {
    if (!reading_)
        return;
    try {
        reading_->reset();
    } catch (const Error& e) {
        emit saveFailed(tr("The reading could not be saved: %1").arg(e.what()));
    }
    poll();
}

void ReadingController::poll() {
    if (!reading_)
        return;
    reading_->saveIfDue(kAutosaveS);
    const QString error = QString::fromStdString(reading_->lastSaveError());
    if (error != lastError_) {
        lastError_ = error;
        if (!error.isEmpty())
            emit saveFailed(tr("The reading could not be saved: %1").arg(error));
    }
    const std::uint64_t generation = reading_->generation();
    if (generation != reported_) {
        reported_ = generation;
        emit readingChanged();
    }
}

void ReadingController::markEndoscopic(SceneViewWidget* view, vtkRenderer* renderer,
                                       const NavigationState& state) {
    if (!reading_ || !view || !view->isVisible())
        return;
    ReadingMarker::markRendered(*reading_, view->renderWindow(), renderer, state);
}

bool ReadingController::paintOverview(OverviewScene& overview) {
    return reading_ && overview.paintUnseen(*reading_, kOverviewPaintS);
}

std::optional<MissedRegion> ReadingController::nextMissedRegion() {
    return reading_ ? reading_->takeNextMissedRegion() : std::nullopt;
}

NavigationState ReadingController::lookAt(const MissedRegion& region, const NavigationState& from,
                                          const EndoscopicScene& scene) {
    if (!reading_)
        return region.cameraIndex < 0 ? from : scene.aimAt(from, region.cameraIndex, region.aimMm);
    reading_->markReviewed(region);
    const MissedRegion view = reading_->aimed(region);
    return view.cameraIndex < 0 ? from : scene.aimAt(from, view.cameraIndex, view.aimMm);
}

QString ReadingController::coverageText() const {
    if (!reading_)
        return {};
    const Coverage c = reading_->coverage();
    return tr("Seen %1 of the wall (forward %2, backward %3)")
        .arg(percent(c.seen), percent(c.forward), percent(c.backward));
}

} // namespace wvc
