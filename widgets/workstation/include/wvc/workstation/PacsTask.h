#pragma once
/// @file PacsTask.h
/// @brief One PACS operation (echo, query, retrieve, store) on a worker thread, with
/// progress and cancel; its outcome arrives as a signal on the thread that owns the task.

#include "wvc/core/Progress.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <functional>

namespace wvc {

/// @brief Runs a job that talks to a PACS off the UI thread. One job at a time.
class PacsTask : public QObject {
    Q_OBJECT
public:
    /// The job: does its work (results go where it captured them), polls progress.cancel,
    /// reports progress through it; throws wvc::Error (its message is shown) on failure.
    using Job = std::function<void(const Progress&)>;

    explicit PacsTask(QObject* parent = nullptr);
    ~PacsTask() override;

    /// Starts `job`; false when one is still running.
    bool start(Job job);
    void cancel();
    bool isRunning() const { return watcher_.isRunning(); }

signals:
    /// Fraction 0..1 of the running job (as it reports it).
    void progressed(double fraction);
    void succeeded();
    /// One sentence: what went wrong (never a patient name: the PACS errors name UIDs).
    void failed(const QString& message);
    void cancelled();

private:
    /// @brief How the job ended.
    struct Outcome {
        QString error;
        bool cancelled = false;
    };
    void finish();

    QFutureWatcher<Outcome> watcher_;
    std::atomic<bool> cancel_{false};
};

} // namespace wvc
