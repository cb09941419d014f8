#include "RenderTestSupport.h"

#include "wvc/rendering/RgbImagePng.h"
#include "wvc/study/StudyFolder.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <sstream>

namespace fs = std::filesystem;

namespace wvc::test {

namespace {
std::string envOr(const char* name, const std::string& fallback) {
    const char* v = std::getenv(name);
    return (v && *v) ? std::string(v) : fallback;
}
} // namespace

std::string RenderTestSupport::smallStudyDir() {
    const fs::path bin = envOr("WVC_BIN_DIR", ".");
    return (bin.parent_path() / "test-data" / "small-study").string();
}

std::shared_ptr<const Study> RenderTestSupport::smallStudy() {
    static std::once_flag once;
    static std::shared_ptr<const Study> study;
    std::call_once(once, [] {
        if (StudyFolder::exists(smallStudyDir()))
            study = std::make_shared<const Study>(StudyFolder::read(smallStudyDir()));
    });
    return study;
}

std::string RenderTestSupport::scratchDir(const std::string& name) {
    const fs::path root = envOr("WVC_TEST_TMP", fs::temp_directory_path().string());
    const fs::path dir = root / ("render-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir.string();
}

double RenderTestSupport::psnr(const RgbImage& a, const RgbImage& b) {
    if (a.width != b.width || a.height != b.height || a.pixels.empty())
        return 0.0;
    double sum = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        const double d = double(a.pixels[i]) - double(b.pixels[i]);
        sum += d * d;
    }
    const double mse = sum / a.pixels.size();
    return mse <= 0.0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

RgbImage RenderTestSupport::crop(const RgbImage& image, const OverlayClip& rect) {
    RgbImage out(rect.width, rect.height);
    for (int y = 0; y < rect.height; ++y)
        for (int x = 0; x < rect.width * 3; ++x)
            out.row(y)[x] = image.row(rect.y + y)[rect.x * 3 + x];
    return out;
}

RgbImage RenderTestSupport::downsample(const RgbImage& image, int f) {
    RgbImage out(image.width / f, image.height / f);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int c = 0; c < 3; ++c) {
                int sum = 0;
                for (int dy = 0; dy < f; ++dy)
                    for (int dx = 0; dx < f; ++dx)
                        sum += image.row(y * f + dy)[(x * f + dx) * 3 + c];
                out.row(y)[x * 3 + c] = static_cast<std::uint8_t>(sum / (f * f));
            }
    return out;
}

std::string RenderTestSupport::checkBaseline(const std::string& name, const RgbImage& image,
                                             double minPsnr) {
    const fs::path dir = fs::path(envOr("WVC_SOURCE_DIR", ".")) / "tests" / "render" / "baselines";
    const fs::path file = dir / (name + ".png");
    if (envOr("WVC_UPDATE_BASELINES", "") == "1") {
        fs::create_directories(dir);
        RgbImagePng::write(file.string(), image);
        return {};
    }
    const std::string actual = (fs::path(scratchDir("actual-" + name)) / (name + ".png")).string();
    RgbImagePng::write(actual, image);
    if (!fs::exists(file))
        return "no baseline " + file.string() + " (run with WVC_UPDATE_BASELINES=1)";
    const RgbImage expected = RgbImagePng::read(file.string());
    const double p = psnr(expected, image);
    if (p >= minPsnr)
        return {};
    std::ostringstream msg;
    msg << name << ": PSNR " << p << " dB against the baseline, below " << minPsnr
        << " dB; actual image written to " << actual;
    return msg.str();
}

} // namespace wvc::test
