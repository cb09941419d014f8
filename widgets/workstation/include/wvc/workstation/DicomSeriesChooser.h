#pragma once
/// @file DicomSeriesChooser.h
/// @brief Asks which CT series to open when a DICOM folder holds several (a CT colonography
/// exam has a supine and a prone series).

#include <QString>
#include <QStringList>

#include <functional>
#include <optional>

class QWidget;

namespace wvc {

/// @brief Lists the CT series of a DICOM folder and lets the user pick one.
class DicomSeriesChooser {
public:
    /// Shows the labels, the default preselected; returns the index picked, or -1 to cancel.
    using Picker = std::function<int(const QStringList& labels, int defaultIndex)>;

    /// The VolumeReadOptions::dicomSeries selector for `folder`: empty when it holds fewer
    /// than two CT series (or cannot be scanned: the preparation then says why), the pick
    /// otherwise; no value when the user cancelled. The default is the series with the
    /// most files, which is what the reader takes when none is given.
    static std::optional<QString> choose(const QString& folder, const Picker& pick);
    /// The picker the workstation uses: a list dialog over `parent`.
    static Picker dialogPicker(QWidget* parent);
};

} // namespace wvc
