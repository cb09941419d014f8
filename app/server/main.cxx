// wvc-server: serves a prepared study to handheld/headless clients (docs/PROTOCOL.md).
#include "ServerFindings.h"
#include "ServerOptions.h"

#include "wvc/core/Error.h"
#include "wvc/reading/StudyReading.h"
#include "wvc/rendering/GlDriverPin.h"
#include "wvc/rendering/StudyFrameSource.h"
#include "wvc/server/RenderWorker.h"
#include "wvc/server/StreamServer.h"
#include "wvc/study/StudyFolder.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSocketNotifier>
#include <QTimer>

#include <csignal>
#include <filesystem>
#include <iostream>
#include <sys/resource.h>
#include <unistd.h>

namespace {

int signalPipe[2] = {-1, -1};

void onSignal(int) {
    const char byte = 1;
    [[maybe_unused]] const ssize_t n = ::write(signalPipe[1], &byte, 1);
}

/// SIGINT/SIGTERM end the event loop through a self-pipe (the handler does nothing else).
void quitOnSignals(QCoreApplication& app) {
    if (::pipe(signalPipe) != 0)
        throw wvc::IoError("cannot create the signal pipe");
    auto* notifier = new QSocketNotifier(signalPipe[0], QSocketNotifier::Read, &app);
    QObject::connect(notifier, &QSocketNotifier::activated, &app, [&app] {
        char byte = 0;
        [[maybe_unused]] const ssize_t n = ::read(signalPipe[0], &byte, 1);
        app.quit();
    });
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::signal(SIGPIPE, SIG_IGN);
}

/// A connection flood must meet the connection caps, not the descriptor limit: raise the
/// soft limit on open files to the hard one.
void raiseOpenFileLimit() {
    rlimit limit{};
    if (::getrlimit(RLIMIT_NOFILE, &limit) == 0 && limit.rlim_cur < limit.rlim_max) {
        limit.rlim_cur = limit.rlim_max;
        ::setrlimit(RLIMIT_NOFILE, &limit);
    }
}

void flushBriefly(QCoreApplication& app) {
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < 300)
        app.processEvents(QEventLoop::AllEvents, 50);
}

wvc::ServerConfig configFor(const wvc::ServerOptions& o, const wvc::Study& study) {
    wvc::ServerConfig config;
    config.listenAddress = o.listen;
    config.port = o.port;
    config.webPort = o.webPort;
    config.token = o.token;
    config.tlsCertPath = o.tlsCert;
    config.tlsKeyPath = o.tlsKey;
    config.viewerDefaults.codec = o.viewerCodec;
    config.viewerDefaults.sizeMode = o.viewerSize;
    if (o.maxConnections)
        config.limits.admission.maxConnections = *o.maxConnections;
    if (o.maxConnectionsPerAddress)
        config.limits.admission.maxConnectionsPerAddress = *o.maxConnectionsPerAddress;
    config.study.name = std::filesystem::path(o.studyDir).filename().string();
    if (config.study.name.empty())
        config.study.name = std::filesystem::path(o.studyDir).parent_path().filename().string();
    for (int i = 0; i < 3; ++i) {
        config.study.dims[i] = study.info.dims[i];
        config.study.spacingMm[i] = static_cast<float>(study.info.spacingMm[i]);
    }
    config.study.centerlineLengthMm = static_cast<float>(study.info.centerlineLengthMm);
    return config;
}

int run(int argc, char** argv) {
    raiseOpenFileLimit();
    QCoreApplication app(argc, argv);
    const wvc::ServerOptions options =
        wvc::ServerOptions::parse(std::vector<std::string>(argv + 1, argv + argc));
    if (options.help) // parse printed the usage
        return 0;
    const wvc::Study study = wvc::StudyFolder::read(options.studyDir);
    // The frames served count towards the study's reading, kept in the study folder.
    wvc::StudyReading reading(study, options.studyDir);
    // The OpenGL context is created, used and destroyed on the render thread only. One probe
    // frame there makes a server that cannot render (no display, no OpenGL 3.2) fail at start
    // with one line, rather than answer every viewer's command with an error. The probe is
    // shown to no one, so the reading is attached after it.
    wvc::ServerFindings findings(options.studyDir, study);
    const wvc::WallSmoothingPreset smoothing = options.wallSmoothing;
    wvc::RenderWorker worker([&study, &findings, &reading, smoothing] {
        auto source = std::make_unique<wvc::StudyFrameSource>(
            study, wvc::StudyFrameSource::MapperKind::Wvc, smoothing);
        source->setMarks(findings.marks());
        source->render(wvc::NavigationState{}, wvc::FrameSize::Half, wvc::ViewType::Endoscopic);
        source->setReading(&reading);
        return source;
    });
    findings.attach(worker);
    // Said once the server can render: a server that cannot fails with one line alone.
    std::cerr << "wvc-server: " << reading.note() << std::endl;
    QTimer autosave;
    QObject::connect(&autosave, &QTimer::timeout, [&reading] {
        if (!reading.saveIfDue(5.0) && !reading.lastSaveError().empty())
            std::cerr << "wvc-server: the reading was not saved: " << reading.lastSaveError()
                      << std::endl;
    });
    autosave.start(5000);
    int code = 0;
    {
        wvc::ServerConfig config = configFor(options, study);
        config.onBookmark = [&findings](const wvc::ViewerBookmark& b) { findings.add(b); };
        wvc::StreamServer server(config, worker);
        server.start();
        quitOnSignals(app);
        std::cout << server.readyLine() << std::endl;
        if (server.webPort())
            std::cout << server.webViewerLine() << std::endl;
        code = app.exec();
        server.stop();
        autosave.stop();
        try {
            reading.save();
        } catch (const wvc::Error& e) {
            std::cerr << "wvc-server: the reading was not saved: " << e.what() << std::endl;
        }
        flushBriefly(app); // lets the "shutting down" refusals reach the clients
        std::cerr << "wvc-server: stopped" << std::endl;
    }
    // No OpenGL context is made after this: the driver may stay loaded to the end, so that
    // what it holds is not lost when the worker's render window closes (GlDriverPin.h).
    wvc::GlDriverPin::pinLoadedDrivers();
    return code;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const wvc::Error& e) {
        std::cerr << "wvc-server: " << e.what() << "\n";
        return e.exitCode();
    } catch (const std::exception& e) {
        std::cerr << "wvc-server: internal error: " << e.what() << "\n";
        return 70;
    }
}
