/// @file main.cxx
/// @brief `wvc-workstation [INPUT | STUDY_DIR]`: the radiologist's desktop application.

#include "wvc/workstation/ServePanel.h"
#include "wvc/workstation/WorkstationWindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <cstdio>

int main(int argc, char** argv) {
    // VTK needs its OpenGL format set before the QApplication exists.
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication app(argc, argv);
    QApplication::setOrganizationName("wvc");
    QApplication::setApplicationName("wvc-workstation");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Virtual colonoscopy workstation. INPUT is a DICOM folder, a CT volume file "
        "(.nii, .nii.gz, .mha, .mhd, .nrrd, .vti) or a prepared study folder.");
    parser.addHelpOption();
    parser.addPositionalArgument("input", "scan or study folder to open", "[INPUT | STUDY_DIR]");
    QCommandLineOption serve("serve", "start serving handheld viewers once the study is open");
    parser.addOption(serve);
    parser.process(app);
    const QStringList args = parser.positionalArguments();
    if (args.size() > 1) {
        std::fprintf(stderr, "wvc-workstation: give at most one INPUT\n");
        return 2;
    }
    if (!args.isEmpty() && !QFileInfo::exists(args[0])) {
        std::fprintf(stderr, "wvc-workstation: %s does not exist\n", qPrintable(args[0]));
        return 2;
    }
    wvc::WorkstationWindow window;
    window.show();
    if (parser.isSet(serve)) {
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
    if (!args.isEmpty())
        QTimer::singleShot(0, &window, [&window, path = args[0]] { window.openPath(path); });
    return app.exec();
}
