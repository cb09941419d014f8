/// @file test_pacs_workstation.cxx
/// @brief File > Open from PACS and Send to PACS against a real Orthanc, as a radiologist
/// uses them: configure a node, query, see both series with their image counts and
/// position, retrieve with progress (and cancel), prepare and open; wrong AE titles said in
/// the dialog; nodes kept in QSettings. WVC_PACS_SCREENSHOT=PATH saves the query dialog.

#include "PacsTestSupport.h"

#include "wvc/pacs/SeriesCache.h"
#include "wvc/workstation/PacsDialog.h"
#include "wvc/workstation/PacsNodeDialog.h"
#include "wvc/workstation/PacsResultsTable.h"
#include "wvc/workstation/PacsSendDialog.h"
#include "wvc/workstation/PacsSettings.h"
#include "wvc/workstation/PacsTask.h"
#include "wvc/workstation/StudyViews.h"
#include "wvc/workstation/WorkstationWindow.h"

#include <QAction>
#include <QApplication>
#include <QLineEdit>
#include <QMenuBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>

#include <filesystem>

using namespace wvc;
namespace fs = std::filesystem;

namespace {
constexpr int kWaitMs = 60000;

PacsNodeEntry entryFor(const pacs::PacsNode& node, const QString& name) {
    PacsNodeEntry e;
    e.name = name;
    e.node = node;
    return e;
}
} // namespace

/// @brief The PACS dialogs in the order a radiologist meets them.
class PacsWorkstationTest : public QObject {
    Q_OBJECT
    std::string cache_;

private slots:
    void initTestCase() {
        QSettings::setDefaultFormat(QSettings::IniFormat);
        const std::string dir = test::makeScratchDir("pacs-workstation");
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope,
                           QString::fromStdString(dir + "/settings"));
        cache_ = dir + "/cache";
        ::setenv("WVC_PACS_CACHE", cache_.c_str(), 1);
        test::PacsWorld& w = test::pacsWorld();
        PacsSettings::setNodes({entryFor(w.orthanc->node(), "Test Orthanc")});
        PacsSettings::setCallingAeTitle("WVC");
        PacsSettings::setCurrentNode(0);
    }

    void nodesAreKeptInSettings() {
        const auto nodes = PacsSettings::nodes();
        QCOMPARE(int(nodes.size()), 1);
        QCOMPARE(nodes[0].name, QString("Test Orthanc"));
        QCOMPARE(nodes[0].node, test::pacsWorld().orthanc->node());
        PacsDialog dialog;
        QVERIFY(dialog.currentNode().has_value());
        QCOMPARE(dialog.currentNode()->node, test::pacsWorld().orthanc->node());
        PacsNodeDialog edit(nodes[0], "WVC", nullptr);
        QVERIFY(edit.problem().isEmpty());
        edit.findChild<QLineEdit*>("pacsNodeAeTitle")->setText("WAY-TOO-LONG-AE-TITLE");
        QVERIFY(edit.problem().contains("is not an AE title"));
    }

    void querySeesBothSeriesWithCountsAndPosition() {
        PacsDialog dialog;
        dialog.show();
        QSignalSpy done(&dialog, &PacsDialog::searchFinished);
        dialog.search();
        QVERIFY(done.wait(kWaitMs));
        QCOMPARE(done.takeFirst().at(0).toInt(), 2);
        PacsResultsTable* t = dialog.results();
        QCOMPARE(t->rowCount(), 2);
        for (int row = 0; row < 2; ++row) {
            QCOMPARE(t->item(row, PacsResultsTable::Patient)->text(), QString("WVC PHANTOM"));
            QCOMPARE(t->item(row, PacsResultsTable::Images)->text(), QString("90"));
            QCOMPARE(t->item(row, PacsResultsTable::Position)->text(), QString("supine"));
            QCOMPARE(t->item(row, PacsResultsTable::Modality)->text(), QString("CT"));
            QCOMPARE(t->item(row, PacsResultsTable::Number)->text(), QString::number(row + 1));
        }
        QCOMPARE(t->item(1, PacsResultsTable::Series)->text(), QString("wvc phantom small seed 2"));
        QVERIFY(dialog.message().contains("2 series in 1 study."));
        if (const char* shot = std::getenv("WVC_PACS_SCREENSHOT")) {
            t->selectRow(1);
            QTest::qWait(100);
            QVERIFY(dialog.grab().save(shot));
        }
    }

    void retrieveShowsProgressAndCanBeCancelled() {
        PacsDialog dialog;
        QSignalSpy done(&dialog, &PacsDialog::searchFinished);
        dialog.search();
        QVERIFY(done.wait(kWaitMs));
        dialog.results()->selectRow(0);
        auto* progress = dialog.findChild<QWidget*>("pacsProgress");
        QVERIFY(progress);
        QSignalSpy failed(&dialog, &PacsDialog::operationFailed);
        connect(
            dialog.findChild<PacsTask*>(), &PacsTask::progressed, &dialog,
            [&dialog](double f) {
                if (f > 0.05)
                    dialog.cancel();
            },
            Qt::QueuedConnection);
        dialog.retrieveSelected();
        QVERIFY(dialog.isBusy());
        QVERIFY(failed.wait(kWaitMs));
        QCOMPARE(failed.takeFirst().at(0).toString(), QString("cancelled"));
        QVERIFY(dialog.message().contains("nothing was kept"));
        QVERIFY(!pacs::SeriesCache(cache_).contains(test::pacsWorld().supineUid));
    }

    void wrongAeTitleIsSaidInTheDialog() {
        pacs::PacsNode wrong = test::pacsWorld().orthanc->node();
        wrong.aeTitle = "NOT-ORTHANC";
        PacsSettings::setNodes({entryFor(wrong, "Misconfigured")});
        PacsDialog dialog;
        QSignalSpy failed(&dialog, &PacsDialog::operationFailed);
        dialog.search();
        QVERIFY(failed.wait(kWaitMs));
        QVERIFY(dialog.message().contains("called AE title not recognized"));
        QVERIFY(!dialog.message().contains("PHANTOM"));
        PacsSettings::setNodes({entryFor(test::pacsWorld().orthanc->node(), "Test Orthanc")});
    }

    void openFromPacsRetrievesPreparesAndOpens() {
        QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
        WorkstationWindow window;
        window.show();
        QAction* open = nullptr;
        for (QAction* menu : window.menuBar()->actions())
            for (QAction* a : menu->menu() ? menu->menu()->actions() : QList<QAction*>{})
                if (a->text().remove('&') == "Open from PACS...")
                    open = a;
        QVERIFY(open);
        open->trigger();
        auto* dialog = window.findChild<PacsDialog*>();
        QVERIFY(dialog);
        QSignalSpy done(dialog, &PacsDialog::searchFinished);
        dialog->search();
        QVERIFY(done.wait(kWaitMs));
        dialog->results()->selectRow(1); // the second series of the study
        QSignalSpy opened(&window, &WorkstationWindow::studyOpened);
        dialog->retrieveSelected();
        QVERIFY(opened.wait(kWaitMs));
        const std::string folder = pacs::SeriesCache(cache_).folderFor(test::pacsWorld().secondUid);
        QVERIFY(pacs::SeriesCache(cache_).contains(test::pacsWorld().secondUid));
        QCOMPARE(int(test::filesIn(folder).size()), 91); // 90 images, the manifest
        QVERIFY(opened.takeFirst().at(0).toString().startsWith(QString::fromStdString(folder)));
        QVERIFY(window.views());
        QVERIFY(window.studyInfoText().contains("Prepared from " + QString::fromStdString(folder)));
        QVERIFY(window.views()->study().info.cameraCount > 10);
    }

    void sendToPacsStoresTheFiles() {
        const std::string dir = test::makeScratchDir("pacs-send");
        test::writePhantomSeries(dir + "/fifth", 5);
        QStringList files;
        for (const std::string& f : test::filesIn(dir + "/fifth"))
            files << QString::fromStdString(f);
        const std::string uid = test::dicomTag(test::filesIn(dir + "/fifth").front(), 0x20, 0x0e);
        PacsSendDialog dialog(files);
        QSignalSpy sent(&dialog, &PacsSendDialog::sent);
        dialog.start();
        QVERIFY(sent.wait(kWaitMs));
        QCOMPARE(sent.takeFirst().at(0).toInt(), 90);
        const std::string id = test::pacsWorld().orthanc->seriesId(uid);
        QVERIFY(!id.empty());
        QCOMPARE(int(test::pacsWorld().orthanc->instancesOf(id).size()), 90);
        test::pacsWorld().orthanc->rest().remove("/series/" + id);
    }

    void cleanupTestCase() { test::endPacsWorld(); }
};

int main(int argc, char** argv) {
    QApplication::setOrganizationName("wvc-test");
    QApplication::setApplicationName("test_pacs_workstation");
    QApplication app(argc, argv);
    PacsWorkstationTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_pacs_workstation.moc"
