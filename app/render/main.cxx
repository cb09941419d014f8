// wvc-render: writes OUT_DIR/frame_%05d.png (index = camera position) for camera positions
// A to B-1 of a prepared study: one view at WxH, or the composed frame (480x576 or 240x288).
// The endoscopic frames it renders count towards the study's reading (reading.json), as on
// the workstation.
#include "RenderOptions.h"

#include "wvc/core/Error.h"
#include "wvc/reading/StudyReading.h"
#include "wvc/rendering/OverlayPainter.h"
#include "wvc/rendering/RgbImagePng.h"
#include "wvc/rendering/StudyFrameSource.h"
#include "wvc/study/StudyFolder.h"

#include <vtkLogger.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace {

std::string framePath(const std::string& dir, int index) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%05d.png", index);
    return (std::filesystem::path(dir) / name).string();
}

void run(const wvc::RenderOptions& o) {
    const wvc::Study study = wvc::StudyFolder::read(o.studyDir);
    const int count = static_cast<int>(study.path.size());
    if (o.endFrame > count)
        throw wvc::InputError("--frames " + std::to_string(o.firstFrame) + ":" +
                              std::to_string(o.endFrame) + " runs past the study's " +
                              std::to_string(count) + " camera positions");
    std::error_code ec;
    std::filesystem::create_directories(o.outDir, ec);
    if (!std::filesystem::is_directory(o.outDir))
        throw wvc::IoError("cannot create the output folder " + o.outDir);
    wvc::StudyFrameSource source(study,
                                 o.vtkMapper ? wvc::StudyFrameSource::MapperKind::VtkStock
                                             : wvc::StudyFrameSource::MapperKind::Wvc,
                                 o.wallSmoothing);
    source.setSkipping(o.skipping);
    wvc::StudyReading reading(study, o.studyDir);
    source.setReading(&reading);
    wvc::NavigationState state;
    state.direction = static_cast<std::int8_t>(o.direction);
    for (int i = o.firstFrame; i < o.endFrame; ++i) {
        state.cameraIndex = i;
        wvc::ComposedFrame frame = o.composed ? source.render(state, o.frameSize, o.mainView)
                                              : source.renderView(state, o.view, o.width, o.height);
        if (o.overlay)
            wvc::OverlayPainter::paint(frame.image, frame.overlays);
        wvc::RgbImagePng::write(framePath(o.outDir, i), frame.image);
    }
    try { // a study folder that cannot be written keeps its old reading; the frames stand
        reading.save();
    } catch (const wvc::Error& e) {
        std::cerr << "wvc-render: the reading was not saved: " << e.what() << "\n";
    }
}

} // namespace

int main(int argc, char** argv) {
    // Failures reach the user as one line from the wvc::Error they become; VTK's own log
    // lines only with WVC_VTK_LOG=1.
    const char* vtkLog = std::getenv("WVC_VTK_LOG");
    if (!vtkLog || std::string(vtkLog) != "1")
        vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    try {
        const wvc::RenderOptions o =
            wvc::RenderOptions::parse(std::vector<std::string>(argv + 1, argv + argc));
        if (!o.help) // else parse printed the usage
            run(o);
        return 0;
    } catch (const wvc::Error& e) {
        std::cerr << "wvc-render: " << e.what() << "\n";
        return e.exitCode();
    } catch (const std::exception& e) {
        std::cerr << "wvc-render: internal error: " << e.what() << "\n";
        return 70;
    }
}
