#include "wvc/workstation/StudyOpener.h"

#include "wvc/core/Error.h"
#include "wvc/study/StudyFolder.h"
#include "wvc/study/StudyPreparation.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <QtConcurrent>

namespace wvc {

namespace {
const char* const kStages[] = {"load", "segment", "distance", "centerline", "surface"};

int stageIndexOf(const std::string& stage) {
    for (int i = 0; i < 5; ++i)
        if (stage == kStages[i])
            return i + 1;
    return 0;
}
} // namespace

StudyOpener::StudyOpener(QObject* parent) : QObject(parent) {
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &StudyOpener::finish);
}

StudyOpener::~StudyOpener() {
    cancel_ = true;
    watcher_.waitForFinished();
}

QString StudyOpener::studyFolderFor(const QString& scanPath, const QString& series) {
    const QFileInfo info(scanPath);
    const QString seriesPart =
        series.isEmpty()
            ? QString()
            : ".series-" + QString::fromLatin1(
                               QCryptographicHash::hash(series.toUtf8(), QCryptographicHash::Sha1)
                                   .toHex()
                                   .left(8));
    const QString beside = info.absoluteFilePath() + seriesPart + ".wvc-study";
    if (QFileInfo(info.absolutePath()).isWritable())
        return beside;
    const QByteArray hash =
        QCryptographicHash::hash(info.absoluteFilePath().toUtf8(), QCryptographicHash::Sha1)
            .toHex()
            .left(12);
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/studies/" +
           info.fileName() + seriesPart + "-" + QString::fromLatin1(hash);
}

void StudyOpener::open(const QString& path, const QString& series) {
    if (isBusy())
        return;
    cancel_ = false;
    watcher_.setFuture(QtConcurrent::run([this, path, series] { return run(path, series); }));
}

void StudyOpener::cancel() {
    cancel_ = true;
}

StudyOpener::Outcome StudyOpener::run(const QString& path, const QString& series) {
    Outcome out;
    try {
        const std::string input = QDir::cleanPath(path).toStdString();
        if (StudyFolder::exists(input)) {
            out.folder = path;
            out.study = std::make_shared<Study>(StudyFolder::read(input));
            return out;
        }
        const QString folder = studyFolderFor(path, series);
        out.folder = folder;
        if (StudyFolder::exists(folder.toStdString())) {
            out.study = std::make_shared<Study>(StudyFolder::read(folder.toStdString()));
            return out;
        }
        Progress progress;
        progress.cancel = &cancel_;
        progress.report = [this](const std::string& stage, double fraction) {
            const QString name = QString::fromStdString(stage);
            const int index = stageIndexOf(stage);
            QMetaObject::invokeMethod(
                this, [this, name, index, fraction] { emit this->progress(name, index, fraction); },
                Qt::QueuedConnection);
        };
        PreparationOptions options;
        options.dicomSeries = series.toStdString();
        Study study = prepareStudy(input, options, progress);
        progress.check();
        StudyFolder::write(folder.toStdString(), study);
        out.study = std::make_shared<Study>(std::move(study));
    } catch (const CancelledError&) {
        out.cancelled = true;
    } catch (const std::exception& e) {
        out.error = QString::fromStdString(e.what());
    }
    return out;
}

void StudyOpener::finish() {
    const Outcome out = watcher_.result();
    if (out.cancelled)
        emit cancelled();
    else if (!out.error.isEmpty())
        emit failed(out.error);
    else if (out.study)
        emit opened(out.study, out.folder);
}

} // namespace wvc
