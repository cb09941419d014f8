/// @file test_jpeg_djpeg.cxx
/// @brief JPEG payloads are standard files: an independent decoder (libjpeg-turbo's `djpeg`)
/// reads them and agrees with our decoder.

#include "TestFrames.h"

#include "wvc/codecs/ImageCodec.h"
#include "wvc/codecs/ImageQuality.h"
#include "wvc/codecs/SyntheticFrame.h"
#include "wvc/core/AtomicFile.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace wvc {
namespace {

bool djpegOnPath() {
    return std::system("command -v djpeg > /dev/null 2>&1") == 0;
}

/// Reads a binary PPM (P6, maxval 255) as written by djpeg.
RgbImage readPpm(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string magic;
    int w = 0, h = 0, maxval = 0;
    in >> magic >> w >> h >> maxval;
    in.get();
    if (!in || magic != "P6" || maxval != 255 || w <= 0 || h <= 0 || w > 8192 || h > 8192)
        return RgbImage();
    RgbImage image(w, h);
    in.read(reinterpret_cast<char*>(image.pixels.data()),
            static_cast<std::streamsize>(image.pixels.size()));
    return in ? image : RgbImage();
}

TEST(JpegInterop, DjpegDecodesOurPayloads) {
    if (!djpegOnPath())
        GTEST_SKIP() << "djpeg (libjpeg-turbo-progs) is not on PATH";
    const std::string dir = test::scratchFolder("djpeg");
    for (JpegSubsampling s :
         {JpegSubsampling::S420, JpegSubsampling::S422, JpegSubsampling::S444}) {
        CodecParams params;
        params.subsampling = s;
        const RgbImage image = makeSyntheticFrame(240, 288, 21);
        auto codec = makeCodec(CodecId::Jpeg, params);
        const auto payload = codec->encode(image);
        const std::string jpg = dir + "/frame-" + subsamplingName(s) + ".jpg";
        const std::string ppm = dir + "/frame-" + subsamplingName(s) + ".ppm";
        writeFileAtomically(jpg, payload);
        const std::string cmd = "djpeg -ppm -outfile '" + ppm + "' '" + jpg + "'";
        ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
        const RgbImage theirs = readPpm(ppm);
        ASSERT_EQ(theirs.width, 240);
        ASSERT_EQ(theirs.height, 288);
        const RgbImage ours = codec->decode(payload, 240, 288);
        // Same standard, same IDCT family: the two decodes agree far beyond the codec loss.
        EXPECT_GE(psnr(ours, theirs), 45.0) << subsamplingName(s);
        EXPECT_GE(psnr(image, theirs), 35.0) << subsamplingName(s);
    }
}

} // namespace
} // namespace wvc
