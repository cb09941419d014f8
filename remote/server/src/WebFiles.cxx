#include "WebFiles.h"

#include <QFile>

#include <regex>

// Qt resources in a static library are registered by hand (outside any namespace).
static void registerWebResources() {
    Q_INIT_RESOURCE(web);
}

namespace wvc {

namespace {

std::string contentTypeOf(const std::string& name) {
    const std::string ext = name.substr(name.rfind('.') + 1);
    if (ext == "html")
        return "text/html; charset=utf-8";
    if (ext == "js")
        return "text/javascript; charset=utf-8";
    if (ext == "css")
        return "text/css; charset=utf-8";
    if (ext == "svg")
        return "image/svg+xml";
    if (ext == "png")
        return "image/png";
    return "application/octet-stream";
}

} // namespace

std::optional<WebFiles::File> WebFiles::find(const std::string& path) {
    static const bool registered = (registerWebResources(), true);
    (void)registered;
    static const std::regex plainName("/[a-z0-9_-]+\\.(html|js|css|svg|png)");
    const std::string name = path == "/" ? "/index.html" : path;
    if (!std::regex_match(name, plainName))
        return std::nullopt;
    QFile file(QString::fromStdString(":/web" + name));
    if (!file.open(QIODevice::ReadOnly))
        return std::nullopt;
    const QByteArray bytes = file.readAll();
    return File{contentTypeOf(name), std::string(bytes.constData(), bytes.size())};
}

std::string WebFiles::response(int status, const std::string& reason,
                               const std::string& contentType, const std::string& body,
                               bool withBody) {
    std::string out = "HTTP/1.1 " + std::to_string(status) + " " + reason + "\r\n";
    out += "Content-Type: " + contentType + "\r\n";
    out += "Content-Length: " + std::to_string(body.size()) + "\r\n";
    out += "Cache-Control: no-cache\r\n";
    out += "X-Content-Type-Options: nosniff\r\n";
    out += "Referrer-Policy: no-referrer\r\n";
    // The page loads nothing from elsewhere (ward networks are often offline) and talks only
    // to this server; no other site may frame it.
    out += "Content-Security-Policy: default-src 'self'; img-src 'self' blob: data:; "
           "connect-src 'self'; frame-ancestors 'none'\r\n";
    out += "Connection: close\r\n\r\n";
    if (withBody)
        out += body;
    return out;
}

std::string WebFiles::error(int status, const std::string& reason, const std::string& text) {
    return response(status, reason, "text/plain; charset=utf-8", text + "\n");
}

} // namespace wvc
