#include "HandheldApp.h"

#include "wvc/codecs/CodecId.h"
#include "wvc/core/Error.h"
#include "wvc/widgets/ConnectDialog.h"
#include "wvc/widgets/HandheldWindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSettings>

#include <iostream>

namespace wvc {

namespace {
ViewerSettings settingsFrom(const QCommandLineParser& parser, const QString& hostPort,
                            const QString& token) {
    ViewerSettings s;
    const int colon = hostPort.lastIndexOf(':');
    bool ok = false;
    const int port = colon > 0 ? hostPort.mid(colon + 1).toInt(&ok) : 0;
    if (!ok || port <= 0 || port > 65535)
        throw InputError("expected ADDR:PORT, got '" + hostPort.toStdString() + "'");
    s.host = hostPort.left(colon).toStdString();
    s.port = static_cast<std::uint16_t>(port);
    s.token = token.toStdString();
    s.clientName = "wvc-client handheld";
    if (parser.isSet("codec")) {
        const auto codec = parseCodecId(parser.value("codec").toStdString());
        if (!codec)
            throw InputError("unknown codec '" + parser.value("codec").toStdString() +
                             "' (raw zlib png jpeg fs fs-png ccc ccc-zlib)");
        s.codec = *codec;
    }
    if (parser.isSet("quality"))
        s.quality = std::clamp(parser.value("quality").toInt(), 1, 100);
    s.displayIntervalMs = 40; // a steady pace: at most 25 frames a second on screen
    return s;
}
} // namespace

int runHandheldApp(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName("wvc");
    QApplication::setApplicationName("wvc-client");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "wvc handheld viewer (use --headless for the scripted client)");
    parser.addHelpOption();
    parser.addPositionalArgument("server", "ADDR:PORT of a wvc-server", "[ADDR:PORT]");
    parser.addOption({"token", "access token printed by the server", "T"});
    parser.addOption({"qvga", "240x320 (QVGA) layout instead of 480x640 (VGA)"});
    parser.addOption({"codec", "image codec", "C", "jpeg"});
    parser.addOption({"quality", "JPEG quality 1-100", "Q"});
    parser.addOption({"rgb565", "show frames in 16-bit colour like the paper's PDA"});
    parser.process(app);
    QSettings settings;
    const bool qvga = parser.isSet("qvga") || settings.value("handheld/qvga", false).toBool();
    HandheldWindow window(qvga ? HandheldWindow::Screen::Qvga : HandheldWindow::Screen::Vga);
    if (parser.isSet("rgb565"))
        window.setRgb565(true);
    QString server = parser.positionalArguments().value(0);
    QString token = parser.value("token");
    if (server.isEmpty()) {
        ConnectDialog dialog;
        if (dialog.exec() != QDialog::Accepted)
            return 0;
        dialog.remember();
        server = dialog.host() + ":" + QString::number(dialog.port());
        token = dialog.token();
    }
    window.connectTo(settingsFrom(parser, server, token));
    window.show();
    return app.exec();
}

} // namespace wvc
