#pragma once
/// @file FindingsPanel.h
/// @brief The findings list of the workstation: every finding with its segment, type, size
/// and suggested C-RADS, the study's category, and the selected finding's editor.

#include <QDockWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace wvc {

class FindingsController;

/// @brief Lists FindingsController's findings; a click on a row selects the finding and
/// emits goTo(id). The editor below changes the selected one's type, segment, size (or takes
/// the ruler's length) and note; Remove, Undo and Redo act on the store.
class FindingsPanel : public QDockWidget {
    Q_OBJECT
public:
    FindingsPanel(FindingsController* findings, QWidget* parent = nullptr);

    QTableWidget* table() const { return table_; }
    /// The study's category as shown ("C-RADS C3: polyp, possibly advanced adenoma").
    QString categoryText() const;

signals:
    void goTo(int id);

private:
    void rebuild();
    void showSelected();
    void applyEdit();

    FindingsController* findings_;
    QTableWidget* table_;
    QLabel* category_;
    QComboBox* type_;
    QComboBox* segment_;
    QDoubleSpinBox* size_;
    QLineEdit* note_;
    QPushButton* useRuler_;
    QPushButton* remove_;
    QPushButton* undo_;
    QPushButton* redo_;
    bool updating_ = false;
};

} // namespace wvc
