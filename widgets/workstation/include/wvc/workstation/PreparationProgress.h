#pragma once
/// @file PreparationProgress.h
/// @brief The progress dialog of a study's preparation (five stages), with its Cancel.

#include <QObject>
#include <QString>

class QProgressDialog;
class QWidget;

namespace wvc {

/// @brief Shows the window-modal "Preparing the study" dialog from the first progress report
/// until close(): the stage in the preparation's words, and Cancel (a click or Escape; an
/// Enter left over from the folder dialog does not cancel). It stays up while the study is
/// written and its scenes are built, so no moment shows neither.
class PreparationProgress : public QObject {
    Q_OBJECT
public:
    explicit PreparationProgress(QWidget* window);
    ~PreparationProgress() override;

    /// Stage `index` (1..5) named `stage` is `fraction` done, preparing `path`.
    void update(const QString& path, const QString& stage, int index, double fraction);
    /// Replaces the text (the dialog must be up).
    void setText(const QString& text);
    /// Closes the dialog (if up).
    void close();
    bool isOpen() const { return dialog_ != nullptr; }

signals:
    void cancelled();

private:
    void create();

    QWidget* window_;
    QProgressDialog* dialog_ = nullptr;
};

} // namespace wvc
