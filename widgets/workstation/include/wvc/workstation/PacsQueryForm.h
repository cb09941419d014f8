#pragma once
/// @file PacsQueryForm.h
/// @brief The query form of File > Open from PACS: patient ID, name, study dates, modality.

#include "wvc/pacs/PacsRecords.h"

#include <QWidget>

class QCheckBox;
class QDateEdit;
class QLineEdit;

namespace wvc {

/// @brief Turns what the radiologist typed into a pacs::FindQuery.
class PacsQueryForm : public QWidget {
    Q_OBJECT
public:
    explicit PacsQueryForm(QWidget* parent = nullptr);
    pacs::FindQuery query() const;

signals:
    /// Enter in any field.
    void submitted();

private:
    QLineEdit* patientId_;
    QLineEdit* patientName_;
    QCheckBox* useDates_;
    QDateEdit* from_;
    QDateEdit* to_;
    QLineEdit* modality_;
};

} // namespace wvc
