#include "wvc/widgets/HandheldWindow.h"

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
constexpr int kReconnectMs = 2000;
constexpr int kMaxReconnectTries = 30;
} // namespace

HandheldWindow::HandheldWindow(Screen screen, QWidget* parent)
    : QWidget(parent), screen_(screen), view_(new FrameView(this)), panel_(new ControlPanel(this)),
      bookmarks_(new HandheldBookmarks(this, panel_)), dragTimer_(new QTimer(this)),
      reconnectTimer_(new QTimer(this)) {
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
    reconnectTimer_->setSingleShot(true);
    connect(reconnectTimer_, &QTimer::timeout, this, [this] { connectTo(settings_); });
    rgb565_ = QSettings().value("handheld/rgb565", false).toBool();
    clock_.start();
    wirePanel();
    wireView();
    showMessage(tr("Not connected"));
}

HandheldWindow::~HandheldWindow() = default;

void HandheldWindow::connectTo(const ViewerSettings& settings) {
    settings_ = settings;
    if (session_) {
        session_->disconnect(this);
        session_->deleteLater();
    }
    session_ = new RemoteSession(this);
    wireSession();
    QSettings s;
    s.setValue("handheld/host", QString::fromStdString(settings.host));
    s.setValue("handheld/port", settings.port);
    showMessage(tr("Connecting to %1:%2 ...")
                    .arg(QString::fromStdString(settings.host))
                    .arg(settings.port));
    session_->start(settings);
}

void HandheldWindow::wireSession() {
    bookmarks_->setSession(session_);
    connect(session_, &RemoteSession::ready, this, &HandheldWindow::onReady);
    connect(session_, &RemoteSession::frameShown, this, &HandheldWindow::onFrame);
    connect(session_, &RemoteSession::failed, this, &HandheldWindow::onFailed);
    connect(session_, &RemoteSession::playStopped, this, [this] { panel_->setPlaying(false); });
    connect(session_, &RemoteSession::serverError, this,
            [this](const QString& m) { panel_->setStatus(tr("server: %1").arg(m)); });
    connect(session_, &RemoteSession::readingChanged, this, [this] { updateStatus(); });
    connect(session_, &RemoteSession::commandFinished, this,
            [this](const protocol::CommandDone& done) {
                if (done.kind == protocol::CommandKind::NextMissed &&
                    done.status == protocol::CommandStatus::Rejected)
                    panel_->setStatus(tr("no missed region left to show"));
            });
}

void HandheldWindow::wirePanel() {
    connect(panel_, &ControlPanel::playToggled, this, [this](bool play) {
        if (!session_ || !session_->isReady())
            return;
        play ? session_->play(-1, panel_->isForward() ? 1 : -1) : session_->pause();
        panel_->setPlaying(play);
    });
    connect(panel_, &ControlPanel::directionToggled, this, [this](bool forward) {
        panel_->setForward(forward);
        if (session_ && session_->isReady())
            session_->setDirection(forward ? 1 : -1);
    });
    connect(panel_, &ControlPanel::flipClicked, this, [this] {
        if (session_ && session_->isReady())
            session_->flip();
    });
    connect(panel_, &ControlPanel::nextMissedClicked, this, [this] {
        if (!session_ || !session_->isReady())
            return;
        if (session_->isPlaying()) {
            session_->pause();
            panel_->setPlaying(false);
        }
        session_->nextMissedRegion();
    });
    connect(panel_, &ControlPanel::sizeModeChanged, this, [this](ControlPanel::SizeMode m) {
        settings_.sizeMode = static_cast<protocol::FrameSizeMode>(m);
        if (session_ && session_->isReady())
            session_->setFrameSize(settings_.sizeMode);
    });
    connect(panel_, &ControlPanel::seriesLengthChanged, this, [this](int n) {
        settings_.seriesLength = n;
        if (session_ && session_->isReady())
            session_->setSeriesLength(n);
    });
}

void HandheldWindow::wireView() {
    connect(view_, &FrameView::smallViewTapped, this, [this](ViewType v) {
        settings_.mainView = v;
        if (session_ && session_->isReady())
            session_->setMainView(v);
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
        if (!session_ || !session_->isReady())
            return;
        const std::int16_t y = static_cast<std::int16_t>(240 - steps * 40);
        session_->drag(true, {{240, 240}, {240, y}}, true);
    });
}

double HandheldWindow::toFullFrame() const {
    const int w = view_->frame().isNull() ? 480 : view_->frame().width();
    return 480.0 / std::max(1, w);
}

void HandheldWindow::flushDrag(bool penUp) {
    if (!session_ || !session_->isReady() || dragPoints_.size() < 2) {
        if (penUp)
            dragPoints_.clear();
        return;
    }
    const double k = toFullFrame();
    std::vector<protocol::PenPosition> pen;
    for (const QPointF& p : dragPoints_)
        pen.push_back({static_cast<std::int16_t>(std::lround(p.x() * k)),
                       static_cast<std::int16_t>(std::lround(p.y() * k))});
    session_->drag(dragZoom_, pen, penUp);
    const QPointF last = dragPoints_.back();
    dragPoints_.clear();
    if (!penUp)
        dragPoints_.append(last); // the next batch starts where this one ended
}

void HandheldWindow::onReady() {
    reconnectTries_ = 0;
    showMessage({});
    panel_->setSeriesLength(settings_.seriesLength);
    panel_->setSizeMode(static_cast<ControlPanel::SizeMode>(settings_.sizeMode));
    if (resume_ && resumeCamera_ >= 0)
        session_->step(resumeCamera_); // resume where we were before the drop
    else
        session_->refresh();
    resume_ = false;
    panel_->setMissedRegionsAvailable(session_->readingAvailable());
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
    resumeCamera_ = frame->info.cameraIndex;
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
    const bool transient = kind == ViewerErrorKind::ServerGone || kind == ViewerErrorKind::Timeout;
    if (transient && reconnectTries_ < kMaxReconnectTries) {
        ++reconnectTries_;
        resume_ = true;
        showMessage(text + tr("\nReconnecting (try %1) ...").arg(reconnectTries_));
        reconnectTimer_->start(kReconnectMs);
    }
}

void HandheldWindow::showMessage(const QString& message) {
    message_ = message;
    view_->setMessage(message);
}

void HandheldWindow::updateStatus() {
    if (!session_)
        return;
    const SessionStats& s = session_->stats();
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
    if (const auto reading = session_->readingStatus())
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
