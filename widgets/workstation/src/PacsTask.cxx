#include "wvc/workstation/PacsTask.h"

#include "wvc/core/Error.h"

#include <QtConcurrent>

namespace wvc {

PacsTask::PacsTask(QObject* parent) : QObject(parent) {
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &PacsTask::finish);
}

PacsTask::~PacsTask() {
    cancel_ = true;
    watcher_.waitForFinished();
}

bool PacsTask::start(Job job) {
    if (isRunning())
        return false;
    cancel_ = false;
    watcher_.setFuture(QtConcurrent::run([this, job = std::move(job)] {
        Outcome out;
        Progress progress;
        progress.cancel = &cancel_;
        progress.report = [this](const std::string&, double fraction) {
            QMetaObject::invokeMethod(
                this, [this, fraction] { emit progressed(fraction); }, Qt::QueuedConnection);
        };
        try {
            job(progress);
            if (progress.cancelled())
                out.cancelled = true;
        } catch (const CancelledError&) {
            out.cancelled = true;
        } catch (const std::exception& e) {
            out.error = QString::fromStdString(e.what());
        }
        return out;
    }));
    return true;
}

void PacsTask::cancel() {
    cancel_ = true;
}

void PacsTask::finish() {
    const Outcome out = watcher_.result();
    if (out.cancelled)
        emit cancelled();
    else if (!out.error.isEmpty())
        emit failed(out.error);
    else
        emit succeeded();
}

} // namespace wvc
