#include "ServerTestSupport.h"

#include "wvc/codecs/ImageCodec.h"
#include "wvc/core/FrameLayout.h"
#include "wvc/protocol/MessageEncoder.h"

#include <QElapsedTimer>
#include <QMetaObject>
#include <QSslConfiguration>

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace wvc::test {

using namespace protocol;

FakeFrameSource::FakeFrameSource(int cameraCount, std::shared_ptr<FakeStats> stats,
                                 std::vector<bool> stops)
    : cameraCount_(cameraCount), stats_(std::move(stats)), stops_(std::move(stops)),
      thread_(QThread::currentThread()) {}

ComposedFrame FakeFrameSource::render(const NavigationState& state, FrameSize size,
                                      ViewType mainView) {
    if (QThread::currentThread() != thread_)
        stats_->wrongThread = true;
    stats_->renderThread = QThread::currentThread();
    if (stats_->delayMs > 0)
        std::this_thread::sleep_for(std::chrono::milliseconds(stats_->delayMs.load()));
    const FrameLayout layout(size, mainView);
    ComposedFrame frame;
    frame.image = RgbImage(layout.width(), layout.height());
    for (std::size_t i = 0; i < frame.image.pixels.size(); i += 3) {
        frame.image.pixels[i] = static_cast<std::uint8_t>(state.cameraIndex % 256);
        frame.image.pixels[i + 1] = size == FrameSize::Full ? 255 : 0;
        frame.image.pixels[i + 2] = static_cast<std::uint8_t>(40 * static_cast<int>(mainView));
    }
    OverlayMarker marker;
    marker.x = static_cast<float>(state.cameraIndex);
    marker.clip = layout.tile(mainView);
    frame.overlays.markers.push_back(marker);
    frame.renderMs = 1.0;
    ++stats_->renders;
    if (size == FrameSize::Full)
        ++stats_->fullRenders;
    return frame;
}

std::optional<ReadingSummary> FakeFrameSource::readingSummary() const {
    if (!stats_->reading)
        return std::nullopt;
    const double seen = std::min(1.0, stats_->renders.load() / 100.0);
    return ReadingSummary{seen, 0.5 * seen, 0.0};
}

std::optional<NavigationState> FakeFrameSource::missedRegionView(const NavigationState& from) {
    ++stats_->missedAsked;
    if (!stats_->reading || stats_->missedLeft.load() <= 0)
        return std::nullopt;
    --stats_->missedLeft;
    NavigationState s = from;
    s.cameraIndex = stats_->missedCamera;
    s.yawDeg = 30.0f;
    return s;
}

ServerLimits ServerFixture::testLimits() {
    ServerLimits limits;
    limits.handshakeTimeoutMs = 1500;
    limits.maxMessagesPerSecond = 500;
    return limits;
}

ServerFixture::ServerFixture(int cameraCount, ServerLimits limits, bool shareNetworkThread,
                             std::vector<bool> stops) {
    auto stats = stats_;
    const auto factory = [cameraCount, stats, stops] {
        return std::make_unique<FakeFrameSource>(cameraCount, stats, stops);
    };
    networkThread_.start();
    anchor_ = new QObject;
    anchor_->moveToThread(&networkThread_);
    if (shareNetworkThread)
        worker_ = std::make_unique<RenderWorker>(anchor_, factory);
    else
        worker_ = std::make_unique<RenderWorker>(factory);
    ServerConfig config;
    config.limits = limits;
    config.study.name = "fake";
    config.log = [this](const std::string& line) {
        std::lock_guard<std::mutex> lock(logMutex_);
        log_.push_back(line);
    };
    QMetaObject::invokeMethod(
        anchor_,
        [this, config] {
            server_ = new StreamServer(config, *worker_);
            server_->start();
            port_ = server_->port();
            token_ = server_->token();
        },
        Qt::BlockingQueuedConnection);
}

ServerFixture::~ServerFixture() {
    QMetaObject::invokeMethod(
        anchor_, [this] { delete server_; }, Qt::BlockingQueuedConnection);
    worker_.reset(); // a shared worker needs the network thread still running
    QMetaObject::invokeMethod(
        anchor_, [this] { delete anchor_; }, Qt::BlockingQueuedConnection);
    networkThread_.quit();
    networkThread_.wait();
}

bool ServerFixture::logged(const std::string& text) const {
    std::lock_guard<std::mutex> lock(logMutex_);
    for (const std::string& line : log_)
        if (line.find(text) != std::string::npos)
            return true;
    return false;
}

int ServerFixture::loggedCount(const std::string& text) const {
    std::lock_guard<std::mutex> lock(logMutex_);
    int n = 0;
    for (const std::string& line : log_)
        n += line.find(text) != std::string::npos ? 1 : 0;
    return n;
}

int ServerFixture::clientCount() {
    int count = 0;
    QMetaObject::invokeMethod(
        anchor_, [this, &count] { count = server_->clientCount(); }, Qt::BlockingQueuedConnection);
    return count;
}

bool RawChannel::connectTo(std::uint16_t port, const QList<QSslCertificate>& ca) {
    if (ca.isEmpty()) {
        socket_.connectToHost("127.0.0.1", port);
        return socket_.waitForConnected(5000);
    }
    QSslConfiguration config = socket_.sslConfiguration();
    config.setCaCertificates(ca);
    config.setPeerVerifyMode(QSslSocket::VerifyPeer);
    socket_.setSslConfiguration(config);
    socket_.connectToHostEncrypted("127.0.0.1", port);
    return socket_.waitForEncrypted(10000);
}

void RawChannel::send(const Message& message) {
    sendRaw(MessageEncoder::encode(message));
}

void RawChannel::sendRaw(const std::vector<std::uint8_t>& bytes) {
    socket_.write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()));
    socket_.waitForBytesWritten(5000);
}

std::optional<Message> RawChannel::next(int timeoutMs) {
    QElapsedTimer timer;
    timer.start();
    while (inbox_.empty()) {
        if (socket_.bytesAvailable() == 0) {
            const int left = timeoutMs - static_cast<int>(timer.elapsed());
            if (left <= 0 || socket_.state() != QAbstractSocket::ConnectedState ||
                !socket_.waitForReadyRead(left)) {
                if (socket_.bytesAvailable() == 0)
                    return std::nullopt;
            }
        }
        const QByteArray bytes = socket_.readAll();
        ParseResult r =
            parser_.feed(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        EXPECT_FALSE(r.error) << (r.error ? r.error->detail : "");
        for (Message& m : r.messages)
            inbox_.push_back(std::move(m));
        if (r.error)
            return std::nullopt;
    }
    Message m = std::move(inbox_.front());
    inbox_.pop_front();
    return m;
}

bool RawChannel::waitClosed(int timeoutMs, std::optional<Message>* last) {
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < timeoutMs) {
        if (std::optional<Message> m = next(50)) {
            if (last)
                *last = m;
            continue;
        }
        if (socket_.state() == QAbstractSocket::UnconnectedState)
            return true;
    }
    return false;
}

Welcome TestClient::connect(std::uint16_t port, const std::string& token, std::uint8_t codec,
                            FrameSizeMode size, const QList<QSslCertificate>& ca,
                            std::uint8_t features) {
    Welcome welcome;
    EXPECT_TRUE(rendering.connectTo(port, ca));
    Hello hello;
    hello.token = token;
    hello.codec = codec;
    hello.sizeMode = size;
    hello.clientName = "test";
    hello.features = features;
    rendering.send(hello);
    std::optional<Message> answer = rendering.next();
    EXPECT_TRUE(answer && std::holds_alternative<Welcome>(*answer));
    if (answer && std::holds_alternative<Welcome>(*answer))
        welcome = std::get<Welcome>(*answer);
    EXPECT_TRUE(command.connectTo(port, ca));
    command.send(CommandHello{welcome.clientId, welcome.secret});
    std::optional<Message> ack = command.next();
    EXPECT_TRUE(ack && std::holds_alternative<CommandWelcome>(*ack));
    return welcome;
}

std::uint32_t TestClient::send(Command c) {
    c.seq = nextSeq_++;
    command.send(c);
    return c.seq;
}

std::vector<Frame> TestClient::collect(std::uint32_t seq, CommandDone* done, int timeoutMs) {
    std::vector<Frame> frames;
    while (std::optional<Message> m = rendering.next(timeoutMs)) {
        if (auto* f = std::get_if<Frame>(&*m))
            frames.push_back(std::move(*f));
        else if (auto* e = std::get_if<ErrorReport>(&*m))
            errors.push_back(*e);
        else if (auto* r = std::get_if<ReadingStatus>(&*m))
            readings.emplace_back(frames.empty() ? 0u : frames.back().frameIndex, *r);
        else if (auto* d = std::get_if<CommandDone>(&*m); d && d->seq == seq) {
            if (done)
                *done = *d;
            return frames;
        }
    }
    ADD_FAILURE() << "no CommandDone for command " << seq;
    return frames;
}

Command play(std::uint16_t length, std::int8_t direction) {
    Command c;
    c.kind = CommandKind::Play;
    c.seriesLength = length;
    c.direction = direction;
    return c;
}

Command pause(std::uint32_t frameIndex) {
    Command c;
    c.kind = CommandKind::Pause;
    c.frameIndex = frameIndex;
    return c;
}

Command simple(CommandKind kind) {
    Command c;
    c.kind = kind;
    return c;
}

Command drag(CommandKind kind, std::vector<PenPosition> pen, bool penUp) {
    Command c;
    c.kind = kind;
    c.pen = std::move(pen);
    c.penUp = penUp;
    return c;
}

int rawRed(const Frame& frame) {
    const RgbImage image = makeCodec(CodecId::Raw)->decode(frame.image, frame.width, frame.height);
    return image.pixels.empty() ? -1 : image.pixels[0];
}

} // namespace wvc::test
