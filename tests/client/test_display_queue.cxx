/// @file test_display_queue.cxx
/// @brief DisplayQueue: frames pushed in a burst are shown one by one, in order, at the set
/// pace; dropPending discards what was not shown.

#include "wvc/client/DisplayQueue.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <gtest/gtest.h>

namespace wvc {
namespace {

DecodedFramePtr frameWithIndex(std::uint32_t index) {
    auto f = std::make_shared<DecodedFrame>();
    f->info.frameIndex = index;
    return f;
}

void spin(int ms) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
}

TEST(DisplayQueue, BurstIsShownInOrderAtTheSetPace) {
    DisplayQueue queue;
    queue.setIntervalMs(40);
    std::vector<std::uint32_t> order;
    std::vector<qint64> times;
    QElapsedTimer clock;
    clock.start();
    QObject::connect(&queue, &DisplayQueue::frameShown, [&](DecodedFramePtr f) {
        order.push_back(f->info.frameIndex);
        times.push_back(clock.elapsed());
    });
    for (std::uint32_t i = 1; i <= 4; ++i)
        queue.push(frameWithIndex(i));
    spin(400);
    ASSERT_EQ(order, (std::vector<std::uint32_t>{1, 2, 3, 4}));
    for (size_t i = 1; i < times.size(); ++i)
        EXPECT_GE(times[i] - times[i - 1], 36) << "frame " << i; // QTimer may be 5% early
    EXPECT_EQ(queue.pending(), 0);
    EXPECT_EQ(queue.current()->info.frameIndex, 4u);
}

TEST(DisplayQueue, DropPendingKeepsTheFrameOnScreen) {
    DisplayQueue queue;
    queue.setIntervalMs(1000);
    int shown = 0;
    QObject::connect(&queue, &DisplayQueue::frameShown, [&](DecodedFramePtr) { ++shown; });
    for (std::uint32_t i = 1; i <= 5; ++i)
        queue.push(frameWithIndex(i));
    spin(50);
    EXPECT_EQ(shown, 1);
    EXPECT_EQ(queue.dropPending(), 4);
    spin(50);
    EXPECT_EQ(shown, 1);
    EXPECT_EQ(queue.current()->info.frameIndex, 1u);
}

} // namespace
} // namespace wvc
