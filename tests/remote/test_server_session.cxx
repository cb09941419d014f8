// Server library behaviour through the real protocol on 127.0.0.1 with a FrameSource double:
// handshake, series, rollback on pause, intermediate drag frames, auto size, codecs.
#include "ServerTestSupport.h"

#include "wvc/codecs/ImageCodec.h"
#include "wvc/codecs/OverlayCodec.h"
#include "wvc/core/Error.h"
#include "wvc/protocol/DragPositions.h"

#include <gtest/gtest.h>

using namespace wvc;
using namespace wvc::protocol;
using namespace wvc::test;

TEST(ServerSession, HandshakeGivesDistinctClientsAndStudyInfo) {
    ServerFixture server(60);
    TestClient a, b;
    const Welcome wa = a.connect(server.port(), server.token());
    const Welcome wb = b.connect(server.port(), server.token());
    EXPECT_NE(wa.clientId, wb.clientId);
    EXPECT_NE(wa.secret, wb.secret);
    EXPECT_EQ(wa.cameraCount, 60u);
    EXPECT_EQ(wa.studyName, "fake");
    EXPECT_EQ(server.clientCount(), 2);
    a.send(simple(CommandKind::Goodbye));
    EXPECT_TRUE(a.rendering.waitClosed(3000));
    EXPECT_TRUE(b.rendering.socket().state() == QAbstractSocket::ConnectedState);
    EXPECT_EQ(server.clientCount(), 1);
    EXPECT_FALSE(server.stats()->wrongThread);
}

TEST(ServerSession, SeriesOfFiveArriveInOrder) {
    ServerFixture server(60);
    TestClient c;
    c.connect(server.port(), server.token(), 0, FrameSizeMode::Auto);
    CommandDone done;
    const std::vector<Frame> first = c.collect(c.send(simple(CommandKind::Refresh)), &done);
    ASSERT_EQ(first.size(), 1u);
    EXPECT_EQ(first[0].cameraIndex, 0);
    EXPECT_EQ(first[0].size, FrameSize::Full); // a still in auto mode
    EXPECT_TRUE(first[0].flags & kFrameStill);
    const std::uint32_t seq = c.send(play());
    const std::vector<Frame> series = c.collect(seq, &done);
    ASSERT_EQ(series.size(), 5u);
    for (int k = 0; k < 5; ++k) {
        SCOPED_TRACE(k);
        EXPECT_EQ(series[k].frameIndex, first[0].frameIndex + 1 + k);
        EXPECT_EQ(series[k].cameraIndex, k + 1);
        EXPECT_EQ(rawRed(series[k]), k + 1); // the image is the rendered state
        EXPECT_EQ(series[k].seriesPos, k + 1);
        EXPECT_EQ(series[k].seriesCount, 5);
        EXPECT_EQ(series[k].commandSeq, seq);
        EXPECT_EQ(series[k].size, FrameSize::Half); // moving in auto mode
        EXPECT_EQ(series[k].width, 240);
        EXPECT_EQ(decodeOverlays(series[k].vector).markers.at(0).x, k + 1);
    }
    EXPECT_TRUE(series[4].flags & kFrameLastOfCommand);
    EXPECT_EQ(done.framesSent, 5u);
    EXPECT_EQ(done.cameraIndex, 5);
    EXPECT_EQ(done.lastFrameIndex, series[4].frameIndex);
    EXPECT_EQ(done.status, CommandStatus::Ok);
}

TEST(ServerSession, PauseRollsBackSoPlayContinuesAfterThePausedFrame) {
    ServerFixture server(60);
    TestClient c;
    c.connect(server.port(), server.token());
    const std::vector<Frame> series = c.collect(c.send(play(5)));
    ASSERT_EQ(series.size(), 5u);
    // The client showed the 3rd frame (camera 3) when the user paused.
    CommandDone done;
    const std::vector<Frame> still = c.collect(c.send(pause(series[2].frameIndex)), &done);
    ASSERT_EQ(still.size(), 1u);
    EXPECT_EQ(still[0].cameraIndex, 3);
    EXPECT_EQ(still[0].size, FrameSize::Full);
    EXPECT_EQ(still[0].stateId, series[2].stateId);
    EXPECT_EQ(done.cameraIndex, 3);
    const std::vector<Frame> next = c.collect(c.send(play(5)));
    ASSERT_EQ(next.size(), 5u);
    for (int k = 0; k < 5; ++k)
        EXPECT_EQ(next[k].cameraIndex, 4 + k);
    // An unknown index is rejected and keeps the last sent frame's state.
    c.collect(c.send(pause(999999)), &done);
    EXPECT_EQ(done.status, CommandStatus::Rejected);
    ASSERT_EQ(c.errors.size(), 1u);
    EXPECT_EQ(c.errors[0].code, ErrorCode::UnknownFrameIndex);
    EXPECT_EQ(done.cameraIndex, 8);
}

TEST(ServerSession, PauseCancelsFramesNotRenderedYet) {
    ServerFixture server(200);
    server.stats()->delayMs = 30;
    TestClient c;
    c.connect(server.port(), server.token());
    const std::uint32_t first = c.send(play(20));
    const std::uint32_t second = c.send(play(20)); // a pipelined request
    std::optional<Message> m = c.rendering.next();
    ASSERT_TRUE(m && std::holds_alternative<Frame>(*m));
    const Frame shown = std::get<Frame>(*m);
    const std::uint32_t p = c.send(pause(shown.frameIndex));
    CommandDone done;
    std::vector<Frame> rest = c.collect(p, &done);
    ASSERT_FALSE(rest.empty());
    EXPECT_EQ(rest.back().commandSeq, p);
    EXPECT_EQ(rest.back().cameraIndex, shown.cameraIndex);
    EXPECT_LT(rest.size(), 39u); // most of the 40 planned frames were never rendered
    (void)first;
    (void)second;
    const std::vector<Frame> next = c.collect(c.send(play(3)));
    ASSERT_EQ(next.size(), 3u);
    EXPECT_EQ(next[0].cameraIndex, shown.cameraIndex + 1);
}

TEST(ServerSession, DragGivesTheFigureSevenIntermediateFrames) {
    ServerFixture server(60);
    TestClient c;
    c.connect(server.port(), server.token());
    const std::vector<PenPosition> pen = {{85, 415}, {110, 280}, {247, 130}, {383, 115}};
    const std::vector<DragPoint> expected =
        intermediatePath({{85, 415}, {110, 280}, {247, 130}, {383, 115}});
    const std::vector<Frame> frames = c.collect(c.send(drag(CommandKind::RotateDrag, pen)));
    ASSERT_EQ(frames.size(), 21u);
    ASSERT_EQ(expected.size(), 21u);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        SCOPED_TRACE(i);
        EXPECT_TRUE(frames[i].flags & kFrameHasPen);
        EXPECT_FLOAT_EQ(frames[i].penX, static_cast<float>(expected[i].x));
        EXPECT_FLOAT_EQ(frames[i].penY, static_cast<float>(expected[i].y));
        EXPECT_EQ(frames[i].size, i + 1 < frames.size() ? FrameSize::Half : FrameSize::Full);
        EXPECT_EQ(frames[i].seriesCount, 21);
        if (i > 0) {
            EXPECT_NE(frames[i].stateId, frames[i - 1].stateId);
        }
    }
    // A drag that goes on (pen still down): no still at its end.
    const std::vector<Frame> more =
        c.collect(c.send(drag(CommandKind::ZoomDrag, {{383, 115}, {383, 147}}, false)));
    ASSERT_EQ(more.size(), 5u); // |dy| = 32 -> N = 5
    EXPECT_EQ(more.back().size, FrameSize::Half);
    // Without intermediate frames (the paper's baseline): one frame per pen event after p0.
    Command plain = drag(CommandKind::RotateDrag, pen);
    plain.intermediate = false;
    const std::vector<Frame> baseline = c.collect(c.send(plain));
    ASSERT_EQ(baseline.size(), 3u);
    EXPECT_FLOAT_EQ(baseline[0].penX, 110);
    EXPECT_FLOAT_EQ(baseline[2].penY, 115);
    EXPECT_EQ(baseline[2].size, FrameSize::Full);
}

TEST(ServerSession, FrameSizeModesAndStills) {
    ServerFixture server(60);
    TestClient c;
    c.connect(server.port(), server.token(), 0, FrameSizeMode::Full);
    std::vector<Frame> f = c.collect(c.send(play(2)));
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f[0].size, FrameSize::Full);
    EXPECT_EQ(f[0].height, 576);
    Command half = simple(CommandKind::FrameSize);
    half.sizeMode = FrameSizeMode::Half;
    EXPECT_TRUE(c.collect(c.send(half)).empty());
    f = c.collect(c.send(simple(CommandKind::Flip)));
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].size, FrameSize::Half); // fixed half even for a still
    EXPECT_TRUE(f[0].flipped);
    Command main = simple(CommandKind::MainView);
    main.mainView = ViewType::Overview;
    f = c.collect(c.send(main));
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].mainView, ViewType::Overview);
    Command step = simple(CommandKind::Step);
    step.cameraIndex = 59;
    CommandDone done;
    f = c.collect(c.send(step), &done);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].cameraIndex, 59);
    EXPECT_TRUE(done.atEnd);
    f = c.collect(c.send(play(5)), &done);
    EXPECT_TRUE(f.empty()); // the end of the centerline
    EXPECT_EQ(done.framesSent, 0u);
    f = c.collect(c.send(play(5, -1)));
    ASSERT_EQ(f.size(), 5u);
    EXPECT_EQ(f[4].cameraIndex, 54);
}

TEST(ServerSession, TwoClientsWithDifferentCodecsAtOnce) {
    ServerFixture server(60);
    TestClient a, b;
    a.connect(server.port(), server.token(), 0);                      // raw
    b.connect(server.port(), server.token(), 2, FrameSizeMode::Full); // png
    const std::uint32_t sa = a.send(play(10));
    const std::uint32_t sb = b.send(play(10));
    const std::vector<Frame> fa = a.collect(sa);
    const std::vector<Frame> fb = b.collect(sb);
    ASSERT_EQ(fa.size(), 10u);
    ASSERT_EQ(fb.size(), 10u);
    auto png = makeCodec(CodecId::Png);
    for (int k = 0; k < 10; ++k) {
        EXPECT_EQ(fa[k].codec, 0);
        EXPECT_EQ(fb[k].codec, 2);
        EXPECT_EQ(fa[k].size, FrameSize::Half);
        EXPECT_EQ(fb[k].size, FrameSize::Full);
        const RgbImage image = png->decode(fb[k].image, fb[k].width, fb[k].height);
        EXPECT_EQ(image.pixels[0], k + 1);
        EXPECT_EQ(image.pixels[1], 255);
    }
    // Switching codec applies to later frames only.
    Command jpeg = simple(CommandKind::Codec);
    jpeg.codec = 3;
    jpeg.quality = 50;
    a.send(jpeg);
    const std::vector<Frame> fj = a.collect(a.send(play(1)));
    ASSERT_EQ(fj.size(), 1u);
    EXPECT_EQ(fj[0].codec, 3);
    EXPECT_EQ(fj[0].quality, 50);
}

TEST(ServerSession, RenderWorkerOwnThreadOrSharedContext) {
    {
        ServerFixture server(60);
        TestClient c;
        c.connect(server.port(), server.token());
        ASSERT_EQ(c.collect(c.send(play(3))).size(), 3u);
        EXPECT_NE(server.stats()->renderThread.load(), server.networkThread());
        EXPECT_FALSE(server.stats()->wrongThread);
    }
    // The workstation's mode: frames are rendered on the given context's thread, between
    // its other events (here the server's own network thread).
    ServerFixture shared(60, ServerFixture::testLimits(), true);
    TestClient a, b;
    a.connect(shared.port(), shared.token());
    b.connect(shared.port(), shared.token());
    const std::uint32_t sa = a.send(play(5));
    const std::uint32_t sb = b.send(play(5));
    EXPECT_EQ(a.collect(sa).size(), 5u);
    EXPECT_EQ(b.collect(sb).size(), 5u);
    EXPECT_EQ(shared.stats()->renderThread.load(), shared.networkThread());
    EXPECT_FALSE(shared.stats()->wrongThread);
}

TEST(ServerSession, RenderWorkerFactoryFailureIsReported) {
    EXPECT_THROW(RenderWorker([]() -> std::unique_ptr<FrameSource> {
                     throw RenderingError("no OpenGL here");
                 }),
                 RenderingError);
    EXPECT_THROW(RenderWorker([] { return std::unique_ptr<FrameSource>(); }), RenderingError);
}

TEST(ServerSession, PlayPassesOverCamerasThatAreNotStops) {
    // Cameras 3..9 lie on a bridge across a collapsed segment, 15..19 cut through the wall
    // at the end: a series goes 1, 2, 10, 11, 12 and the path ends at camera 14.
    std::vector<bool> stops(20, true);
    for (int i = 3; i <= 9; ++i)
        stops[size_t(i)] = false;
    for (int i = 15; i < 20; ++i)
        stops[size_t(i)] = false;
    ServerFixture server(20, ServerFixture::testLimits(), false, stops);
    TestClient c;
    c.connect(server.port(), server.token());
    CommandDone done;
    c.collect(c.send(simple(CommandKind::Refresh)), &done);
    std::vector<Frame> series = c.collect(c.send(play(5)), &done);
    ASSERT_EQ(series.size(), 5u);
    const int expected[] = {1, 2, 10, 11, 12};
    for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(series[size_t(k)].cameraIndex, expected[k]) << k;
        EXPECT_EQ(rawRed(series[size_t(k)]), expected[k]) << "rendered at that camera";
    }
    EXPECT_EQ(done.cameraIndex, 12);
    series = c.collect(c.send(play(5)), &done);
    ASSERT_EQ(series.size(), 2u) << "13 and 14, then no stop is left";
    EXPECT_EQ(series[1].cameraIndex, 14);
    EXPECT_TRUE(series[1].flags & kFrameEndOfPath);
    EXPECT_FALSE(series[0].flags & kFrameEndOfPath);
}
