#pragma once
/// @file PacsResultsTable.h
/// @brief The answers of a PACS query: one row per series with its study's patient and
/// date, its number, description, supine/prone and image count.

#include "wvc/pacs/PacsRecords.h"

#include <QTableWidget>

#include <optional>
#include <vector>

namespace wvc {

/// @brief A read-only table, one series selectable at a time.
class PacsResultsTable : public QTableWidget {
    Q_OBJECT
public:
    /// The columns, in order.
    enum Column { Patient, PatientId, Date, Study, Number, Series, Position, Images, Modality };

    explicit PacsResultsTable(QWidget* parent = nullptr);
    /// Shows the series of `studies` (series of other modalities than `modality` left out
    /// when it is not empty). Selects the first row.
    void showStudies(const std::vector<pacs::StudyRecord>& studies);
    /// The series of the selected row.
    std::optional<pacs::SeriesRecord> selectedSeries() const;
    /// The rows shown.
    const std::vector<pacs::SeriesRecord>& series() const { return series_; }

private:
    std::vector<pacs::SeriesRecord> series_;
};

} // namespace wvc
