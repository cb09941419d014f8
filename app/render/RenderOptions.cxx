#include "RenderOptions.h"

#include "wvc/core/Error.h"

#include <cstdlib>
#include <regex>

namespace wvc {

namespace {
int parseInt(const std::string& s, const std::string& what) {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
        throw InputError(what + " must be a non-negative integer, got '" + s + "'");
    return std::atoi(s.c_str());
}

void parseSize(const std::string& s, RenderOptions& o) {
    if (s == "full" || s == "half") {
        o.width = s == "full" ? 480 : 240;
        o.height = s == "full" ? 576 : 288;
        return;
    }
    static const std::regex re("([0-9]{1,5})x([0-9]{1,5})");
    std::smatch m;
    if (!std::regex_match(s, m, re))
        throw InputError("--size must be WxH (e.g. 480x480), got '" + s + "'");
    o.width = parseInt(m[1], "--size width");
    o.height = parseInt(m[2], "--size height");
    if (o.width < 1 || o.height < 1 || o.width > 4096 || o.height > 4096)
        throw InputError("--size must be between 1x1 and 4096x4096, got '" + s + "'");
}

void parseFrames(const std::string& s, RenderOptions& o) {
    const auto colon = s.find(':');
    if (colon == std::string::npos)
        throw InputError("--frames must be A:B (camera positions A to B-1), got '" + s + "'");
    o.firstFrame = parseInt(s.substr(0, colon), "--frames start");
    o.endFrame = parseInt(s.substr(colon + 1), "--frames end");
    if (o.endFrame <= o.firstFrame)
        throw InputError("--frames A:B needs A < B, got '" + s + "'");
}

ViewType parseView(const std::string& s, const std::string& option) {
    const auto v = parseViewType(s);
    if (!v)
        throw InputError(option + " must be endoscopic, cross, axial, coronal, sagittal or " +
                         "overview, got '" + s + "'");
    return *v;
}

void checkComplete(RenderOptions& o, bool haveView, bool haveSize, bool haveFrames) {
    if (o.studyDir.empty())
        throw InputError("missing the STUDY folder argument");
    if (!haveView)
        throw InputError("missing --view");
    if (!haveFrames)
        throw InputError("missing --frames A:B");
    if (o.outDir.empty())
        throw InputError("missing -o OUT_DIR");
    if (o.composed) {
        if (!haveSize)
            o.width = 480, o.height = 576;
        if (!((o.width == 480 && o.height == 576) || (o.width == 240 && o.height == 288)))
            throw InputError("--size of a composed frame must be 480x576 or 240x288");
        o.frameSize = o.width == 480 ? FrameSize::Full : FrameSize::Half;
    } else if (!haveSize) {
        throw InputError("missing --size WxH");
    }
}
} // namespace

const char* RenderOptions::usage() {
    return "usage: wvc-render STUDY --view endoscopic|cross|axial|coronal|sagittal|overview|"
           "composed --frames A:B --size WxH -o OUT_DIR [--main-view V] [--overlay] "
           "[--no-skip] [--mapper wvc|vtk] [--direction forward|backward]";
}

RenderOptions RenderOptions::parse(const std::vector<std::string>& args) {
    RenderOptions o;
    bool haveView = false, haveSize = false, haveFrames = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size())
                throw InputError(a + " needs a value");
            return args[++i];
        };
        if (a == "--view") {
            const std::string& v = value();
            o.composed = v == "composed";
            if (!o.composed)
                o.view = parseView(v, "--view");
            haveView = true;
        } else if (a == "--frames") {
            parseFrames(value(), o), haveFrames = true;
        } else if (a == "--size") {
            parseSize(value(), o), haveSize = true;
        } else if (a == "-o" || a == "--output") {
            o.outDir = value();
        } else if (a == "--main-view") {
            o.mainView = parseView(value(), "--main-view");
        } else if (a == "--overlay") {
            o.overlay = true;
        } else if (a == "--no-skip") {
            o.skipping = false;
        } else if (a == "--mapper") {
            const std::string& m = value();
            if (m != "wvc" && m != "vtk")
                throw InputError("--mapper must be wvc or vtk, got '" + m + "'");
            o.vtkMapper = m == "vtk";
        } else if (a == "--direction") {
            const std::string& d = value();
            if (d != "forward" && d != "backward")
                throw InputError("--direction must be forward or backward, got '" + d + "'");
            o.direction = d == "forward" ? 1 : -1;
        } else if (!a.empty() && a[0] == '-') {
            throw InputError("unknown option '" + a + "'");
        } else if (o.studyDir.empty()) {
            o.studyDir = a;
        } else {
            throw InputError("unexpected argument '" + a + "'");
        }
    }
    checkComplete(o, haveView, haveSize, haveFrames);
    return o;
}

} // namespace wvc
