#include "HandheldApp.h"

#include "HeadlessOptions.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/codecs/CodecId.h"
#include "wvc/core/Error.h"
#include "wvc/widgets/ConnectDialog.h"
#include "wvc/widgets/HandheldWindow.h"

#include <QApplication>
#include <QSettings>

#include <algorithm>
#include <iostream>

namespace wvc {

namespace {

/// @brief The GUI mode's command line (the words of Qt's QCommandLineParser, which it had).
struct HandheldArguments {
    std::vector<std::string> servers; ///< [ADDR:PORT]; more are ignored
    std::string token, codec, quality;
    bool codecGiven = false, qualityGiven = false;
    bool qvga = false, rgb565 = false;
    ViewerTlsSettings tls; ///< --tls, --tls-ca, --tls-pin (as the headless client's)
};

HandheldArguments parseHandheldArguments(int argc, char** argv) {
    HandheldArguments a;
    CLI::App app("wvc-client");
    cli::configure(app);
    app.add_option("--token", a.token);
    app.add_flag("--qvga", a.qvga);
    app.add_option("--codec", a.codec);
    app.add_option("--quality", a.quality);
    app.add_flag("--rgb565", a.rgb565);
    app.add_flag("--tls", a.tls.enabled);
    app.add_option("--tls-ca", a.tls.caFile);
    app.add_option("--tls-pin", a.tls.pinnedSha256);
    app.add_option("server", a.servers);
    cli::Wording wording;
    wording.usage = headlessUsage();
    wording.unknownOption = "Unknown option '%s'.";
    wording.bareUnknownOption = true;
    wording.missingValue = "Missing value after '%s'.";
    cli::parse(app, argc, argv, wording); // main answered --help
    a.codecGiven = app.count("--codec") > 0;
    a.qualityGiven = app.count("--quality") > 0;
    if (!a.tls.caFile.empty() || !a.tls.pinnedSha256.empty())
        a.tls.enabled = true;
    return a;
}

ViewerSettings settingsFrom(const HandheldArguments& a, const QString& hostPort,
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
    if (a.codecGiven) {
        const auto codec = parseCodecId(a.codec);
        if (!codec)
            throw InputError("unknown codec '" + a.codec +
                             "' (raw zlib png jpeg fs fs-png ccc ccc-zlib)");
        s.codec = *codec;
    }
    if (a.qualityGiven)
        s.quality = std::clamp(QString::fromStdString(a.quality).toInt(), 1, 100);
    s.displayIntervalMs = 40; // a steady pace: at most 25 frames a second on screen
    s.tls = a.tls;
    return s;
}
} // namespace

std::string handheldUsageAll(const std::string& program) {
    return "Usage: " + program +
           " [options] [ADDR:PORT]\n"
           "wvc handheld viewer (use --headless for the scripted client)\n"
           "\n"
           "Options:\n"
           "  -h, --help                           Displays help on commandline options.\n"
           "  --help-all                           Displays help including Qt specific\n"
           "                                       options.\n"
           "  --token <T>                          access token printed by the server\n"
           "  --qvga                               240x320 (QVGA) layout instead of 480x640\n"
           "                                       (VGA)\n"
           "  --codec <C>                          image codec\n"
           "  --quality <Q>                        JPEG quality 1-100\n"
           "  --rgb565                             show frames in 16-bit colour like the\n"
           "                                       paper's PDA\n"
           "  --tls                                TLS on both channels (the server's\n"
           "                                       certificate verified by the system's CAs)\n"
           "  --tls-ca <CA.pem>                    TLS, trusting these CA certificates too\n"
           "  --tls-pin <SHA256>                   TLS, accepting only the certificate with\n"
           "                                       this SHA-256 fingerprint\n" +
           cli::qtOptionsHelp() +
           "\n"
           "\n"
           "Arguments:\n"
           "  server                               ADDR:PORT of a wvc-server";
}

int runHandheldApp(int argc, char** argv) {
    QApplication app(argc, argv); // takes Qt's own options (-platform, ...) out of argv
    QApplication::setOrganizationName("wvc");
    QApplication::setApplicationName("wvc-client");
    const HandheldArguments a = parseHandheldArguments(argc, argv);
    QSettings settings;
    const bool qvga = a.qvga || settings.value("handheld/qvga", false).toBool();
    HandheldWindow window(qvga ? HandheldWindow::Screen::Qvga : HandheldWindow::Screen::Vga);
    if (a.rgb565)
        window.setRgb565(true);
    QString server = a.servers.empty() ? QString() : QString::fromStdString(a.servers[0]);
    QString token = QString::fromStdString(a.token);
    if (server.isEmpty()) {
        ConnectDialog dialog;
        if (dialog.exec() != QDialog::Accepted)
            return 0;
        dialog.remember();
        server = dialog.host() + ":" + QString::number(dialog.port());
        token = dialog.token();
    }
    window.connectTo(settingsFrom(a, server, token));
    window.show();
    return app.exec();
}

} // namespace wvc
