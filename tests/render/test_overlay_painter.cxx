// The overlay rasterizer of `wvc-render --overlay`: strokes and markers land where the
// vectors say, antialiased, and never outside their clip.
#include "wvc/rendering/OverlayPainter.h"

#include <gtest/gtest.h>

using namespace wvc;

namespace {
RgbImage grey(int w, int h) {
    RgbImage img(w, h);
    std::fill(img.pixels.begin(), img.pixels.end(), 100);
    return img;
}
const std::uint8_t* px(const RgbImage& img, int x, int y) {
    return img.row(y) + x * 3;
}
} // namespace

TEST(OverlayPainter, PolylineCoversItsPathWithSoftEdges) {
    RgbImage img = grey(40, 20);
    OverlayList list;
    OverlayPolyline line;
    line.color = {255, 0, 0, 255};
    line.width = 2.0f;
    line.clip = {0, 0, 40, 20};
    line.points = {{5.0f, 10.5f}, {35.0f, 10.5f}}; // along the centres of row 10
    list.polylines.push_back(line);
    OverlayPainter::paint(img, list);
    EXPECT_EQ(px(img, 20, 10)[0], 255);
    EXPECT_EQ(px(img, 20, 10)[1], 0);
    EXPECT_EQ(px(img, 20, 5)[0], 100); // far away: untouched
    EXPECT_EQ(px(img, 2, 10)[0], 100); // beyond the end (and its round cap)
    // Rows 9 and 11 are one pixel off the axis of a 2 px stroke: half covered.
    const std::uint8_t edge = px(img, 20, 11)[0];
    EXPECT_EQ(edge, px(img, 20, 9)[0]);
    EXPECT_GT(edge, 100);
    EXPECT_LT(edge, 255);
}

TEST(OverlayPainter, ItemsStayInsideTheirClip) {
    RgbImage img = grey(40, 40);
    OverlayMarker m;
    m.shape = OverlayMarker::Shape::Cross;
    m.color = {0, 255, 0, 255};
    m.clip = {0, 0, 20, 20};
    m.x = 18.0f, m.y = 10.0f, m.size = 8.0f;
    OverlayPainter::paint(img, m);
    EXPECT_EQ(px(img, 12, 9)[1], 255); // the horizontal bar, inside the clip
    for (int y = 0; y < 40; ++y)
        for (int x = 20; x < 40; ++x)
            ASSERT_EQ(px(img, x, y)[1], 100) << x << "," << y;
}

TEST(OverlayPainter, DotAndCircleMarkers) {
    RgbImage img = grey(40, 40);
    OverlayMarker dot;
    dot.shape = OverlayMarker::Shape::Dot;
    dot.color = {0, 0, 255, 128}; // half transparent
    dot.x = 10.0f, dot.y = 10.0f, dot.size = 4.0f;
    OverlayPainter::paint(img, dot);
    EXPECT_NEAR(px(img, 9, 9)[2], 100 + (255 - 100) * 128 / 255.0, 1.0);
    EXPECT_EQ(px(img, 20, 20)[2], 100);
    OverlayMarker ring;
    ring.shape = OverlayMarker::Shape::Circle;
    ring.color = {255, 255, 255, 255};
    ring.x = 30.0f, ring.y = 30.0f, ring.size = 6.0f;
    OverlayPainter::paint(img, ring);
    EXPECT_EQ(px(img, 29, 29)[0], 100); // the centre of a ring stays clear
    EXPECT_GT(px(img, 36, 29)[0], 200); // on the ring (x centre 36.5, radius 6)
}
