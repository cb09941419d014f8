/// @file LoadBenchClients.cxx
#include "LoadBenchClients.h"

#include <QElapsedTimer>

namespace wvc::bench {

/// @brief One session and its counters at the window's edges.
struct LoadClients::Client {
    std::unique_ptr<RemoteSession> session;
    std::string address;
    int direction = 1;
    bool playing = false;
    std::size_t shownAtStart = 0, shownAtEnd = 0;
    std::size_t waitsAtStart = 0, waitsAtEnd = 0;
    int serverErrors = 0;
    std::string failure;
};

LoadClients::LoadClients(int count, const ViewerSettings& base, QObject* parent) : QObject(parent) {
    for (int i = 0; i < count; ++i) {
        auto c = std::make_unique<Client>();
        c->session = std::make_unique<RemoteSession>();
        c->address = "127.0.0." + std::to_string(10 + i);
        wire(*c);
        ViewerSettings s = base;
        s.localAddress = c->address;
        s.clientName = "wvc-bench load " + std::to_string(i + 1);
        c->session->start(s);
        clients_.push_back(std::move(c));
    }
}

LoadClients::~LoadClients() = default;

void LoadClients::wire(Client& c) {
    Client* cp = &c;
    RemoteSession* s = c.session.get();
    connect(s, &RemoteSession::ready, this, [s] { s->play(-1, 1); });
    connect(s, &RemoteSession::frameShown, this, [cp] { cp->playing = true; });
    connect(s, &RemoteSession::playStopped, this, [this, cp, s] {
        if (stopping_ || !cp->failure.empty())
            return;
        cp->direction = -cp->direction; // the end of the path: back the other way
        s->play(-1, cp->direction);
    });
    connect(s, &RemoteSession::serverError, this, [cp] { ++cp->serverErrors; });
    connect(s, &RemoteSession::failed, this, [this, cp](ViewerErrorKind, const QString& m) {
        if (!stopping_)
            cp->failure = m.toStdString();
    });
}

bool LoadClients::allPlaying() const {
    for (const auto& c : clients_)
        if (!c->playing)
            return false;
    return true;
}

bool LoadClients::anyFailed() const {
    for (const auto& c : clients_)
        if (!c->failure.empty())
            return true;
    return false;
}

namespace {
double nowS() {
    static QElapsedTimer clock = [] {
        QElapsedTimer t;
        t.start();
        return t;
    }();
    return clock.nsecsElapsed() / 1e9;
}
} // namespace

void LoadClients::startWindow() {
    for (auto& c : clients_) {
        c->shownAtStart = c->session->stats().framesShown;
        c->waitsAtStart = c->session->stats().seriesWaitS.size();
    }
    windowS_ = -nowS();
}

void LoadClients::endWindow() {
    windowS_ += nowS();
    for (auto& c : clients_) {
        c->shownAtEnd = c->session->stats().framesShown;
        c->waitsAtEnd = c->session->stats().seriesWaitS.size();
    }
}

void LoadClients::stop() {
    stopping_ = true;
    for (auto& c : clients_)
        if (c->session->isReady())
            c->session->goodbye();
}

std::vector<LoadClientResult> LoadClients::results() const {
    std::vector<LoadClientResult> out;
    for (const auto& c : clients_) {
        LoadClientResult r;
        r.address = c->address;
        r.frames = c->shownAtEnd - c->shownAtStart;
        r.fps = windowS_ > 0 ? r.frames / windowS_ : 0.0;
        const auto& waits = c->session->stats().seriesWaitS;
        r.waitS.assign(waits.begin() + static_cast<long>(c->waitsAtStart),
                       waits.begin() + static_cast<long>(c->waitsAtEnd));
        r.serverErrors = c->serverErrors;
        r.failure = c->failure;
        out.push_back(std::move(r));
    }
    return out;
}

} // namespace wvc::bench
