#include "wvc/report/ReportPdf.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"

#include <QFile>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QString>

#include <cstdio>

namespace wvc {

namespace {

constexpr int kDpi = 150;
constexpr int kMargin = 90; ///< page pixels at 150 dpi, 15 mm

QString q(const std::string& s) {
    return QString::fromStdString(s);
}

QImage toQImage(const RgbImage& image) {
    QImage out(image.width, image.height, QImage::Format_RGB888);
    for (int y = 0; y < image.height; ++y)
        std::copy(image.row(y), image.row(y) + image.width * 3, out.scanLine(y));
    return out;
}

QString sizeText(const Finding& f) {
    return f.sizeMm > 0 ? QString::number(f.sizeMm, 'f', 1) + " mm" : QString("not measured");
}

QString dicomDate(const std::string& d) {
    return d.size() == 8 ? q(d.substr(0, 4) + "-" + d.substr(4, 2) + "-" + d.substr(6, 2)) : q(d);
}

/// @brief Writes lines of text down a page, keeping the pen position.
class PageCursor {
public:
    PageCursor(QPainter& p, int width) : p_(p), width_(width), y_(kMargin) {}
    void line(const QString& text, int pointSize, bool bold = false, int indent = 0) {
        QFont font("DejaVu Sans", pointSize);
        font.setBold(bold);
        p_.setFont(font);
        const QRect box(kMargin + indent, y_, width_ - 2 * kMargin - indent, 10000);
        const int flags = Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap;
        const QRect used = p_.fontMetrics().boundingRect(box, flags, text);
        p_.drawText(box, flags, text);
        y_ += used.height() + 4;
    }
    void gap(int pixels) { y_ += pixels; }
    int y() const { return y_; }
    void setY(int y) { y_ = y; }

private:
    QPainter& p_;
    int width_;
    int y_;
};

void drawHeader(QPainter& p, PageCursor& c, const ReportData& r) {
    c.line("CT colonography report", 18, true);
    c.line(q("Study " + r.studyName + ", report of " + r.created), 9);
    c.gap(20);
    const DicomSource& d = r.identity.ids;
    if (r.identity.fromDicom) {
        // A field the source leaves empty is left out, not printed with nothing after it.
        const auto field = [](const char* label, const QString& value) {
            return value.isEmpty() ? QString() : QString("    %1 %2").arg(label, value);
        };
        c.line("Patient", 12, true);
        c.line(q(d.patientName.empty() ? "(no name)" : d.patientName) +
                   field("ID", q(d.patientId)) + field("born", dicomDate(d.patientBirthDate)) +
                   field("sex", q(d.patientSex)),
               10, false, 20);
        c.line("Study", 12, true);
        c.line((d.studyDescription.empty() ? QString("(no description)") : q(d.studyDescription)) +
                   field("date", dicomDate(d.studyDate)) + field("accession", q(d.accessionNumber)),
               10, false, 20);
        c.line(q("Study Instance UID " + d.studyInstanceUid), 9, false, 20);
    } else {
        c.line("Patient and study: not from DICOM", 12, true);
        c.line(q("prepared from " + r.identity.source), 10, false, 20);
        c.line(q("generated identifiers: Patient ID " + d.patientId + ", Study Instance UID " +
                 d.studyInstanceUid),
               8, false, 20);
    }
    (void)p;
}

void drawFindingsTable(QPainter& p, PageCursor& c, const ReportData& r, int width) {
    c.gap(20);
    c.line(QString("C-RADS category of the study: %1 (%2)")
               .arg(cradsName(r.category), cradsMeaning(r.category)),
           13, true);
    c.gap(10);
    c.line(QString("Findings (%1)").arg(r.findings.size()), 12, true);
    if (r.findings.empty()) {
        c.line("No findings.", 10, false, 20);
        return;
    }
    const int columns[] = {0, 60, 260, 440, 620, 740};
    const char* heads[] = {"#", "segment", "type", "size", "C-RADS", "note"};
    QFont bold("DejaVu Sans", 10);
    bold.setBold(true);
    p.setFont(bold);
    const int h = p.fontMetrics().height() + 6;
    for (int i = 0; i < 6; ++i)
        p.drawText(kMargin + 20 + columns[i], c.y() + h - 8, heads[i]);
    c.gap(h);
    p.drawLine(kMargin + 20, c.y(), width - kMargin, c.y());
    p.setFont(QFont("DejaVu Sans", 10));
    for (const Finding& f : r.findings) {
        const auto crads = suggestedCRads(f);
        const QString cells[] = {QString::number(f.id),           colonSegmentName(f.segment),
                                 findingTypeName(f.type),         sizeText(f),
                                 crads ? cradsName(*crads) : "-", q(f.note).left(40)};
        for (int i = 0; i < 6; ++i)
            p.drawText(kMargin + 20 + columns[i], c.y() + h - 6, cells[i]);
        c.gap(h);
    }
}

void drawCoverage(PageCursor& c, const ReportData& r) {
    c.gap(20);
    c.line("Coverage of the reading", 12, true);
    if (!r.coverage) {
        c.line("No reading recorded for this study (no reading.json).", 10, false, 20);
        return;
    }
    const ReadingCoverage& v = *r.coverage;
    c.line(QString("Colon wall seen: %1 %  (forward pass %2 %, backward pass %3 %, both %4 %)")
               .arg(100.0 * v.seen, 0, 'f', 1)
               .arg(100.0 * v.forward, 0, 'f', 1)
               .arg(100.0 * v.backward, 0, 'f', 1)
               .arg(100.0 * v.both, 0, 'f', 1),
           10, false, 20);
    if (v.wallAreaMm2 > 0)
        c.line(QString("of %1 cm2 of wall; updated %2")
                   .arg(v.wallAreaMm2 / 100.0, 0, 'f', 0)
                   .arg(q(v.updated)),
               9, false, 20);
}

void drawFindingPage(QPainter& p, int width, const Finding& f, const FindingSnapshots& s) {
    PageCursor c(p, width);
    const auto crads = suggestedCRads(f);
    c.line(QString("Finding %1: %2, %3, %4%5")
               .arg(f.id)
               .arg(findingTypeName(f.type), colonSegmentName(f.segment), sizeText(f),
                    crads ? QString(", ") + cradsName(*crads) : QString()),
           14, true);
    if (!f.note.empty())
        c.line(q(f.note), 10);
    c.line(QString("position %1, %2, %3 mm")
               .arg(f.positionMm[0], 0, 'f', 1)
               .arg(f.positionMm[1], 0, 'f', 1)
               .arg(f.positionMm[2], 0, 'f', 1),
           9);
    c.gap(10);
    const int usable = width - 2 * kMargin;
    const int big = usable * 2 / 3;
    p.drawImage(QRect(kMargin + (usable - big) / 2, c.y(), big, big), toQImage(s.endoscopic));
    c.gap(big + 20);
    const int small = (usable - 40) / 3;
    const RgbImage* slices[3] = {&s.axial, &s.coronal, &s.sagittal};
    const char* names[3] = {"axial", "coronal", "sagittal"};
    for (int i = 0; i < 3; ++i) {
        const int x = kMargin + i * (small + 20);
        p.drawImage(QRect(x, c.y(), small, small), toQImage(*slices[i]));
        p.setFont(QFont("DejaVu Sans", 9));
        p.drawText(x, c.y() + small + 30, names[i]);
    }
}

} // namespace

void ReportPdf::write(const ReportData& report, const std::string& path) {
    const std::string tmp = temporaryPathBeside(path);
    {
        QPdfWriter writer(q(tmp));
        writer.setResolution(kDpi);
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        writer.setTitle("CT colonography report");
        writer.setCreator("wvc");
        QPainter painter;
        if (!painter.begin(&writer))
            throw IoError("cannot write " + path + ": the PDF could not be started");
        const int width = writer.width();
        PageCursor cursor(painter, width);
        drawHeader(painter, cursor, report);
        drawFindingsTable(painter, cursor, report, width);
        drawCoverage(cursor, report);
        for (std::size_t i = 0; i < report.findings.size(); ++i) {
            writer.newPage();
            drawFindingPage(painter, width, report.findings[i], report.images.at(i));
        }
        if (!painter.end()) {
            QFile::remove(q(tmp));
            throw IoError("cannot write " + path);
        }
    }
    if (!QFile::exists(q(tmp)))
        throw IoError("cannot write " + path);
    commitAtomically(tmp, path);
}

} // namespace wvc
