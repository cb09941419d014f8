/// @file TestFrames.cxx
#include "TestFrames.h"

#include "wvc/codecs/PngFile.h"
#include "wvc/codecs/SyntheticFrame.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace wvc::test {
namespace fs = std::filesystem;

const std::vector<NamedFrame>& realRenderedFrames() {
    static const std::vector<NamedFrame> frames = [] {
        std::vector<NamedFrame> out;
        const char* source = std::getenv("WVC_SOURCE_DIR");
        if (!source)
            return out;
        const fs::path dir = fs::path(source) / "tests" / "data" / "frames";
        if (!fs::is_directory(dir))
            return out;
        std::vector<fs::path> paths;
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().extension() == ".png")
                paths.push_back(e.path());
        std::sort(paths.begin(), paths.end());
        for (const auto& p : paths)
            out.push_back({p.filename().string(), readPngFile(p.string())});
        return out;
    }();
    return frames;
}

const std::vector<NamedFrame>& codecTestFrames() {
    static const std::vector<NamedFrame> frames = [] {
        std::vector<NamedFrame> out;
        for (unsigned seed : {1u, 2u}) {
            out.push_back(
                {"synthetic-480x576-" + std::to_string(seed), makeSyntheticFrame(480, 576, seed)});
            out.push_back(
                {"synthetic-240x288-" + std::to_string(seed), makeSyntheticFrame(240, 288, seed)});
        }
        for (const auto& f : realRenderedFrames())
            out.push_back(f);
        return out;
    }();
    return frames;
}

std::string scratchFolder(const std::string& name) {
    const char* base = std::getenv("WVC_TEST_TMP");
    const fs::path dir =
        fs::path(base ? base : "/tmp") / ("codecs-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir.string();
}

} // namespace wvc::test
