/// @file main.cxx
/// @brief `wvc-report STUDY -o OUT [--pdf] [--dicom]`: the reading's report of a study with
/// its findings (STUDY/findings.json) as OUT/report.pdf, and each finding's snapshots as
/// DICOM Secondary Capture images in OUT/dicom/ (the source's patient and study, a new
/// series). Renders offscreen (OpenGL: a display or Xvfb). Prints what it wrote; any failure
/// is one line on stderr and the exit code of its kind (2 input, 4 io, 6 rendering).

#include "ReportOptions.h"

#include "wvc/core/Error.h"
#include "wvc/findings/FindingsStore.h"
#include "wvc/rendering/StudyFrameSource.h"
#include "wvc/report/ReportBuilder.h"
#include "wvc/report/ReportPdf.h"
#include "wvc/report/SecondaryCaptureExport.h"
#include "wvc/study/StudyFolder.h"

#include <QGuiApplication>

#include <vtkLogger.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace {

/// Qt's own warnings (fonts, runtime folders) stay off the terminal: failures reach the user
/// as one line from the wvc::Error they become.
void quietQt(QtMsgType type, const QMessageLogContext&, const QString& message) {
    if (type == QtFatalMsg || type == QtCriticalMsg)
        std::cerr << "wvc-report: " << message.toStdString() << std::endl;
}

int run(const wvc::ReportOptions& o) {
    if (!wvc::StudyFolder::exists(o.studyDir))
        throw wvc::InputError(o.studyDir + " is not a study folder (no complete study.json)");
    const wvc::FindingsStore store(o.studyDir);
    const wvc::Study study = wvc::StudyFolder::read(o.studyDir);
    std::error_code ec;
    std::filesystem::create_directories(o.outDir, ec);
    if (!std::filesystem::is_directory(o.outDir))
        throw wvc::IoError("cannot create the output folder " + o.outDir);
    wvc::StudyFrameSource views(study);
    const wvc::ReportData report =
        wvc::ReportBuilder::build(study, o.studyDir, store.findings(), views);
    if (o.pdf) {
        const std::string pdf = (std::filesystem::path(o.outDir) / "report.pdf").string();
        wvc::ReportPdf::write(report, pdf);
        std::cout << "wrote " << pdf << " (" << wvc::ReportPdf::pageCount(report) << " pages, "
                  << report.findings.size() << " findings, C-RADS "
                  << wvc::cradsName(report.category) << ")" << std::endl;
    }
    if (o.dicom) {
        const std::string dir = (std::filesystem::path(o.outDir) / "dicom").string();
        const auto files = wvc::SecondaryCaptureExport::write(report, dir);
        std::cout << "wrote " << files.size() << " DICOM Secondary Capture images to " << dir
                  << " (study " << report.identity.ids.studyInstanceUid
                  << (report.identity.fromDicom ? ", from the source DICOM" : ", generated") << ")"
                  << std::endl;
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    const char* vtkLog = std::getenv("WVC_VTK_LOG");
    if (!vtkLog || std::string(vtkLog) != "1")
        vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    if (!std::getenv("QT_QPA_PLATFORM")) // the PDF needs fonts, not a screen
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
    qInstallMessageHandler(quietQt);
    int qtArgc = 1;
    QGuiApplication app(qtArgc, argv);
    try {
        const wvc::ReportOptions o =
            wvc::ReportOptions::parse(std::vector<std::string>(argv + 1, argv + argc));
        if (o.help)
            return 0;
        return run(o);
    } catch (const wvc::Error& e) {
        std::cerr << "wvc-report: " << e.what() << std::endl;
        return e.exitCode();
    } catch (const std::exception& e) {
        std::cerr << "wvc-report: internal error: " << e.what() << std::endl;
        return 70;
    }
}
