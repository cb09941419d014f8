/// @file PaperBenchPlots.cxx
/// @brief PNG plots of `wvc-bench paper`, drawn with QPainter on a QImage: fps, transmission
/// speed and wait against series length (Figs. 9-11), and per-codec time bars (Fig. 8).

#include "PaperBenchExperiments.h"

#include "wvc/core/AtomicFile.h"

#include <QBuffer>
#include <QImage>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace wvc::bench {
namespace {

using nlohmann::json;

constexpr int kW = 720, kH = 460;
const QRect kArea(80, 50, 600, 330);

/// @brief One line of a line plot.
struct Line {
    QString name;
    QColor color;
    std::vector<std::pair<double, double>> points;
};

double niceStep(double range) {
    const double raw = range / 5.0;
    const double mag = std::pow(10.0, std::floor(std::log10(std::max(raw, 1e-9))));
    for (double f : {1.0, 2.0, 5.0, 10.0})
        if (raw <= f * mag)
            return f * mag;
    return 10 * mag;
}

void savePng(const QImage& image, const std::string& path) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    writeFileAtomically(path, bytes.constData(), static_cast<std::size_t>(bytes.size()));
}

void drawFrame(QPainter& p, const QString& title, const QString& xl, const QString& yl) {
    p.fillRect(0, 0, kW, kH, Qt::white);
    p.setPen(Qt::black);
    QFont f = p.font();
    f.setPixelSize(16);
    p.setFont(f);
    p.drawText(QRect(0, 10, kW, 30), Qt::AlignCenter, title);
    f.setPixelSize(13);
    p.setFont(f);
    p.drawText(QRect(kArea.left(), kArea.bottom() + 35, kArea.width(), 20), Qt::AlignCenter, xl);
    p.save();
    p.translate(18, kArea.center().y());
    p.rotate(-90);
    p.drawText(QRect(-150, -10, 300, 20), Qt::AlignCenter, yl);
    p.restore();
    p.drawRect(kArea);
}

void drawYTicks(QPainter& p, double yMax) {
    const double step = niceStep(yMax);
    for (double y = 0; y <= yMax + 1e-9; y += step) {
        const int py = kArea.bottom() - int(y / yMax * kArea.height());
        p.drawLine(kArea.left() - 5, py, kArea.left(), py);
        p.drawText(QRect(0, py - 8, kArea.left() - 8, 16), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(y, 'g', 4));
    }
}

void linePlot(const std::string& path, const QString& title, const QString& yl,
              const std::vector<Line>& lines) {
    double xMax = 1, yMax = 1e-9;
    for (const Line& l : lines)
        for (auto [x, y] : l.points) {
            xMax = std::max(xMax, x);
            yMax = std::max(yMax, y);
        }
    yMax = niceStep(yMax * 1.1) * std::ceil(yMax * 1.1 / niceStep(yMax * 1.1));
    QImage image(kW, kH, QImage::Format_RGB32);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    drawFrame(p, title, "consecutive frames per request (series length)", yl);
    drawYTicks(p, yMax);
    auto toPx = [&](double x, double y) {
        return QPointF(kArea.left() + x / xMax * kArea.width(),
                       kArea.bottom() - y / yMax * kArea.height());
    };
    for (double x = 0; x <= xMax + 1e-9; x += niceStep(xMax)) {
        const QPointF t = toPx(x, 0);
        p.drawLine(t, t + QPointF(0, 5));
        p.drawText(QRectF(t.x() - 20, t.y() + 7, 40, 16), Qt::AlignCenter, QString::number(x));
    }
    int legendY = kArea.top() + 10;
    for (const Line& l : lines) {
        p.setPen(QPen(l.color, 2));
        for (std::size_t i = 1; i < l.points.size(); ++i)
            p.drawLine(toPx(l.points[i - 1].first, l.points[i - 1].second),
                       toPx(l.points[i].first, l.points[i].second));
        for (auto [x, y] : l.points)
            p.drawEllipse(toPx(x, y), 3, 3);
        p.drawLine(kArea.right() - 130, legendY, kArea.right() - 105, legendY);
        p.setPen(Qt::black);
        p.drawText(kArea.right() - 100, legendY + 5, l.name);
        legendY += 20;
    }
    p.end();
    savePng(image, path);
}

void codecBars(const std::string& path, const json& codecs) {
    const char* parts[] = {"render_ms_model", "encode_ms", "transfer_ms", "decode_ms",
                           "display_ms"};
    const QColor colors[] = {QColor(90, 90, 200), QColor(200, 120, 40), QColor(60, 160, 60),
                             QColor(190, 50, 50), QColor(130, 60, 160)};
    double yMax = 1e-9;
    for (const json& c : codecs) {
        double sum = 0;
        for (const char* k : parts)
            sum += c[k].get<double>();
        yMax = std::max(yMax, sum);
    }
    yMax = niceStep(yMax * 1.1) * std::ceil(yMax * 1.1 / niceStep(yMax * 1.1));
    QImage image(kW, kH, QImage::Format_RGB32);
    QPainter p(&image);
    drawFrame(p, "Fig. 8: time per frame by codec (render modelled, transfer at link rate)",
              "codec", "milliseconds per frame");
    drawYTicks(p, yMax);
    const int n = static_cast<int>(codecs.size());
    const double slot = double(kArea.width()) / std::max(1, n);
    for (int i = 0; i < n; ++i) {
        double base = 0;
        for (int k = 0; k < 5; ++k) {
            const double v = codecs[i][parts[k]].get<double>();
            const int top = kArea.bottom() - int((base + v) / yMax * kArea.height());
            const int bottom = kArea.bottom() - int(base / yMax * kArea.height());
            p.fillRect(QRect(int(kArea.left() + i * slot + slot * 0.2), top, int(slot * 0.6),
                             bottom - top),
                       colors[k]);
            base += v;
        }
        p.setPen(Qt::black);
        p.drawText(QRectF(kArea.left() + i * slot, kArea.bottom() + 5, slot, 16), Qt::AlignCenter,
                   QString::fromStdString(codecs[i]["codec"].get<std::string>()));
    }
    const char* names[] = {"render", "encode", "transfer", "decode", "display"};
    for (int k = 0; k < 5; ++k) {
        p.fillRect(QRect(kArea.right() - 110, kArea.top() + 10 + 18 * k, 14, 12), colors[k]);
        p.drawText(kArea.right() - 90, kArea.top() + 21 + 18 * k, names[k]);
    }
    p.end();
    savePng(image, path);
}

std::vector<Line> sweepLines(const json& sweep, const char* key, double scale) {
    std::vector<Line> lines{{"half 240x288", QColor(30, 90, 200), {}},
                            {"full 480x576", QColor(200, 60, 30), {}}};
    for (const json& row : sweep)
        lines[row["size"] == "half" ? 0 : 1].points.emplace_back(row["series"].get<double>(),
                                                                 row[key].get<double>() * scale);
    return lines;
}

} // namespace

std::vector<std::string> writePaperPlots(const json& results, const std::string& dir) {
    const auto at = [&](const char* name) { return (std::filesystem::path(dir) / name).string(); };
    const json& sweep = results["series"]["sweep"];
    linePlot(at("fig10_fps.png"), "Fig. 10: client frame rate", "frames per second",
             sweepLines(sweep, "fps", 1.0));
    linePlot(at("fig9_speed.png"), "Fig. 9: transmission speed", "KB per second",
             sweepLines(sweep, "bytes_per_s", 1e-3));
    linePlot(at("fig11_wait.png"), "Fig. 11: wait before the first frame of a series", "seconds",
             sweepLines(sweep, "mean_wait_s", 1.0));
    codecBars(at("fig8_codecs.png"), results["fig8_codecs"]["codecs"]);
    return {"fig8_codecs.png", "fig9_speed.png", "fig10_fps.png", "fig11_wait.png"};
}

} // namespace wvc::bench
