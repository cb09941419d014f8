/// @file main.cxx
/// @brief `wvc-prepare INPUT -o STUDY_DIR [--force] [--step-mm S] [--series S]`: prepares a CT
/// colonography scan into a study folder. Needs no display. One line per stage on stdout; any
/// failure is one line on stderr and the exit code of its kind (2 input, 3 no colon, 4 io).

#include "PrepareOptions.h"

#include "wvc/core/Error.h"
#include "wvc/study/StudyFolder.h"
#include "wvc/study/StudyPreparation.h"

#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <new>
#include <string>
#include <vector>

namespace {

/// @brief Keeps VTK's own messages off the terminal: failures reach the user as exceptions.
class QuietOutputWindow : public vtkOutputWindow {
public:
    static QuietOutputWindow* New();
    vtkTypeMacro(QuietOutputWindow, vtkOutputWindow);
    void DisplayText(const char*) override {}
};
vtkStandardNewMacro(QuietOutputWindow);

/// Whether two paths name the same file or folder (the same text when one cannot be resolved).
bool sameFile(const std::string& a, const std::string& b) {
    char ra[PATH_MAX], rb[PATH_MAX];
    if (::realpath(a.c_str(), ra) && ::realpath(b.c_str(), rb))
        return std::string(ra) == rb;
    return a == b;
}

/// True (after saying so) when the study folder already holds a valid study of this input.
bool reuseExisting(const wvc::PrepareOptions& a) {
    if (a.force || !wvc::StudyFolder::exists(a.studyDir))
        return false;
    wvc::Study existing;
    try {
        existing = wvc::StudyFolder::read(a.studyDir);
    } catch (const wvc::Error& e) {
        std::cout << "existing study in " << a.studyDir << " is unusable (" << e.what()
                  << "); preparing it again" << std::endl;
        return false;
    }
    if (!sameFile(existing.info.source, a.input))
        throw wvc::InputError(a.studyDir + " holds a study of '" + existing.info.source +
                              "', not of '" + a.input + "'; use --force to replace it");
    if (!a.series.empty()) { // the existing study may be of another series of this folder
        std::cout << "preparing series " << a.series << " of " << a.input << " again in "
                  << a.studyDir << std::endl;
        return false;
    }
    std::cout << "reusing the study in " << a.studyDir << " (" << existing.info.cameraCount
              << " cameras, " << existing.info.lumenVoxels
              << " lumen voxels); use --force to prepare it again" << std::endl;
    return true;
}

int run(const wvc::PrepareOptions& a) {
    if (reuseExisting(a))
        return 0;
    wvc::PreparationOptions options;
    options.stepMm = a.stepMm;
    options.dicomSeries = a.series;
    options.onStageDone = [](const wvc::PreparationStageReport& r) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%.2f", r.seconds);
        std::cout << "[" << r.index << "/" << r.count << "] " << r.stage << ": " << seconds << " s"
                  << (r.summary.empty() ? "" : ", ") << r.summary << std::endl;
    };
    wvc::Study study = wvc::prepareStudy(a.input, options);
    for (const std::string& note : study.info.notes) // what preparation decided, and why
        std::cout << "note: " << note << std::endl;
    const auto start = std::chrono::steady_clock::now();
    wvc::StudyFolder::write(a.studyDir, study);
    const double writeS =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.2f", writeS);
    std::cout << "study written to " << a.studyDir << " in " << seconds << " s" << std::endl;
    return 0;
}

int fail(const std::string& message, int code) {
    std::string line = message;
    for (auto& c : line)
        if (c == '\n' || c == '\r')
            c = ' ';
    std::cerr << "wvc-prepare: " << line << std::endl;
    return code;
}

} // namespace

int main(int argc, char** argv) {
    vtkOutputWindow::SetInstance(vtkSmartPointer<QuietOutputWindow>::New());
    try {
        const wvc::PrepareOptions a =
            wvc::PrepareOptions::parse(std::vector<std::string>(argv + 1, argv + argc));
        if (a.help) // parse printed the usage
            return 0;
        return run(a);
    } catch (const wvc::Error& e) {
        return fail(e.what(), e.exitCode());
    } catch (const std::bad_alloc&) {
        return fail("out of memory while preparing the scan", 2);
    } catch (const std::exception& e) {
        return fail(std::string("internal error: ") + e.what(), 70);
    }
}
