// The server's part of the reading extension (docs/PROTOCOL.md), through the real protocol
// on 127.0.0.1 with a FrameSource double whose reading is counted frames: ReadingStatus only
// to clients that ask, after every frame that changed it; NextMissed shows the next region
// as a still and is rejected when none is left.
#include "ServerTestSupport.h"

#include <gtest/gtest.h>

using namespace wvc;
using namespace wvc::protocol;
using namespace wvc::test;

TEST(ServerReading, OnlyClientsThatAskGetTheReadingAfterEachFrame) {
    ServerFixture server(60);
    server.stats()->reading = true;
    TestClient old, asking;
    old.connect(server.port(), server.token());
    asking.connect(server.port(), server.token(), 0, FrameSizeMode::Auto, {}, kFeatureReading);
    EXPECT_EQ(old.collect(old.send(simple(CommandKind::Refresh))).size(), 1u);
    EXPECT_EQ(old.collect(old.send(play(5))).size(), 5u);
    EXPECT_TRUE(old.readings.empty()); // a client of the first protocol gets nothing new

    const std::vector<Frame> still = asking.collect(asking.send(simple(CommandKind::Refresh)));
    ASSERT_EQ(still.size(), 1u);
    const std::vector<Frame> series = asking.collect(asking.send(play(5)));
    ASSERT_EQ(series.size(), 5u);
    // Every frame renders one more, so the fake reading changes after each: one status each.
    ASSERT_EQ(asking.readings.size(), 6u);
    EXPECT_EQ(asking.readings[0].first, still[0].frameIndex);
    float last = -1.0f;
    for (std::size_t i = 1; i < asking.readings.size(); ++i) {
        SCOPED_TRACE(i);
        EXPECT_EQ(asking.readings[i].first, series[i - 1].frameIndex); // right after its frame
        const ReadingStatus& r = asking.readings[i].second;
        EXPECT_GT(r.seen, last);
        EXPECT_FLOAT_EQ(r.forward, 0.5f * r.seen);
        last = r.seen;
    }
    EXPECT_NEAR(last, server.stats()->renders.load() / 100.0f, 1e-6);
}

TEST(ServerReading, WithoutAReadingThereIsNoStatusAndNoMissedRegion) {
    ServerFixture server(60);
    TestClient asking;
    asking.connect(server.port(), server.token(), 0, FrameSizeMode::Auto, {}, kFeatureReading);
    EXPECT_EQ(asking.collect(asking.send(play(3))).size(), 3u);
    EXPECT_TRUE(asking.readings.empty());
    CommandDone done;
    EXPECT_TRUE(asking.collect(asking.send(simple(CommandKind::NextMissed)), &done).empty());
    EXPECT_EQ(done.status, CommandStatus::Rejected);
    EXPECT_EQ(done.cameraIndex, 3); // nothing moved
}

TEST(ServerReading, NextMissedShowsEachRegionAsAStillThenIsRejected) {
    ServerFixture server(60);
    server.stats()->reading = true;
    server.stats()->missedLeft = 2;
    server.stats()->missedCamera = 42;
    TestClient c;
    c.connect(server.port(), server.token(), 0, FrameSizeMode::Auto, {}, kFeatureReading);
    c.collect(c.send(simple(CommandKind::Refresh)));
    for (int region = 0; region < 2; ++region) {
        SCOPED_TRACE(region);
        CommandDone done;
        const std::uint32_t seq = c.send(simple(CommandKind::NextMissed));
        const std::vector<Frame> frames = c.collect(seq, &done);
        ASSERT_EQ(frames.size(), 1u);
        EXPECT_EQ(frames[0].cameraIndex, 42);
        EXPECT_EQ(rawRed(frames[0]), 42); // the image is of the aimed state
        EXPECT_TRUE(frames[0].flags & kFrameStill);
        EXPECT_EQ(frames[0].size, FrameSize::Full); // a still in auto mode
        EXPECT_EQ(frames[0].commandSeq, seq);
        EXPECT_EQ(done.status, CommandStatus::Ok);
        EXPECT_EQ(done.kind, CommandKind::NextMissed);
        EXPECT_EQ(done.cameraIndex, 42);
    }
    CommandDone done;
    EXPECT_TRUE(c.collect(c.send(simple(CommandKind::NextMissed)), &done).empty());
    EXPECT_EQ(done.status, CommandStatus::Rejected);
    EXPECT_EQ(server.stats()->missedAsked.load(), 3);
    // The fly-through goes on from the region's camera.
    const std::vector<Frame> series = c.collect(c.send(play(3)));
    ASSERT_EQ(series.size(), 3u);
    EXPECT_EQ(series[0].cameraIndex, 43);
}
