// The server's reusable limits: connection caps per address and in total, and the wrong-token
// throttle, with a clock the test moves.
#include "wvc/server/AuthFailureThrottle.h"
#include "wvc/server/ConnectionAdmission.h"

#include <gtest/gtest.h>

#include <vector>

using namespace wvc;
using namespace std::chrono_literals;

TEST(ConnectionAdmission, CapsPerAddressAndInTotal) {
    ConnectionAdmission admission({5, 3});
    std::vector<ConnectionAdmission::Ticket> held;
    for (int i = 0; i < 3; ++i) {
        auto t = admission.admit("10.0.0.1");
        ASSERT_TRUE(t);
        held.push_back(std::move(*t));
    }
    std::string why;
    EXPECT_FALSE(admission.admit("10.0.0.1", &why));
    EXPECT_EQ(why, "more than 3 connections from 10.0.0.1");
    auto b1 = admission.admit("10.0.0.2");
    auto b2 = admission.admit("10.0.0.2");
    ASSERT_TRUE(b1 && b2);
    EXPECT_FALSE(admission.admit("10.0.0.3", &why)); // 5 in all
    EXPECT_EQ(why, "more than 5 connections");
    EXPECT_EQ(admission.total(), 5);
    EXPECT_EQ(admission.from("10.0.0.1"), 3);
    held.pop_back(); // a connection from .1 goes away
    EXPECT_EQ(admission.total(), 4);
    EXPECT_TRUE(admission.admit("10.0.0.3")); // admitted, and released again at once
    EXPECT_EQ(admission.total(), 4);
    EXPECT_EQ(admission.from("10.0.0.3"), 0);
}

TEST(ConnectionAdmission, TicketsMoveReleaseOnceAndOutliveTheAdmission) {
    std::optional<ConnectionAdmission::Ticket> kept;
    {
        ConnectionAdmission admission({0, 1}); // no total cap
        auto t = admission.admit("::1");
        ASSERT_TRUE(t);
        ConnectionAdmission::Ticket moved = std::move(*t);
        EXPECT_FALSE(t->valid());
        EXPECT_TRUE(moved.valid());
        EXPECT_FALSE(admission.admit("::1"));
        moved.release();
        moved.release();
        EXPECT_EQ(admission.total(), 0);
        kept = admission.admit("::1");
        ASSERT_TRUE(kept);
    }
    kept.reset(); // the counters it points to are still alive
    SUCCEED();
}

TEST(AuthFailureThrottle, FirstFailuresAreFreeThenTheDelayDoublesUpToTheCap) {
    auto now = AuthFailureThrottle::Clock::time_point{} + 1h;
    AuthFailureThrottle throttle({2, 500, 4000, 60000, 100}, [&now] { return now; });
    std::vector<long long> delays;
    std::vector<bool> logged;
    for (int i = 0; i < 8; ++i) {
        const auto v = throttle.recordFailure("10.0.0.9");
        EXPECT_EQ(v.failures, i + 1);
        delays.push_back(v.delay.count());
        logged.push_back(v.log);
        now += 1s;
    }
    EXPECT_EQ(delays, (std::vector<long long>{0, 0, 500, 1000, 2000, 4000, 4000, 4000}));
    EXPECT_EQ(logged, (std::vector<bool>{true, true, false, true, false, false, false, true}));
    // Another address is not slowed by this one.
    EXPECT_EQ(throttle.recordFailure("10.0.0.10").delay.count(), 0);
    // A minute of quiet, and the address starts again.
    now += 61s;
    EXPECT_EQ(throttle.failures("10.0.0.9"), 0);
    EXPECT_EQ(throttle.recordFailure("10.0.0.9").failures, 1);
    // A success ends the run.
    throttle.recordFailure("10.0.0.9");
    throttle.recordFailure("10.0.0.9");
    throttle.recordSuccess("10.0.0.9");
    EXPECT_EQ(throttle.failures("10.0.0.9"), 0);
}

TEST(AuthFailureThrottle, RemembersABoundedNumberOfAddresses) {
    auto now = AuthFailureThrottle::Clock::time_point{} + 1h;
    AuthFailureThrottle throttle({2, 500, 4000, 60000, 64}, [&now] { return now; });
    for (int i = 0; i < 1000; ++i) {
        throttle.recordFailure("10.1." + std::to_string(i / 256) + "." + std::to_string(i % 256));
        now += 1ms;
    }
    EXPECT_LE(throttle.trackedAddresses(), 64u);
    EXPECT_EQ(AuthFailureThrottle::describe("10.0.0.9", {1500ms, 4, true}),
              "wrong access token from 10.0.0.9 (failure 4; answered after 1500 ms)");
}
