/// @file test_overlay_codec.cxx
/// @brief The vector payload: exact round trip on the 1/8 pixel grid, bounded error off it,
/// and hostile payloads refused with ProtocolError.

#include "wvc/codecs/OverlayCodec.h"
#include "wvc/codecs/Zlib.h"
#include "wvc/core/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace wvc {
namespace {

OverlayList sampleOverlays(std::mt19937& rng, bool onGrid) {
    std::uniform_real_distribution<float> coord(-200.0f, 700.0f);
    auto value = [&](float v) { return onGrid ? std::round(v * 8.0f) / 8.0f : v; };
    OverlayList list;
    for (int i = 0; i < 3; ++i) {
        OverlayPolyline line;
        line.color = {static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()),
                      static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng())};
        line.width = value(1.0f + i * 0.7f);
        line.clip = {i * 96, 480, 96, -96 + 192 * i};
        for (int k = 0; k < 50 * (i + 1); ++k)
            line.points.push_back({value(coord(rng)), value(coord(rng))});
        list.polylines.push_back(line);
    }
    for (int i = 0; i < 3; ++i) {
        OverlayMarker m;
        m.shape = static_cast<OverlayMarker::Shape>(i);
        m.color = {10, 20, static_cast<std::uint8_t>(30 * i), 255};
        m.clip = {96 * (i + 1), 480, 96, 96};
        m.x = value(coord(rng));
        m.y = value(coord(rng));
        m.size = value(6.3f);
        list.markers.push_back(m);
    }
    return list;
}

TEST(OverlayCodec, RoundTripIsExactOnTheEighthPixelGrid) {
    std::mt19937 rng(7);
    const OverlayList list = sampleOverlays(rng, true);
    EXPECT_TRUE(decodeOverlays(encodeOverlays(list)) == list);
    EXPECT_TRUE(decodeOverlays(encodeOverlays(OverlayList())) == OverlayList());
}

TEST(OverlayCodec, OffGridValuesMoveAtMostASixteenthPixel) {
    std::mt19937 rng(8);
    const OverlayList list = sampleOverlays(rng, false);
    const OverlayList back = decodeOverlays(encodeOverlays(list));
    ASSERT_EQ(back.polylines.size(), list.polylines.size());
    for (size_t i = 0; i < list.polylines.size(); ++i) {
        const auto &a = list.polylines[i], &b = back.polylines[i];
        EXPECT_TRUE(a.color == b.color && a.clip == b.clip);
        EXPECT_NEAR(a.width, b.width, 1.0f / 16);
        ASSERT_EQ(a.points.size(), b.points.size());
        for (size_t k = 0; k < a.points.size(); ++k) {
            EXPECT_NEAR(a.points[k][0], b.points[k][0], 1.0f / 16 + 1e-4f);
            EXPECT_NEAR(a.points[k][1], b.points[k][1], 1.0f / 16 + 1e-4f);
        }
    }
    ASSERT_EQ(back.markers.size(), list.markers.size());
    for (size_t i = 0; i < list.markers.size(); ++i) {
        EXPECT_EQ(back.markers[i].shape, list.markers[i].shape);
        EXPECT_NEAR(back.markers[i].x, list.markers[i].x, 1.0f / 16 + 1e-4f);
        EXPECT_NEAR(back.markers[i].size, list.markers[i].size, 1.0f / 16);
    }
}

TEST(OverlayCodec, PayloadIsCompact) {
    // A centerline of 300 smooth points: delta coding + zlib keep it well under 2 bytes/point
    // per coordinate pair... allow 3 to stay robust across zlib versions.
    OverlayList list;
    OverlayPolyline line;
    for (int k = 0; k < 300; ++k)
        line.points.push_back({240.0f + 100.0f * std::cos(k * 0.02f), 200.0f + k * 0.5f});
    list.polylines.push_back(line);
    EXPECT_LT(encodeOverlays(list).size(), 300u * 3);
}

TEST(OverlayCodec, OutOfRangeValuesAreClampedAndNonFiniteRefused) {
    OverlayList list;
    OverlayPolyline line;
    line.width = -3.0f;
    line.points = {{1e9f, -1e9f}, {0.0f, 0.0f}};
    list.polylines.push_back(line);
    const OverlayList back = decodeOverlays(encodeOverlays(list));
    EXPECT_EQ(back.polylines[0].width, 0.0f);
    EXPECT_EQ(back.polylines[0].points[0][0], kOverlayMaxCoordinate);
    EXPECT_EQ(back.polylines[0].points[0][1], -kOverlayMaxCoordinate);
    list.polylines[0].points[1][0] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_THROW(encodeOverlays(list), InputError);
    OverlayList marker;
    marker.markers.push_back(OverlayMarker{});
    marker.markers[0].size = std::numeric_limits<float>::infinity();
    EXPECT_THROW(encodeOverlays(marker), InputError);
}

/// A hand-made body, compressed as the payload would be.
std::vector<std::uint8_t> payloadOf(const std::vector<std::uint8_t>& body) {
    return zlibCompress(body.data(), body.size(), 1);
}

void appendVarint(std::vector<std::uint8_t>& out, std::uint64_t v) {
    while (v >= 0x80) {
        out.push_back(static_cast<std::uint8_t>(v | 0x80));
        v >>= 7;
    }
    out.push_back(static_cast<std::uint8_t>(v));
}

TEST(OverlayCodec, HostileBodiesThrow) {
    EXPECT_NO_THROW(decodeOverlays(payloadOf({1, 0, 0})));
    EXPECT_THROW(decodeOverlays(payloadOf({})), ProtocolError);
    EXPECT_THROW(decodeOverlays(payloadOf({2, 0, 0})), ProtocolError);    // version
    EXPECT_THROW(decodeOverlays(payloadOf({1, 0, 0, 0})), ProtocolError); // trailing
    EXPECT_THROW(decodeOverlays(payloadOf({1, 0})), ProtocolError);       // truncated
    std::vector<std::uint8_t> manyLines{1};
    appendVarint(manyLines, kOverlayMaxItems + 1);
    EXPECT_THROW(decodeOverlays(payloadOf(manyLines)), ProtocolError);
    std::vector<std::uint8_t> hugeCount{1};
    appendVarint(hugeCount, std::numeric_limits<std::uint64_t>::max());
    EXPECT_THROW(decodeOverlays(payloadOf(hugeCount)), ProtocolError);
    // One polyline claiming a billion points in a tiny body.
    std::vector<std::uint8_t> manyPoints{1, 1, 255, 255, 255, 255, 8, 0, 0, 0, 0};
    appendVarint(manyPoints, 1000000000);
    EXPECT_THROW(decodeOverlays(payloadOf(manyPoints)), ProtocolError);
    // A marker with an unknown shape.
    std::vector<std::uint8_t> badShape{1, 0, 1, 9, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    EXPECT_THROW(decodeOverlays(payloadOf(badShape)), ProtocolError);
    // An over-long varint.
    std::vector<std::uint8_t> longVarint{1};
    longVarint.insert(longVarint.end(), 11, 0x80);
    EXPECT_THROW(decodeOverlays(payloadOf(longVarint)), ProtocolError);
}

TEST(OverlayCodec, HostilePayloadsThrow) {
    EXPECT_THROW(decodeOverlays(nullptr, 0), ProtocolError);
    std::mt19937 rng(3);
    for (size_t n : {size_t(1), size_t(5), size_t(100), size_t(10000)}) {
        std::vector<std::uint8_t> bytes(n);
        for (auto& b : bytes)
            b = static_cast<std::uint8_t>(rng());
        EXPECT_THROW(decodeOverlays(bytes), ProtocolError) << n;
    }
    const std::vector<std::uint8_t> zeros(kOverlayMaxBodyBytes + 1, 0);
    EXPECT_THROW(decodeOverlays(payloadOf(zeros)), ProtocolError); // zlib bomb
    std::mt19937 rng2(4);
    const auto good = encodeOverlays(sampleOverlays(rng2, true));
    for (size_t cut = 1; cut < good.size(); cut += good.size() / 7 + 1)
        EXPECT_THROW(decodeOverlays(good.data(), cut), ProtocolError) << cut;
    for (int trial = 0; trial < 50; ++trial) {
        auto bytes = good;
        bytes[rng() % bytes.size()] ^= static_cast<std::uint8_t>(1 + rng() % 255);
        try {
            decodeOverlays(bytes);
        } catch (const ProtocolError&) {
        }
    }
}

TEST(OverlayCodec, PointLimitIsEnforcedOnBothSides) {
    OverlayList list;
    OverlayPolyline line;
    line.points.assign(kOverlayMaxPoints + 1, {1.0f, 1.0f});
    list.polylines.push_back(line);
    EXPECT_THROW(encodeOverlays(list), InputError);
    list.polylines[0].points.resize(kOverlayMaxPoints);
    EXPECT_EQ(decodeOverlays(encodeOverlays(list)).polylines[0].points.size(), kOverlayMaxPoints);
}

} // namespace
} // namespace wvc
