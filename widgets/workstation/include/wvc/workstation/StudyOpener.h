#pragma once
/// @file StudyOpener.h
/// @brief Opens a study folder at once, or prepares a scan into one in the background with
/// progress per stage and cancellation, keeping the window responsive.

#include "wvc/study/Study.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

namespace wvc {

/// @brief Runs wvc::prepareStudy (or StudyFolder::read) on a worker thread. Signals arrive on
/// the thread that owns the opener (the UI thread). One open at a time.
class StudyOpener : public QObject {
    Q_OBJECT
public:
    explicit StudyOpener(QObject* parent = nullptr);
    ~StudyOpener() override;

    /// A study folder is read; anything else is taken as a scan and prepared into
    /// studyFolderFor(path, series) (reused when it already holds a study of that scan).
    /// `series`: VolumeReadOptions::dicomSeries for a DICOM folder (empty: most slices).
    void open(const QString& path, const QString& series = QString());
    void cancel();
    bool isBusy() const { return watcher_.isRunning(); }
    /// Where a scan's study folder goes: "<scan>.wvc-study" beside it when that folder is
    /// writable, else under the user's application data; a chosen series gets its own
    /// ("<scan>.series-<hash>.wvc-study").
    static QString studyFolderFor(const QString& scanPath, const QString& series = QString());

signals:
    /// Stage name ("load", "segment", ...), its number 1..5 and the fraction within it.
    void progress(const QString& stage, int stageIndex, double fraction);
    void opened(std::shared_ptr<const wvc::Study> study, const QString& folder);
    void failed(const QString& message);
    void cancelled();

private:
    struct Outcome {
        std::shared_ptr<const Study> study;
        QString folder;
        QString error;
        bool cancelled = false;
    };
    Outcome run(const QString& path, const QString& series);
    void finish();

    QFutureWatcher<Outcome> watcher_;
    std::atomic<bool> cancel_{false};
};

} // namespace wvc
