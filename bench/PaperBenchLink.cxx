/// @file PaperBenchLink.cxx
#include "PaperBenchLink.h"

#include "wvc/core/Error.h"

#include <QHostAddress>
#include <QMetaObject>
#include <QObject>
#include <QTcpServer>
#include <QTcpSocket>
#include <QThread>
#include <QTimer>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <list>
#include <map>
#include <mutex>
#include <random>

namespace wvc::bench {

std::optional<LinkProfile> linkProfile(const std::string& name) {
    if (name == "paper")
        return LinkProfile{"paper", 1.0e6, 8192, 0.0005, 0.0};
    if (name == "80211b")
        return LinkProfile{"80211b", 5.0e6 / 8, 8192, 0.0015, 0.0035};
    if (name == "80211n")
        return LinkProfile{"80211n", 100.0e6 / 8, 65536, 0.001, 0.0002};
    if (name == "pda") {
        // The paper's PDA: about 285 ms per frame at series 1, of which about 100 ms decode
        // and display. 285 = round trip + render (1/42.8 s, Table 4) + transfer of a half
        // frame at 802.11b's rate (about 15 ms for 9 KB) + 100: a round trip of about 146 ms.
        LinkProfile pda{"pda", 5.0e6 / 8, 8192, 0.071, 0.0035};
        pda.deviceFrameS = 0.100;
        return pda;
    }
    return std::nullopt;
}

TokenPacer::TokenPacer(double bytesPerSecond, double burstBytes)
    : rate_(bytesPerSecond), burst_(burstBytes), tokens_(burstBytes) {}

void TokenPacer::advance(double nowS) {
    if (startS_ < 0) {
        startS_ = lastS_ = nowS;
        allowed_ = burst_;
    }
    if (nowS > lastS_) {
        tokens_ = std::min(burst_, tokens_ + rate_ * (nowS - lastS_));
        allowed_ += rate_ * (nowS - lastS_);
        lastS_ = nowS;
    }
}

std::size_t TokenPacer::grant(double nowS, std::size_t wanted) {
    advance(nowS);
    const std::size_t n = std::min<std::size_t>(wanted, static_cast<std::size_t>(tokens_));
    tokens_ -= static_cast<double>(n);
    released_ += n;
    maxExcess_ = std::max(maxExcess_, static_cast<double>(released_) - allowed_);
    return n;
}

void TokenPacer::setRate(double nowS, double bytesPerSecond) {
    advance(nowS);
    rate_ = bytesPerSecond;
}

namespace {

constexpr qint64 kMaxPendingBytes = 256 * 1024; ///< read no more from a source than this
constexpr qint64 kMaxSinkBacklog = 256 * 1024;  ///< unsent bytes in the sink socket

double nowSeconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

/// @brief One direction of one connection: source -> pacer -> delay line -> sink.
struct Pipe {
    QTcpSocket* source = nullptr;
    QTcpSocket* sink = nullptr;
    TokenPacer pacer;
    QByteArray pending;
    std::deque<std::pair<double, QByteArray>> flight; ///< (due time, bytes), in order
    double lastDueS = 0;
    std::uint64_t delivered = 0;

    Pipe(double rate, double burst) : pacer(rate, burst) {}
    bool drained() const { return pending.isEmpty() && flight.empty(); }
};

/// @brief An accepted client connection and its upstream connection to the server.
struct RelayConnection {
    QTcpSocket* client = nullptr;
    QTcpSocket* upstream = nullptr;
    Pipe up, down;
    bool upstreamReady = false;
    bool closing = false;
    RelayConnection(double rate, double burst) : up(rate, burst), down(rate, burst) {}
};

} // namespace

/// @brief The relay's objects, living on the relay thread.
class LinkRelayCore {
public:
    LinkRelayCore(LinkProfile profile, std::string host, std::uint16_t port)
        : profile_(std::move(profile)), host_(std::move(host)), targetPort_(port), rng_(7) {}

    std::uint16_t listen(QObject* parent) {
        server_ = new QTcpServer(parent);
        QObject::connect(server_, &QTcpServer::newConnection, server_, [this] { accept(); });
        if (!server_->listen(QHostAddress::LocalHost, 0))
            throw IoError("link relay: cannot listen on 127.0.0.1");
        timer_ = new QTimer(parent);
        timer_->setTimerType(Qt::PreciseTimer);
        timer_->setInterval(1);
        QObject::connect(timer_, &QTimer::timeout, timer_, [this] { tick(); });
        timer_->start();
        return server_->serverPort();
    }

    LinkStats stats() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return stats_;
    }

    void setDelay(double oneWayDelayS, double jitterS) {
        profile_.oneWayDelayS = oneWayDelayS;
        profile_.jitterS = jitterS;
    }

    void drop(double downS) {
        downUntilS_ = nowSeconds() + downS;
        for (auto& c : connections_) {
            c.client->abort();
            c.upstream->abort();
            c.up.pending.clear();
            c.up.flight.clear();
            c.down.pending.clear();
            c.down.flight.clear();
            std::lock_guard<std::mutex> lock(mutex_);
            ++stats_.dropped;
        }
    }

    void stall(double seconds) { stalledUntilS_ = nowSeconds() + seconds; }

    void setRate(double bytesPerSecond) {
        const double now = nowSeconds();
        profile_.bytesPerSecond = bytesPerSecond;
        for (auto& c : connections_) {
            c.up.pacer.setRate(now, bytesPerSecond);
            c.down.pacer.setRate(now, bytesPerSecond);
        }
    }

    void shutdown() {
        if (timer_)
            timer_->stop();
        for (auto& c : connections_) {
            c.client->abort();
            c.upstream->abort();
        }
        connections_.clear();
        if (server_)
            server_->close();
    }

private:
    void accept() {
        while (QTcpSocket* client = server_->nextPendingConnection()) {
            if (nowSeconds() < downUntilS_) { // the link is down: nothing gets through
                client->abort();
                client->deleteLater();
                std::lock_guard<std::mutex> lock(mutex_);
                ++stats_.dropped;
                continue;
            }
            connections_.emplace_back(profile_.bytesPerSecond, profile_.burstBytes);
            RelayConnection& c = connections_.back();
            c.client = client;
            c.upstream = new QTcpSocket(server_);
            c.client->setReadBufferSize(kMaxPendingBytes);
            c.upstream->setReadBufferSize(kMaxPendingBytes);
            c.up.source = c.client;
            c.up.sink = c.upstream;
            c.down.source = c.upstream;
            c.down.sink = c.client;
            RelayConnection* cp = &c;
            QObject::connect(c.upstream, &QTcpSocket::connected, server_,
                             [cp] { cp->upstreamReady = true; });
            // From the client's own loopback address, so that the server's per-address
            // caps see each simulated handheld as itself.
            c.upstream->bind(c.client->peerAddress(), 0);
            c.upstream->connectToHost(QString::fromStdString(host_), targetPort_);
            std::lock_guard<std::mutex> lock(mutex_);
            ++stats_.connections;
        }
    }

    double delay() {
        std::uniform_real_distribution<double> u(0.0, profile_.jitterS);
        return profile_.oneWayDelayS + (profile_.jitterS > 0 ? u(rng_) : 0.0);
    }

    void pump(Pipe& p, double now, bool sinkReady) {
        const qint64 room = kMaxPendingBytes - p.pending.size();
        if (room > 0 && p.source->bytesAvailable() > 0)
            p.pending.append(p.source->read(room));
        if (!p.pending.isEmpty()) {
            const std::size_t n = p.pacer.grant(now, static_cast<std::size_t>(p.pending.size()));
            if (n > 0) {
                p.lastDueS = std::max(p.lastDueS, now + delay());
                p.flight.emplace_back(p.lastDueS, p.pending.left(static_cast<int>(n)));
                p.pending.remove(0, static_cast<int>(n));
            }
        }
        while (sinkReady && !p.flight.empty() && p.flight.front().first <= now &&
               p.sink->bytesToWrite() < kMaxSinkBacklog) {
            p.sink->write(p.flight.front().second);
            p.delivered += static_cast<std::uint64_t>(p.flight.front().second.size());
            p.flight.pop_front();
        }
    }

    static bool gone(const QTcpSocket* s) {
        return s->state() == QAbstractSocket::UnconnectedState;
    }

    /// True when the connection is finished and can be removed.
    bool service(RelayConnection& c, double now, bool stalled) {
        if (c.upstreamReady && !stalled) {
            pump(c.up, now, true);
            pump(c.down, now, c.client->state() == QAbstractSocket::ConnectedState);
        } else if (c.upstreamReady) {
            // Stalled: nothing is read, granted or delivered; what was due waits until after.
        } else if (gone(c.upstream) && c.upstream->error() != QAbstractSocket::UnknownSocketError) {
            c.client->abort();
            return true;
        }
        const bool upDone = gone(c.client) && c.client->bytesAvailable() == 0 && c.up.drained();
        const bool downDone = c.upstreamReady && gone(c.upstream) &&
                              c.upstream->bytesAvailable() == 0 && c.down.drained();
        if (upDone && !gone(c.upstream) && c.upstream->bytesToWrite() == 0)
            c.upstream->disconnectFromHost();
        if (downDone && !gone(c.client) && c.client->bytesToWrite() == 0)
            c.client->disconnectFromHost();
        return gone(c.client) && gone(c.upstream);
    }

    void tick() {
        const double now = nowSeconds();
        const bool stalled = now < stalledUntilS_;
        for (auto it = connections_.begin(); it != connections_.end();) {
            const bool finished = service(*it, now, stalled);
            record(*it);
            if (finished) {
                it->client->deleteLater();
                it->upstream->deleteLater();
                it = connections_.erase(it);
            } else {
                ++it;
            }
        }
    }

    void record(const RelayConnection& c) {
        std::lock_guard<std::mutex> lock(mutex_);
        stats_.maxExcessBytes = std::max(
            {stats_.maxExcessBytes, c.up.pacer.maxExcessBytes(), c.down.pacer.maxExcessBytes()});
        totals_[&c] = {c.up.delivered, c.down.delivered};
        stats_.bytesToServer = retired_[0];
        stats_.bytesToClient = retired_[1];
        for (const auto& [key, t] : totals_) {
            stats_.bytesToServer += t.first;
            stats_.bytesToClient += t.second;
        }
        if (gone(c.client) && gone(c.upstream)) {
            retired_[0] += c.up.delivered;
            retired_[1] += c.down.delivered;
            totals_.erase(&c);
        }
    }

    LinkProfile profile_;
    std::string host_;
    std::uint16_t targetPort_;
    std::mt19937 rng_;
    QTcpServer* server_ = nullptr;
    QTimer* timer_ = nullptr;
    std::list<RelayConnection> connections_;
    mutable std::mutex mutex_;
    LinkStats stats_;
    std::map<const RelayConnection*, std::pair<std::uint64_t, std::uint64_t>> totals_;
    std::uint64_t retired_[2] = {0, 0};
    double downUntilS_ = 0;    ///< drop(): new connections are cut until then
    double stalledUntilS_ = 0; ///< stall(): nothing moves until then
};

LinkRelay::LinkRelay(LinkProfile profile, std::string targetHost, std::uint16_t targetPort)
    : profile_(profile), thread_(std::make_unique<QThread>()) {
    thread_->start();
    context_ = new QObject;
    context_->moveToThread(thread_.get());
    core_ = new LinkRelayCore(std::move(profile), std::move(targetHost), targetPort);
    std::string error;
    QMetaObject::invokeMethod(
        context_,
        [this, &error] {
            try {
                port_ = core_->listen(context_);
            } catch (const Error& e) {
                error = e.what();
            }
        },
        Qt::BlockingQueuedConnection);
    if (!error.empty()) {
        stop();
        throw IoError(error);
    }
}

LinkRelay::~LinkRelay() {
    stop();
}

void LinkRelay::stop() {
    if (!context_)
        return;
    QMetaObject::invokeMethod(
        context_,
        [this] {
            core_->shutdown();
            delete context_; // deletes the server, the timer and the sockets
        },
        Qt::BlockingQueuedConnection);
    context_ = nullptr;
    thread_->quit();
    thread_->wait();
    delete core_;
    core_ = nullptr;
}

void LinkRelay::setDelay(double oneWayDelayS, double jitterS) {
    QMetaObject::invokeMethod(
        context_, [this, oneWayDelayS, jitterS] { core_->setDelay(oneWayDelayS, jitterS); },
        Qt::BlockingQueuedConnection);
}

void LinkRelay::drop(double downS) {
    QMetaObject::invokeMethod(
        context_, [this, downS] { core_->drop(downS); }, Qt::BlockingQueuedConnection);
}

void LinkRelay::stall(double seconds) {
    QMetaObject::invokeMethod(
        context_, [this, seconds] { core_->stall(seconds); }, Qt::BlockingQueuedConnection);
}

void LinkRelay::setRate(double bytesPerSecond) {
    QMetaObject::invokeMethod(
        context_, [this, bytesPerSecond] { core_->setRate(bytesPerSecond); },
        Qt::BlockingQueuedConnection);
}

LinkStats LinkRelay::stats() const {
    return core_->stats();
}

} // namespace wvc::bench
