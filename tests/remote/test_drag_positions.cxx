// Intermediate pen positions, paper section 5, Eq. 1 and 2, on the paper's Fig. 7 example.
#include "wvc/protocol/DragPositions.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace wvc::protocol;

TEST(DragPositions, CountFollowsEquationOne) {
    EXPECT_EQ(intermediateCount(0, 0), 1);
    EXPECT_EQ(intermediateCount(1, -1), 1);
    EXPECT_EQ(intermediateCount(2, 0), 1);  // log2(2) = 1
    EXPECT_EQ(intermediateCount(0, -3), 1); // floor(log2(3)) = 1
    EXPECT_EQ(intermediateCount(4, 1), 2);
    EXPECT_EQ(intermediateCount(-7, 2), 2);
    EXPECT_EQ(intermediateCount(8, 0), 3);
    EXPECT_EQ(intermediateCount(25, -135), 7); // floor(log2(135)) = 7 (2^7 = 128)
    EXPECT_EQ(intermediateCount(255, 0), 7);
    EXPECT_EQ(intermediateCount(256, 0), 8);
}

TEST(DragPositions, PaperFigureSevenExample) {
    // The four pen events of Fig. 7.
    const std::vector<DragPoint> pen = {{85, 415}, {110, 280}, {247, 130}, {383, 115}};
    // Expected from Eq. 1 and 2 by hand:
    // (85,415)->(110,280): dx=25,  dy=-135, max 135 -> N = floor(log2 135) = 7
    // (110,280)->(247,130): dx=137, dy=-150, max 150 -> N = floor(log2 150) = 7
    // (247,130)->(383,115): dx=136, dy=-15,  max 136 -> N = floor(log2 136) = 7
    struct Segment {
        double xs, ys, dx, dy;
        int n;
    };
    const Segment segments[] = {
        {85, 415, 25, -135, 7}, {110, 280, 137, -150, 7}, {247, 130, 136, -15, 7}};
    std::vector<DragPoint> expected;
    for (const Segment& s : segments)
        for (int i = 1; i <= s.n; ++i)
            expected.push_back({s.xs + s.dx * i / s.n, s.ys + s.dy * i / s.n});
    const std::vector<DragPoint> got = intermediatePath(pen);
    ASSERT_EQ(got.size(), 21u);
    for (std::size_t i = 0; i < got.size(); ++i) {
        SCOPED_TRACE(i);
        EXPECT_NEAR(got[i].x, expected[i].x, 1e-9);
        EXPECT_NEAR(got[i].y, expected[i].y, 1e-9);
    }
    // Spot values written out: the first circle and the squares.
    EXPECT_NEAR(got[0].x, 85 + 25.0 / 7, 1e-9);   // 88.5714...
    EXPECT_NEAR(got[0].y, 415 - 135.0 / 7, 1e-9); // 395.7142...
    EXPECT_DOUBLE_EQ(got[6].x, 110);
    EXPECT_DOUBLE_EQ(got[6].y, 280);
    EXPECT_DOUBLE_EQ(got[13].x, 247);
    EXPECT_DOUBLE_EQ(got[13].y, 130);
    EXPECT_DOUBLE_EQ(got[20].x, 383);
    EXPECT_DOUBLE_EQ(got[20].y, 115);
    EXPECT_NEAR(got[7].x, 110 + 137.0 / 7, 1e-9); // 129.5714...
    EXPECT_NEAR(got[14].y, 130 - 15.0 / 7, 1e-9); // 127.8571...
}

TEST(DragPositions, EvenlySpacedEndingAtTheEnd) {
    const auto points = intermediatePositions({10, 10}, {42, 10}); // dx 32 -> N 5
    ASSERT_EQ(points.size(), 5u);
    for (std::size_t i = 0; i < points.size(); ++i)
        EXPECT_DOUBLE_EQ(points[i].x, 10 + 32.0 * (i + 1) / 5);
    EXPECT_TRUE(intermediatePath({{1, 1}}).empty());
}
