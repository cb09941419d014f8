#pragma once
/// @file MissedRegionPanel.h
/// @brief The workstation's "Missed regions" panel: the unseen patches of the reading that
/// a 5 mm polyp could hide in, largest first, and the "Next missed region" action.

#include "wvc/reading/MissedRegions.h"

#include <QDockWidget>

#include <QElapsedTimer>
#include <memory>
#include <vector>

class QAction;
class QLabel;
class QTableWidget;

namespace wvc {

class StudyReading;

/// @brief A table of missed regions (area, smallest and largest diameter, the centerline
/// position they are looked at from, whether "next missed region" showed them already),
/// sorted by area. A double click asks to look at a row's region; nextAction() (key N) asks
/// for the next one. Refreshed from the reading on refresh(): while the fly-through plays at
/// most every few seconds, since finding the regions costs time on a large study.
class MissedRegionPanel : public QDockWidget {
    Q_OBJECT
public:
    explicit MissedRegionPanel(QWidget* parent = nullptr);

    /// The reading to list (nullptr: none).
    void setReading(StudyReading* reading);
    /// Lists the reading's regions again if its marks changed; while `playing` not more
    /// often than every few seconds.
    void refresh(bool playing = false);
    /// The regions listed now, in the table's order.
    const std::vector<MissedRegion>& regions() const { return regions_; }
    /// "Next missed region" (N): for the toolbar and the menu too.
    QAction* nextAction() const { return next_; }

signals:
    void nextRequested();
    /// A row was double-clicked.
    void regionChosen(const wvc::MissedRegion& region);

private:
    void fill();

    StudyReading* reading_ = nullptr;
    QLabel* summary_;
    QTableWidget* table_;
    QAction* next_;
    std::vector<MissedRegion> regions_;
    std::uint64_t listedGeneration_ = ~0ull;
    QElapsedTimer sinceRefresh_;
};

} // namespace wvc
