#include "RenderOptions.h"

#include "wvc/cli/CommandLine.h"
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
           "[--no-skip] [--mapper wvc|vtk] [--direction forward|backward] "
           "[--wall-smoothing off|low|standard|high]";
}

RenderOptions RenderOptions::parse(const std::vector<std::string>& args) {
    RenderOptions o;
    std::string view, frames, size, mainView, mapper, direction;
    CLI::App app("wvc-render");
    cli::configure(app);
    app.add_option("--view", view);
    app.add_option("--frames", frames);
    app.add_option("--size", size);
    app.add_option("-o,--output", o.outDir);
    app.add_option("--main-view", mainView);
    app.add_flag("--overlay", o.overlay);
    app.add_flag("!--no-skip", o.skipping);
    app.add_option("--mapper", mapper);
    app.add_option("--direction", direction);
    std::string smoothing;
    app.add_option("--wall-smoothing", smoothing);
    app.add_option("study", o.studyDir);
    cli::Wording wording;
    wording.usage = usage();
    if (!cli::parse(app, args, wording)) {
        o.help = true;
        return o;
    }
    const bool haveView = app.count("--view") > 0;
    if (haveView) {
        o.composed = view == "composed";
        if (!o.composed)
            o.view = parseView(view, "--view");
    }
    if (app.count("--frames"))
        parseFrames(frames, o);
    if (app.count("--size"))
        parseSize(size, o);
    if (app.count("--main-view"))
        o.mainView = parseView(mainView, "--main-view");
    if (app.count("--mapper")) {
        if (mapper != "wvc" && mapper != "vtk")
            throw InputError("--mapper must be wvc or vtk, got '" + mapper + "'");
        o.vtkMapper = mapper == "vtk";
    }
    if (app.count("--wall-smoothing")) {
        const auto preset = parseWallSmoothingPreset(smoothing);
        if (!preset)
            throw InputError("--wall-smoothing must be off, low, standard or high, got '" +
                             smoothing + "'");
        o.wallSmoothing = *preset;
    }
    if (app.count("--direction")) {
        if (direction != "forward" && direction != "backward")
            throw InputError("--direction must be forward or backward, got '" + direction + "'");
        o.direction = direction == "forward" ? 1 : -1;
    }
    checkComplete(o, haveView, app.count("--size") > 0, app.count("--frames") > 0);
    return o;
}

} // namespace wvc
