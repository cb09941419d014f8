/// @file main.cxx
/// @brief `wvc-workstation [INPUT | STUDY_DIR] [--serve]`: the radiologist's desktop
/// application.

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"
#include "wvc/workstation/ServePanel.h"
#include "wvc/workstation/WorkstationWindow.h"

#include <QApplication>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

/// @brief The parsed command line.
struct Arguments {
    std::vector<std::string> inputs;
    bool serve = false;
};

/// The words of the help Qt's QCommandLineParser printed for this program, which it had.
wvc::cli::Wording wording(const std::string& program) {
    const std::string head =
        "Usage: " + program +
        " [options] [INPUT | STUDY_DIR]\n"
        "Virtual colonoscopy workstation. INPUT is a DICOM folder, a CT volume file (.nii, "
        ".nii.gz, .mha, .mhd, .nrrd, .vti) or a prepared study folder.\n"
        "\n"
        "Options:\n";
    wvc::cli::Wording w;
    w.usage = head + "  -h, --help  Displays help on commandline options.\n"
                     "  --help-all  Displays help including Qt specific options.\n"
                     "  --serve     start serving handheld viewers once the study is open\n"
                     "\n"
                     "Arguments:\n"
                     "  input       scan or study folder to open";
    w.usageAll = head +
                 "  -h, --help                           Displays help on commandline options.\n"
                 "  --help-all                           Displays help including Qt specific\n"
                 "                                       options.\n"
                 "  --serve                              start serving handheld viewers once the\n"
                 "                                       study is open\n" +
                 wvc::cli::qtOptionsHelp() +
                 "\n"
                 "\n"
                 "Arguments:\n"
                 "  input                                scan or study folder to open";
    w.unknownOption = "Unknown option '%s'.";
    w.bareUnknownOption = true;
    return w;
}

/// Parses what QApplication left of the command line (it takes Qt's own options).
Arguments parseArguments(int argc, char** argv, const wvc::cli::Wording& w) {
    Arguments a;
    CLI::App app("wvc-workstation");
    wvc::cli::configure(app);
    app.add_flag("--serve", a.serve);
    app.add_option("input", a.inputs);
    wvc::cli::parse(app, argc, argv, w); // main answered --help
    if (a.inputs.size() > 1)
        throw wvc::InputError("give at most one INPUT");
    if (!a.inputs.empty() && !QFileInfo::exists(QString::fromStdString(a.inputs[0])))
        throw wvc::InputError(a.inputs[0] + " does not exist");
    return a;
}

/// Prints the ready line once the opened study is served (--serve).
void serveOnceOpened(wvc::WorkstationWindow& window) {
    QObject::connect(&window, &wvc::WorkstationWindow::studyOpened, &window, [&window] {
        const QString error = window.servePanel()->startServing();
        if (!error.isEmpty()) {
            std::fprintf(stderr, "wvc-workstation: cannot serve: %s\n", qPrintable(error));
            return;
        }
        window.servePanel()->show();
        std::printf("%s\n", qPrintable(window.servePanel()->readyLine()));
        std::fflush(stdout);
    });
}

int run(int argc, char** argv, const wvc::cli::Wording& w) {
    // VTK needs its OpenGL format set before the QApplication exists.
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication app(argc, argv);
    QApplication::setOrganizationName("wvc");
    QApplication::setApplicationName("wvc-workstation");
    const Arguments a = parseArguments(argc, argv, w);
    wvc::WorkstationWindow window;
    window.show();
    if (a.serve)
        serveOnceOpened(window);
    if (!a.inputs.empty())
        QTimer::singleShot(0, &window, [&window, path = QString::fromStdString(a.inputs[0])] {
            window.openPath(path);
        });
    return app.exec();
}

} // namespace

int main(int argc, char** argv) {
    const wvc::cli::Wording w = wording(argc > 0 ? argv[0] : "wvc-workstation");
    if (wvc::cli::printHelp(std::vector<std::string>(argv + 1, argv + argc), w))
        return 0; // before a display is needed
    try {
        return run(argc, argv, w);
    } catch (const wvc::Error& e) {
        std::fprintf(stderr, "wvc-workstation: %s\n", e.what());
        return e.exitCode();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "wvc-workstation: internal error: %s\n", e.what());
        return 70;
    }
}
