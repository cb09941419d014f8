#include "wvc/widgets/HandheldWindow.h"

#include "wvc/client/ReconnectingSession.h"
#include "wvc/client/RemoteSession.h"
#include "wvc/codecs/ImageQuality.h"
#include "wvc/widgets/ControlPanel.h"
#include "wvc/widgets/FrameView.h"
#include "wvc/widgets/HandheldBookmarks.h"
#include "wvc/widgets/QtImageConversion.h"

#include <QContextMenuEvent>
#include <QMenu>
#include <QSettings>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace wvc {

namespace {
constexpr int kDragFlushMs = 80;
} // namespace

HandheldWindow::HandheldWindow(Screen screen, QWidget* parent)
    : QWidget(parent), screen_(screen), viewer_(new ReconnectingSession(this)),
      view_(new FrameView(this)), panel_(new ControlPanel(this)),
      bookmarks_(new HandheldBookmarks(this, panel_)), dragTimer_(new QTimer(this)) {
    setWindowTitle(tr("wvc handheld"));
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(0);
    column->addWidget(view_, 1);
    column->addWidget(panel_);
    resize(screen == Screen::Vga ? QSize(480, 640) : QSize(240, 320));
    if (screen == Screen::Qvga) {
        QFont f = panel_->font();
        f.setPointSizeF(f.pointSizeF() * 0.75);
        panel_->setFont(f);
    }
    dragTimer_->setInterval(kDragFlushMs);
    connect(dragTimer_, &QTimer::timeout, this, [this] { flushDrag(false); });
    connect(viewer_, &ReconnectingSession::sessionStarted, this, &HandheldWindow::wireSession);
    connect(viewer_, &ReconnectingSession::ready, this, &HandheldWindow::onReady);
    connect(viewer_, &ReconnectingSession::reconnecting, this, &HandheldWindow::onReconnecting);
    connect(viewer_, &ReconnectingSession::failed, this, &HandheldWindow::onFailed);
    rgb565_ = QSettings().value("handheld/rgb565", false).toBool();
    clock_.start();
    wirePanel();
    wireView();
    showMessage(tr("Not connected"));
}

HandheldWindow::~HandheldWindow() = default;

RemoteSession* HandheldWindow::session() const {
    return viewer_->session();
}

RemoteSession* HandheldWindow::live() const {
    RemoteSession* s = viewer_->session();
    return s && s->isReady() ? s : nullptr;
}

void HandheldWindow::connectTo(const ViewerSettings& settings) {
    settings_ = settings;
    QSettings s;
    s.setValue("handheld/host", QString::fromStdString(settings.host));
    s.setValue("handheld/port", settings.port);
    showMessage(tr("Connecting to %1:%2 ...")
                    .arg(QString::fromStdString(settings.host))
                    .arg(settings.port));
    viewer_->connectTo(settings);
}

void HandheldWindow::wireSession(RemoteSession* session) {
    bookmarks_->setSession(session);
    connect(session, &RemoteSession::frameShown, this, &HandheldWindow::onFrame);
    connect(session, &RemoteSession::playStopped, this, [this] { panel_->setPlaying(false); });
    connect(session, &RemoteSession::serverError, this,
            [this](const QString& m) { panel_->setStatus(tr("server: %1").arg(m)); });
    connect(session, &RemoteSession::readingChanged, this, [this] { updateStatus(); });
    connect(session, &RemoteSession::commandFinished, this,
            [this](const protocol::CommandDone& done) {
                if (done.kind == protocol::CommandKind::NextMissed &&
                    done.status == protocol::CommandStatus::Rejected)
                    panel_->setStatus(tr("no missed region left to show"));
            });
}

void HandheldWindow::wirePanel() {
    connect(panel_, &ControlPanel::playToggled, this, [this](bool play) {
        RemoteSession* s = live();
        if (!s)
            return;
        play ? s->play(-1, panel_->isForward() ? 1 : -1) : s->pause();
        panel_->setPlaying(play);
    });
    connect(panel_, &ControlPanel::directionToggled, this, [this](bool forward) {
        panel_->setForward(forward);
        if (RemoteSession* s = live())
            s->setDirection(forward ? 1 : -1);
    });
    connect(panel_, &ControlPanel::flipClicked, this, [this] {
        if (RemoteSession* s = live())
            s->flip();
    });
    connect(panel_, &ControlPanel::nextMissedClicked, this, [this] {
        RemoteSession* s = live();
        if (!s)
            return;
        if (s->isPlaying()) {
            s->pause();
            panel_->setPlaying(false);
        }
        s->nextMissedRegion();
    });
    connect(panel_, &ControlPanel::sizeModeChanged, this, [this](ControlPanel::SizeMode m) {
        settings_.sizeMode = static_cast<protocol::FrameSizeMode>(m);
        if (RemoteSession* s = live())
            s->setFrameSize(settings_.sizeMode);
    });
    connect(panel_, &ControlPanel::seriesLengthChanged, this, [this](int n) {
        settings_.seriesLength = n;
        if (RemoteSession* s = live())
            s->setSeriesLength(n);
    });
}

void HandheldWindow::wireView() {
    connect(view_, &FrameView::smallViewTapped, this, [this](ViewType v) {
        settings_.mainView = v;
        if (RemoteSession* s = live())
            s->setMainView(v);
    });
    connect(view_, &FrameView::dragStarted, this, [this](QPointF p, bool zoom) {
        dragPoints_ = {p};
        dragZoom_ = zoom;
        dragTimer_->start();
    });
    connect(view_, &FrameView::dragMoved, this, [this](QPointF p) { dragPoints_.append(p); });
    connect(view_, &FrameView::dragFinished, this, [this](QPointF p) {
        dragPoints_.append(p);
        dragTimer_->stop();
        flushDrag(true);
    });
    connect(view_, &FrameView::wheelZoomed, this, [this](int steps) {
        RemoteSession* s = live();
        if (!s)
            return;
        const std::int16_t y = static_cast<std::int16_t>(240 - steps * 40);
        s->drag(true, {{240, 240}, {240, y}}, true);
    });
}

double HandheldWindow::toFullFrame() const {
    const int w = view_->frame().isNull() ? 480 : view_->frame().width();
    return 480.0 / std::max(1, w);
}

void HandheldWindow::flushDrag(bool penUp) {
    RemoteSession* s = live();
    if (!s || dragPoints_.size() < 2) {
        if (penUp)
            dragPoints_.clear();
        return;
    }
    const double k = toFullFrame();
    std::vector<protocol::PenPosition> pen;
    for (const QPointF& p : dragPoints_)
        pen.push_back({static_cast<std::int16_t>(std::lround(p.x() * k)),
                       static_cast<std::int16_t>(std::lround(p.y() * k))});
    s->drag(dragZoom_, pen, penUp);
    const QPointF last = dragPoints_.back();
    dragPoints_.clear();
    if (!penUp)
        dragPoints_.append(last); // the next batch starts where this one ended
}

void HandheldWindow::onReady() {
    showMessage({});
    // After a reconnect the settings the server last confirmed are the ones resumed.
    const SessionResume& resume = viewer_->resume();
    if (!resume.empty()) {
        settings_ = resume.helloSettings(settings_);
        panel_->setForward(resume.direction() > 0);
    }
    panel_->setSeriesLength(settings_.seriesLength);
    panel_->setSizeMode(static_cast<ControlPanel::SizeMode>(settings_.sizeMode));
    if (RemoteSession* s = session())
        panel_->setMissedRegionsAvailable(s->readingAvailable());
    updateStatus();
}

void HandheldWindow::onFrame(DecodedFramePtr frame) {
    if (!frame->error.empty()) {
        panel_->setStatus(tr("bad frame: %1").arg(QString::fromStdString(frame->error)));
        return;
    }
    current_ = frame;
    shownAtMs_.append(clock_.elapsed());
    if (shownAtMs_.size() > 10)
        shownAtMs_.removeFirst();
    const RgbImage& shown = rgb565_ ? quantizeRgb565(frame->image) : frame->image;
    view_->showFrame(toQImage(shown), frame->overlays,
                     FrameLayout(frame->info.size, frame->info.mainView));
    updateStatus();
    emit frameDisplayed(frame);
}

void HandheldWindow::onFailed(ViewerErrorKind kind, const QString& message) {
    panel_->setPlaying(false);
    const QString text = tr("%1: %2").arg(viewerErrorName(kind), message);
    showMessage(text);
    emit connectionFailed(text);
}

void HandheldWindow::onReconnecting(int attempt, int delayMs, const QString& why) {
    panel_->setPlaying(false);
    const QString text = why;
    showMessage(
        text +
        tr("\nReconnecting in %1 s (try %2) ...").arg(delayMs / 1000.0, 0, 'f', 1).arg(attempt));
    emit connectionFailed(text);
}

void HandheldWindow::showMessage(const QString& message) {
    message_ = message;
    view_->setMessage(message);
}

void HandheldWindow::updateStatus() {
    if (!session())
        return;
    const SessionStats& s = session()->stats();
    const double perFrame =
        s.framesReceived ? double(s.bytesImage + s.bytesVector) / s.framesReceived : 0.0;
    // Frames per second over the last ten frames shown, so the figure follows what is on
    // screen now (a whole-session average would sink while paused).
    const double spanS =
        shownAtMs_.size() > 1 ? (shownAtMs_.back() - shownAtMs_.front()) / 1000.0 : 0.0;
    const double fps = spanS > 0 ? (shownAtMs_.size() - 1) / spanS : 0.0;
    QString text = tr("%1 fps  %2 kB/frame  wait %3 s")
                       .arg(fps, 0, 'f', 1)
                       .arg(perFrame / 1024.0, 0, 'f', 1)
                       .arg(s.meanWaitS(), 0, 'f', 2);
    if (const auto reading = session() ? session()->readingStatus() : std::nullopt)
        text += tr("  seen %1 %").arg(100.0 * reading->seen, 0, 'f', 1);
    panel_->setStatus(text);
}

void HandheldWindow::setRgb565(bool on) {
    rgb565_ = on;
    QSettings().setValue("handheld/rgb565", on);
    if (current_)
        onFrame(current_);
}

void HandheldWindow::contextMenuEvent(QContextMenuEvent* event) {
    QMenu menu(this);
    QAction* q = menu.addAction(tr("16-bit colour (RGB565, like the paper's PDA)"));
    q->setCheckable(true);
    q->setChecked(rgb565_);
    connect(q, &QAction::toggled, this, &HandheldWindow::setRgb565);
    menu.addAction(bookmarks_->action());
    menu.exec(event->globalPos());
}

} // namespace wvc
