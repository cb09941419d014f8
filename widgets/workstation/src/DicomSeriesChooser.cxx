#include "wvc/workstation/DicomSeriesChooser.h"

#include "wvc/core/Error.h"
#include "wvc/study/VolumeReader.h"

#include <QApplication>
#include <QInputDialog>

#include <vector>

namespace wvc {

std::optional<QString> DicomSeriesChooser::choose(const QString& folder, const Picker& pick) {
    std::vector<DicomSeriesInfo> series;
    try {
        QApplication::setOverrideCursor(Qt::WaitCursor);
        series = listDicomSeries(folder.toStdString());
        QApplication::restoreOverrideCursor();
    } catch (const Error&) {
        QApplication::restoreOverrideCursor();
        return QString(); // the preparation reports what is wrong with the folder
    }
    QStringList labels;
    std::vector<QString> selectors;
    int best = 0;
    long long bestFiles = -1;
    for (const DicomSeriesInfo& s : series) {
        if (s.modality != "CT")
            continue;
        if (s.files > bestFiles) {
            bestFiles = s.files;
            best = labels.size();
        }
        labels << QString::fromStdString(s.label);
        selectors.push_back(QString::fromStdString(s.selector));
    }
    if (labels.size() < 2)
        return QString();
    const int picked = pick(labels, best);
    if (picked < 0 || picked >= labels.size())
        return std::nullopt;
    return selectors[static_cast<std::size_t>(picked)];
}

DicomSeriesChooser::Picker DicomSeriesChooser::dialogPicker(QWidget* parent) {
    return [parent](const QStringList& labels, int defaultIndex) {
        bool ok = false;
        const QString item = QInputDialog::getItem(
            parent, QObject::tr("Choose a series"),
            QObject::tr("This folder holds %1 CT series (a colonography exam has a supine and a "
                        "prone one). Open:")
                .arg(labels.size()),
            labels, defaultIndex, false, &ok);
        return ok ? labels.indexOf(item) : -1;
    };
}

} // namespace wvc
