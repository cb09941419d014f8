/// @file PaperBenchHarness.cxx
#include "PaperBenchHarness.h"

#include "wvc/client/RemoteSession.h"
#include "wvc/core/Error.h"
#include "wvc/server/StreamServer.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QThread>
#include <QTimer>

namespace wvc::bench {

namespace {
constexpr int kRunTimeoutMs = 600000;

/// Runs the event loop until `done` says so (checked on every idle()) or the timeout.
void runSession(RemoteSession& session, const ViewerSettings& settings,
                const std::function<void()>& begin, const std::function<bool()>& next) {
    QEventLoop loop;
    std::string failure;
    bool started = false;
    QObject::connect(&session, &RemoteSession::ready, &loop, [&] {
        started = true;
        begin();
    });
    QObject::connect(&session, &RemoteSession::idle, &loop, [&] {
        if (started && !session.isPlaying() && !next())
            loop.quit();
    });
    QObject::connect(&session, &RemoteSession::failed, &loop,
                     [&](ViewerErrorKind, const QString& m) {
                         failure = m.toStdString();
                         loop.quit();
                     });
    QTimer::singleShot(kRunTimeoutMs, &loop, [&] {
        failure = "benchmark run timed out";
        loop.quit();
    });
    session.start(settings);
    loop.exec();
    if (!failure.empty())
        throw ProtocolError("paper bench client: " + failure);
    QEventLoop closing;
    QObject::connect(&session, &RemoteSession::closed, &closing, &QEventLoop::quit);
    QTimer::singleShot(300, &closing, &QEventLoop::quit);
    session.goodbye();
    closing.exec();
}
} // namespace

PaperHarness::PaperHarness(RenderWorker::Factory makeSource, int samples,
                           const LinkProfile& profile) {
    worker_ = std::make_unique<RenderWorker>([makeSource, samples] {
        return std::make_unique<CachedFrameSource>(makeSource(), samples);
    });
    serverThread_ = std::make_unique<QThread>();
    serverThread_->start();
    serverContext_ = new QObject;
    serverContext_->moveToThread(serverThread_.get());
    std::string error;
    QMetaObject::invokeMethod(
        serverContext_,
        [this, &error] {
            try {
                ServerConfig config;
                config.study.name = "paper-bench";
                config.log = [](const std::string&) {};
                server_ = new StreamServer(config, *worker_, serverContext_);
                server_->start();
                token_ = server_->token();
            } catch (const Error& e) {
                error = e.what();
            }
        },
        Qt::BlockingQueuedConnection);
    if (error.empty())
        relay_ = std::make_unique<LinkRelay>(profile, "127.0.0.1", server_->port());
    else
        throw IoError("paper bench server: " + error);
}

PaperHarness::~PaperHarness() {
    relay_.reset();
    QMetaObject::invokeMethod(
        serverContext_,
        [this] {
            server_->stop();
            delete serverContext_;
        },
        Qt::BlockingQueuedConnection);
    serverThread_->quit();
    serverThread_->wait();
    worker_.reset();
}

void PaperHarness::onSource(const std::function<void(CachedFrameSource&)>& fn) {
    auto done = std::make_shared<std::promise<void>>();
    std::future<void> f = done->get_future();
    worker_->post([fn, done](FrameSource& s) {
        try {
            fn(static_cast<CachedFrameSource&>(s));
            done->set_value();
        } catch (...) {
            done->set_exception(std::current_exception());
        }
    });
    f.get();
}

ViewerSettings PaperHarness::clientSettings() const {
    ViewerSettings s;
    s.host = "127.0.0.1";
    s.port = relay_->port();
    s.token = token_;
    s.clientName = "wvc-bench-paper";
    s.deviceFrameMs = static_cast<int>(relay_->profile().deviceFrameS * 1000 + 0.5);
    return s;
}

ClientRun PaperHarness::play(const ViewerSettings& settings, int frames) {
    RemoteSession session;
    int direction = 1;
    runSession(
        session, settings, [&] { session.play(frames, direction); },
        [&] {
            const int rest = frames - static_cast<int>(session.playFramesShown());
            if (rest <= 0)
                return false;
            if (session.lastDone().atEnd)
                direction = -direction;
            session.play(rest, direction);
            return true;
        });
    ClientRun run;
    run.stats = session.stats();
    run.framesShown = session.playFramesShown();
    run.elapsedS = session.playElapsedS();
    return run;
}

ClientRun PaperHarness::drags(const ViewerSettings& settings,
                              const std::vector<std::vector<protocol::PenPosition>>& paths,
                              bool intermediate) {
    // The commands, in order: each a pen list.
    std::vector<std::vector<protocol::PenPosition>> commands;
    for (const auto& path : paths) {
        if (intermediate) {
            commands.push_back(path);
            continue;
        }
        for (std::size_t i = 1; i < path.size(); ++i) {
            protocol::PenPosition from = path[i];
            from.x = static_cast<std::int16_t>(from.x > 0 ? from.x - 1 : from.x + 1);
            commands.push_back({from, path[i]});
        }
    }
    RemoteSession session;
    std::size_t nextCommand = 0;
    QElapsedTimer clock;
    double elapsed = 0;
    std::size_t shownBefore = 0;
    auto sendNext = [&] {
        if (nextCommand >= commands.size()) {
            elapsed = clock.nsecsElapsed() / 1e9;
            return false;
        }
        session.drag(false, commands[nextCommand++], true);
        return true;
    };
    runSession(
        session, settings,
        [&] {
            shownBefore = session.stats().framesShown;
            clock.start();
            sendNext();
        },
        sendNext);
    ClientRun run;
    run.stats = session.stats();
    run.framesShown = run.stats.framesShown - shownBefore;
    run.elapsedS = elapsed;
    return run;
}

} // namespace wvc::bench
