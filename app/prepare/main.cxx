/// @file main.cxx
/// @brief `wvc-prepare INPUT -o STUDY_DIR [--force] [--step-mm S] [--series S] [--aet WVC]
/// [--timeout S] [--corrections FILE]`: prepares a CT colonography scan into a study folder;
/// INPUT may be dicom://AET@HOST:PORT/SERIES_UID, retrieved from the PACS into the local
/// series cache first (pacs::resolveScanInput). Applies the radiologist's corrections (FILE,
/// or the folder's own corrections.json when it is prepared again). Needs no display. One
/// line per stage on stdout; any failure is one line on stderr and the exit code of its kind
/// (2 input, 3 no colon, 4 io, 5 the PACS).

#include "PrepareOptions.h"

#include "wvc/core/Error.h"
#include "wvc/corrections/CorrectionsApplier.h"
#include "wvc/pacs/DicomUrl.h"
#include "wvc/study/StudyFolder.h"
#include "wvc/study/StudyPreparation.h"

#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <fstream>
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

/// True (after saying so) when the study folder already holds a valid study of this input
/// (`source`: the input as the study records it), read into `existing`.
bool reuseExisting(const wvc::PrepareOptions& a, const std::string& source, wvc::Study& existing) {
    if (a.force || !wvc::StudyFolder::exists(a.studyDir))
        return false;
    try {
        existing = wvc::StudyFolder::read(a.studyDir);
    } catch (const wvc::Error& e) {
        std::cout << "existing study in " << a.studyDir << " is unusable (" << e.what()
                  << "); preparing it again" << std::endl;
        return false;
    }
    if (!sameFile(existing.info.source, source))
        throw wvc::InputError(a.studyDir + " holds a study of '" + existing.info.source +
                              "', not of '" + source + "'; use --force to replace it");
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

void printSeconds(const char* what, std::chrono::steady_clock::time_point start) {
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.2f", s);
    std::cout << what << " in " << seconds << " s" << std::endl;
}

/// The corrections to apply: --corrections FILE, else the study folder's own file when the
/// study is prepared again (the reader's corrections outlive a new preparation), else none.
bool correctionsToApply(const wvc::PrepareOptions& a, wvc::Corrections& corrections,
                        std::string& from) {
    from = a.corrections.empty() ? wvc::CorrectionsFile::pathIn(a.studyDir) : a.corrections;
    if (a.corrections.empty() && !std::ifstream(from).good())
        return false;
    corrections = wvc::CorrectionsFile::read(from);
    return true;
}

void applyCorrections(wvc::Study& study, const wvc::Corrections& corrections,
                      const std::string& from, double stepMm) {
    const auto start = std::chrono::steady_clock::now();
    wvc::CorrectionsApplier::Options options;
    options.stepMm = stepMm;
    const wvc::CorrectionOutcome outcome =
        wvc::CorrectionsApplier::apply(study, corrections, options);
    std::cout << "corrections from " << from << ": " << corrections.include.size() << " included, "
              << corrections.exclude.size() << " excluded, " << corrections.waypointsMm.size()
              << " waypoint(s); " << outcome.voxelsAdded << " lumen voxels added, "
              << outcome.voxelsRemoved << " removed" << std::endl;
    for (const std::string& note : outcome.notes)
        std::cout << "note: " << note << std::endl;
    printSeconds("corrections applied", start);
}

int run(const wvc::PrepareOptions& a) {
    wvc::Corrections corrections;
    std::string correctionsFrom;
    const bool correct = correctionsToApply(a, corrections, correctionsFrom);
    wvc::Study existing;
    if (reuseExisting(a, wvc::pacs::scanSourceOf(a.input), existing)) {
        if (a.corrections.empty())
            return 0;
        applyCorrections(existing, corrections, correctionsFrom, a.stepMm);
        const auto start = std::chrono::steady_clock::now();
        wvc::StudyFolder::write(a.studyDir, existing);
        wvc::CorrectionsFile::write(wvc::CorrectionsFile::pathIn(a.studyDir), corrections);
        printSeconds(("study written to " + a.studyDir).c_str(), start);
        return 0;
    }
    wvc::pacs::ScanInputOptions pacs;
    pacs.callingAeTitle = a.aeTitle;
    pacs.timeoutS = a.timeoutS;
    pacs.report = [](const std::string& line) { std::cout << line << std::endl; };
    const wvc::pacs::ScanInput scan = wvc::pacs::resolveScanInput(a.input, pacs);
    wvc::PreparationOptions options;
    options.stepMm = a.stepMm;
    options.dicomSeries = a.series;
    options.onStageDone = [](const wvc::PreparationStageReport& r) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%.2f", r.seconds);
        std::cout << "[" << r.index << "/" << r.count << "] " << r.stage << ": " << seconds << " s"
                  << (r.summary.empty() ? "" : ", ") << r.summary << std::endl;
    };
    wvc::Study study = wvc::prepareStudy(scan.path, options);
    study.info.source = scan.source;
    for (const std::string& note : study.info.notes) // what preparation decided, and why
        std::cout << "note: " << note << std::endl;
    if (correct)
        applyCorrections(study, corrections, correctionsFrom, a.stepMm);
    const auto start = std::chrono::steady_clock::now();
    wvc::StudyFolder::write(a.studyDir, study);
    if (correct)
        wvc::CorrectionsFile::write(wvc::CorrectionsFile::pathIn(a.studyDir), corrections);
    printSeconds(("study written to " + a.studyDir).c_str(), start);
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
