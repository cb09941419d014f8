#pragma once
/// @file FindingsController.h
/// @brief The open study's findings on the workstation: the store (STUDY/findings.json,
/// also changed by wvc-findings and wvc-server: the file is watched), the selection, the
/// ruler being measured and the 2D/3D correlation point, all drawn by every view.

#include "wvc/findings/FindingsStore.h"
#include "wvc/rendering/SceneMarks.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

class QFileSystemWatcher;

namespace wvc {

/// @brief Findings, ruler and focus of the open study. Every change emits changed().
class FindingsController : public QObject {
    Q_OBJECT
public:
    explicit FindingsController(QObject* parent = nullptr);
    ~FindingsController() override;

    /// Opens the findings of `studyDir` (empty: none). An unreadable findings.json is left as
    /// it is and reported by error(); nothing is saved until the study is opened again.
    void open(const QString& studyDir);
    bool isOpen() const { return store_ != nullptr; }
    QString error() const { return error_; }
    const std::vector<Finding>& findings() const;
    const Finding* find(int id) const;

    /// Adds `f` (a new id) and selects it; returns the id, 0 when no study is open.
    int add(const Finding& f);
    void update(const Finding& f);
    void remove(int id);
    bool undo();
    bool redo();
    QString undoText() const;
    QString redoText() const;

    int selected() const { return selected_; }
    void select(int id);

    /// The 2D/3D correlation point (slices centre on it), or none.
    std::optional<glm::dvec3> focus() const { return focus_; }
    void setFocus(std::optional<glm::dvec3> point);

    /// The ruler: its first point, then its second (a third click starts a new one).
    void addRulerPoint(const glm::dvec3& point);
    void clearRuler();
    std::optional<SceneRuler> ruler() const { return ruler_; }
    /// The complete ruler's length in mm (0 when there is none).
    double rulerLengthMm() const;

    /// What every view draws: the findings, the ruler and the focus.
    SceneMarks marks() const;

signals:
    void changed();
    /// Another program changed findings.json (wvc-findings, wvc-server's bookmarks).
    void changedOnDisk();

private:
    void watch();
    void onFileChanged();

    std::unique_ptr<FindingsStore> store_;
    QString error_;
    QString dir_;
    int selected_ = 0;
    std::optional<glm::dvec3> focus_;
    std::optional<SceneRuler> ruler_;
    QFileSystemWatcher* watcher_;
};

} // namespace wvc
