/// @file HeadlessClient.cxx
#include "HeadlessClient.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"

#include <QCoreApplication>
#include <QDir>
#include <QTimer>

#include <cstdio>
#include <iostream>

namespace wvc {

HeadlessClient::HeadlessClient(HeadlessOptions options, QObject* parent)
    : QObject(parent), options_(std::move(options)) {
    connect(&session_, &RemoteSession::ready, this, [this] { advance(); });
    connect(&session_, &RemoteSession::idle, this, &HeadlessClient::onIdle);
    connect(&session_, &RemoteSession::frameShown, this, &HeadlessClient::onFrameShown);
    connect(&session_, &RemoteSession::serverError, this, [this](const QString& m) {
        std::cerr << "wvc-client: " << m.toStdString() << "\n";
        if (serverErrors_++ == 0)
            firstServerError_ = m.toStdString();
    });
    connect(&session_, &RemoteSession::failed, this, [this](ViewerErrorKind, const QString& m) {
        failAndExit(Error(Error::Kind::Protocol, "").exitCode(), m.toStdString());
    });
    connect(&session_, &RemoteSession::closed, this, &HeadlessClient::finish);
}

void HeadlessClient::start() {
    try {
        if (!options_.saveFramesDir.empty())
            saver_ = std::make_unique<FrameSaver>(options_.saveFramesDir, true);
        if (!options_.savePlainDir.empty())
            plainSaver_ = std::make_unique<FrameSaver>(options_.savePlainDir, false);
    } catch (const Error& e) {
        return failAndExit(e.exitCode(), e.what());
    }
    if (!options_.savePayloadsDir.empty()) {
        if (!QDir().mkpath(QString::fromStdString(options_.savePayloadsDir)))
            return failAndExit(Error(Error::Kind::Io, "").exitCode(),
                               "cannot create the folder " + options_.savePayloadsDir);
        connect(&session_, &RemoteSession::frameArrived, this, &HeadlessClient::savePayload);
    }
    session_.start(options_.settings);
}

void HeadlessClient::savePayload(const protocol::Frame& frame) {
    // frame-NNNNNN.<codec>: the image payload exactly as it came off the wire (e.g. a JPEG
    // stream), for checking it with an independent decoder.
    char name[64];
    std::snprintf(name, sizeof name, "/frame-%06u.%s", frame.frameIndex,
                  protocol::codecWireName(frame.codec));
    try {
        writeFileAtomically(options_.savePayloadsDir + name, frame.image);
    } catch (const Error& e) {
        failAndExit(e.exitCode(), e.what());
    }
}

void HeadlessClient::onFrameShown(const DecodedFramePtr& frame) {
    try {
        if (saver_)
            saver_->save(*frame);
        if (plainSaver_)
            plainSaver_->save(*frame);
    } catch (const Error& e) {
        return failAndExit(e.exitCode(), e.what());
    }
    const bool pauseNow = step_ == Step::Play && !paused_ && options_.pauseAfter >= 0 &&
                          static_cast<int>(session_.playFramesShown()) >= options_.pauseAfter;
    if (pauseNow) {
        paused_ = true;
        session_.pause();
    }
}

void HeadlessClient::onIdle() {
    if (step_ != Step::Connecting && step_ != Step::Done)
        advance();
}

void HeadlessClient::advance() {
    switch (step_) {
    case Step::Connecting:
        step_ = Step::Refresh;
        session_.refresh();
        return;
    case Step::Refresh:
        step_ = Step::Drag;
        if (options_.drag.size() >= 2)
            return session_.drag(options_.zoomDrag, options_.drag, true);
        [[fallthrough]];
    case Step::Drag:
        step_ = Step::Play;
        if (options_.playFrames > 0)
            return session_.play(options_.playFrames);
        [[fallthrough]];
    case Step::Play: {
        step_ = Step::Resume;
        const int rest = options_.playFrames - static_cast<int>(session_.playFramesShown());
        if (paused_ && rest > 0 && !session_.lastDone().atEnd)
            return session_.play(rest);
        [[fallthrough]];
    }
    case Step::Resume:
        step_ = Step::Done;
        session_.goodbye();
        return;
    case Step::Done:
        return;
    }
}

void HeadlessClient::finish() {
    if (exiting_)
        return;
    try {
        if (!options_.statsPath.empty()) {
            writeFileAtomically(options_.statsPath, session_.stats().toJson() + "\n");
        }
    } catch (const Error& e) {
        return failAndExit(e.exitCode(), e.what());
    }
    const SessionStats& s = session_.stats();
    std::cout << "frames shown " << s.framesShown << ", received " << s.framesReceived
              << ", dropped " << s.framesDropped << ", " << s.bytesImage << " image bytes, "
              << s.bytesVector << " vector bytes, " << s.fps() << " fps, mean wait "
              << s.meanWaitS() << " s\n";
    if (serverErrors_ > 0) // a script whose commands failed on the server did not succeed
        return failAndExit(Error(Error::Kind::Protocol, "").exitCode(),
                           "the server reported " + std::to_string(serverErrors_) +
                               " error(s); the first: " + firstServerError_);
    exiting_ = true;
    QTimer::singleShot(0, qApp, [] { QCoreApplication::exit(0); });
}

void HeadlessClient::failAndExit(int code, const std::string& message) {
    if (exiting_)
        return;
    exiting_ = true;
    std::cerr << "wvc-client: " << message << "\n";
    QTimer::singleShot(0, qApp, [code] { QCoreApplication::exit(code); });
}

} // namespace wvc
