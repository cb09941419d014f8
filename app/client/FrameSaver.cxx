/// @file FrameSaver.cxx
#include "FrameSaver.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"
#include "wvc/widgets/QtOverlayPainter.h"

#include <QDir>
#include <QFile>
#include <QImage>

#include <cstdio>

namespace wvc {

FrameSaver::FrameSaver(std::string dir, bool drawOverlays)
    : dir_(std::move(dir)), drawOverlays_(drawOverlays) {
    if (!QDir().mkpath(QString::fromStdString(dir_)))
        throw IoError("cannot create the folder " + dir_);
}

void FrameSaver::save(const DecodedFrame& frame) const {
    const RgbImage& rgb = frame.image;
    const QImage image(rgb.pixels.data(), rgb.width, rgb.height, rgb.width * 3,
                       QImage::Format_RGB888);
    const QImage drawn = drawOverlays_ ? QtOverlayPainter::burnIn(image, frame.overlays) : image;
    char name[32];
    std::snprintf(name, sizeof name, "frame-%06u.png", frame.info.frameIndex);
    const std::string path = dir_ + "/" + name;
    const std::string tmp = temporaryPathBeside(path);
    if (!drawn.save(QString::fromStdString(tmp), "PNG")) {
        QFile::remove(QString::fromStdString(tmp));
        throw IoError("cannot write " + path);
    }
    commitAtomically(tmp, path);
}

} // namespace wvc
