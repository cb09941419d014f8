/// @file AnatomyPictures.cxx
/// @brief Maximum projections of three masks into one QImage, paths drawn with QPainter.

#include "AnatomyPictures.h"

#include "wvc/core/Error.h"

#include <QImage>
#include <QPainter>

#include <cstdint>

namespace wvc::bench {

namespace {

/// @brief One projection: which grid axes run across, up, and along the rays.
struct Projection {
    int across, up, ray;
    const char* name;
};

const std::uint8_t* bytesOf(vtkImageData* image) {
    return image ? static_cast<const std::uint8_t*>(image->GetScalarPointer()) : nullptr;
}

QImage project(const Projection& p, vtkImageData* ours, vtkImageData* truth,
               vtkImageData* distractors, int scale) {
    int dims[3];
    ours->GetDimensions(dims);
    const std::uint8_t* a = bytesOf(ours);
    const std::uint8_t* t = bytesOf(truth);
    const std::uint8_t* d = bytesOf(distractors);
    const auto index = [&](int c[3]) {
        return std::size_t(c[0]) + std::size_t(dims[0]) * (c[1] + std::size_t(dims[1]) * c[2]);
    };
    QImage image(dims[p.across], dims[p.up], QImage::Format_RGB32);
    for (int u = 0; u < dims[p.up]; ++u)
        for (int x = 0; x < dims[p.across]; ++x) {
            bool mine = false, real = false, distractor = false, nearby = false;
            int c[3];
            c[p.across] = x, c[p.up] = u;
            for (c[p.ray] = 0; c[p.ray] < dims[p.ray]; ++c[p.ray]) {
                const std::size_t v = index(c);
                mine = mine || a[v];
                real = real || (t && t[v]);
                distractor = distractor || (d && a[v] && d[v] && d[v] != 2);
                nearby = nearby || (d && d[v] && d[v] != 5); // not the table: it spans the image
            }
            QRgb colour = nearby ? qRgb(70, 35, 80) : qRgb(0, 0, 0);
            if (mine && (real || !t))
                colour = qRgb(150, 150, 150);
            else if (real)
                colour = qRgb(200, 40, 40);
            else if (mine)
                colour = qRgb(50, 90, 230);
            if (distractor)
                colour = qRgb(190, 60, 200);
            image.setPixel(x, dims[p.up] - 1 - u, colour); // superior up
        }
    return image.scaled(image.width() * scale, image.height() * scale);
}

QPointF toPixel(const Projection& p, vtkImageData* grid, const ScorePoint& mm, int scale) {
    double origin[3], spacing[3];
    int dims[3];
    grid->GetOrigin(origin);
    grid->GetSpacing(spacing);
    grid->GetDimensions(dims);
    const double x = (mm[p.across] - origin[p.across]) / spacing[p.across];
    const double u = (mm[p.up] - origin[p.up]) / spacing[p.up];
    return {(x + 0.5) * scale, (dims[p.up] - 1 - u + 0.5) * scale};
}

void drawPath(QPainter& painter, const Projection& p, vtkImageData* grid,
              const std::vector<ScorePoint>& path, const QColor& colour, int scale) {
    if (path.size() < 2)
        return;
    painter.setPen(QPen(colour, 1.5));
    for (std::size_t i = 1; i < path.size(); ++i)
        painter.drawLine(toPixel(p, grid, path[i - 1], scale), toPixel(p, grid, path[i], scale));
}

} // namespace

void AnatomyPictures::write(const std::string& stem, vtkImageData* ours, vtkImageData* truthLumen,
                            vtkImageData* distractors, const std::vector<ScorePoint>& truePath,
                            const std::vector<ScorePoint>& ourPath) {
    int dims[3];
    ours->GetDimensions(dims);
    const int scale = dims[0] < 200 ? 3 : dims[0] < 400 ? 2 : 1;
    for (const Projection& p : {Projection{0, 2, 1, "coronal"}, Projection{1, 2, 0, "sagittal"}}) {
        QImage image = project(p, ours, truthLumen, distractors, scale);
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        drawPath(painter, p, ours, truePath, QColor(40, 220, 60), scale);
        drawPath(painter, p, ours, ourPath, QColor(250, 220, 40), scale);
        if (!ourPath.empty()) {
            painter.setBrush(Qt::white);
            painter.setPen(Qt::NoPen);
            painter.drawEllipse(toPixel(p, ours, ourPath.front(), scale), 4, 4);
        }
        painter.end();
        const std::string file = stem + "_" + p.name + ".png";
        if (!image.save(QString::fromStdString(file)))
            throw IoError("cannot write " + file);
    }
}

} // namespace wvc::bench
