#pragma once
/// @file CorrectionsPanel.h
/// @brief Study information and corrections: the study's facts and notes, the regions and
/// bridges preparation decided on (each a click away), and the correction tools.

#include "wvc/workstation/CorrectionsController.h"

#include <QWidget>

#include <glm/vec3.hpp>

class QComboBox;
class QLabel;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace wvc {

/// @brief The dock's content. Lists the regions (kept and dropped, with kind and volume)
/// and the bridges; clicking one asks to go there (goTo). Include / Exclude act on the
/// selected region, the click mode makes a click in a slice or the overview include,
/// exclude or add a waypoint, Undo steps back one edit.
class CorrectionsPanel : public QWidget {
    Q_OBJECT
public:
    explicit CorrectionsPanel(CorrectionsController* controller, QWidget* parent = nullptr);
    /// Refills the lists and the facts from the controller's study; `info` is the study's
    /// facts and notes (WorkstationWindow::studyInfoText).
    void showStudy(const QString& info);
    /// The list (tests): one top item "Regions", one "Bridges".
    QTreeWidget* list() const { return list_; }
    /// Says how long the last re-run took, or what failed.
    void showStatus(const QString& text);

signals:
    /// A region or bridge was clicked: look there (world mm).
    void goTo(const glm::dvec3& worldMm);

private:
    void fill();
    void onItemClicked(QTreeWidgetItem* item);
    int selectedRegion() const;
    void updateButtons();

    CorrectionsController* controller_;
    QLabel* facts_ = nullptr;
    QTreeWidget* list_ = nullptr;
    QComboBox* mode_ = nullptr;
    QPushButton* include_ = nullptr;
    QPushButton* exclude_ = nullptr;
    QPushButton* undo_ = nullptr;
    QLabel* status_ = nullptr;
};

} // namespace wvc
