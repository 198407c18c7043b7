// End to end, as a user would: open crossing disks, expand the root with
// Enter, wait for both minima, click one, see its ribbon, play it, export,
// cancel with Esc, and close the window during an expansion. The window's
// picture is kept as an artifact (build/artifacts/end_to_end.png).
#include <QtTest>

#include <QAction>
#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>

#include "ConvergenceChart.h"
#include "ExplorerWorker.h"
#include "IsolatedSettings.h"
#include "MainWindow.h"
#include "MinimaTreeModel.h"
#include "MinimaTreeView.h"
#include "PixelProbe.h"
#include "PlaybackBar.h"
#include "SceneView.h"
#include "io/Session.h"

using namespace mex;

class TestEndToEnd : public QObject {
    Q_OBJECT
  private:
    QTemporaryDir dir_;

    static QPoint rowCentre(MainWindow& w, int id) {
        return w.minimaView()->visualRect(w.minimaView()->viewIndexOf(id)).center();
    }
    static void clickRow(MainWindow& w, int id) {
        QTest::mouseClick(w.minimaView()->viewport(), Qt::LeftButton, {}, rowCentre(w, id));
    }

  private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        test::isolateSettings(dir_, "test_end_to_end");
    }

    void exploreSelectPlayAndExport() {
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openScene(MEX_SOURCE_DIR "/scenes/crossing_disks.yaml"));

        // Enter on the root expands it in the worker.
        clickRow(w, 0);
        QCOMPARE(w.selectedMinimum(), 0);
        w.minimaView()->setFocus();
        QSignalSpy finished(w.worker(), &ExplorerWorker::finished);
        QTest::keyClick(w.minimaView(), Qt::Key_Return);
        QVERIFY(w.worker()->isBusy());
        QTest::keyClick(w.minimaView(), Qt::Key_Return);  // refused, not queued
        QVERIFY(w.logView()->toPlainText().contains("already running"));
        QTRY_VERIFY_WITH_TIMEOUT(w.minimaModel()->children(0).size() >= 2, 60000);
        QTRY_VERIFY(!w.worker()->isBusy());
        QCOMPARE(finished.count(), 1);
        QCOMPARE(w.minimaModel()->children(0).size(), size_t(2));
        // The convergence dock drew the expansion: one level-1 curve, two minima.
        auto* chart = w.findChild<ConvergenceChart*>("convergenceChart");
        QVERIFY(chart);
        QCOMPARE(int(chart->curves().size()), 1);
        QCOMPARE(chart->curves()[0].colorIndex, 0);
        QCOMPARE(chart->curves()[0].minima.back().second, 2);
        QVERIFY(!chart->isRunning());

        // Click the second minimum: ribbon, sibling and playback follow.
        clickRow(w, 2);
        QCOMPARE(w.selectedMinimum(), 2);
        QCOMPARE(w.sceneView()->builder().ribbonCount(), 2);
        QVERIFY(w.playbackBar()->isEnabled());
        SceneView* view = w.sceneView();
        // Hide the ribbon (View > Selected Ribbon): its lines, drawn in each
        // robot's colour, and its time ticks leave the picture; shown again,
        // they come back as they were.
        const QImage image = view->screenshot();
        QAction* ribbon = w.findChild<QAction*>("ribbonAction");
        QVERIFY(ribbon);
        ribbon->trigger();
        const QImage hidden = view->screenshot();
        ribbon->trigger();
        const QImage again = view->screenshot();
        QCOMPARE(image.size(), hidden.size());
        int changed = 0, changedBack = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                changed += image.pixel(x, y) != hidden.pixel(x, y);
                changedBack += image.pixel(x, y) != again.pixel(x, y);
            }
        QVERIFY2(changed > 300, qPrintable(QString::number(changed)));
        QCOMPARE(changedBack, 0);

        // The roadmap the minima were found in, shown on request.
        QVERIFY(!w.overlay().roadmapShown());
        QAction* roadmap = w.findChild<QAction*>("roadmapAction");
        QVERIFY(roadmap);
        roadmap->trigger();
        QVERIFY(w.overlay().roadmapShown());
        QDir().mkpath(MEX_ARTIFACTS_DIR);
        QVERIFY(w.saveScreenshot(QStringLiteral(MEX_ARTIFACTS_DIR "/end_to_end_roadmap.png")));
        roadmap->trigger();
        QVERIFY(!w.overlay().roadmapShown());
        // The scene went to the recent files.
        QVERIFY(QSettings().value("files/recent").toStringList().contains(w.scenePath()));

        // Play: the robots move along the path.
        const osg::Vec3d before = view->builder().robotNode(0)->getMatrix().getTrans();
        QTest::mouseClick(w.playbackBar()->findChild<QToolButton*>("playButton"), Qt::LeftButton);
        QVERIFY(w.playbackBar()->isPlaying());
        QTRY_VERIFY(w.playbackBar()->position() > 0.3);
        w.playbackBar()->pause();
        const osg::Vec3d after = view->builder().robotNode(0)->getMatrix().getTrans();
        QVERIFY((after - before).length() > 0.1);

        // Exports.
        const QString json = dir_.filePath("minima.json"), csv = dir_.filePath("p1.csv");
        QString error;
        QVERIFY2(w.exportMinima(json, &error), qPrintable(error));
        QFile jf(json);
        QVERIFY(jf.open(QIODevice::ReadOnly));
        QVERIFY(jf.readAll().contains("\"waypoints\""));
        QVERIFY2(w.exportPath(2, csv, &error), qPrintable(error));
        QFile cf(csv);
        QVERIFY(cf.open(QIODevice::ReadOnly));
        const QStringList rows = QString::fromUtf8(cf.readAll()).trimmed().split('\n');
        QCOMPARE(rows.front(), QString("t,disk1.0,disk2.0"));
        QCOMPARE(rows.size(), static_cast<int>(w.minimaModel()->record(2).path.size()) + 1);
        QVERIFY(rows.last().startsWith("1,"));

        // Delete in the tree hides the first minimum: its row and its ribbon
        // go; Edit > Undo brings both back.
        clickRow(w, 1);
        w.minimaView()->setFocus();
        QTest::keyClick(w.minimaView(), Qt::Key_Delete);
        QVERIFY(w.minimaModel()->isHidden(1));
        QVERIFY(!w.minimaView()->viewIndexOf(1).isValid());
        QVERIFY(w.selectedMinimum() != 1);
        clickRow(w, 2);
        QCOMPARE(w.sceneView()->builder().ribbonCount(), 1);  // no sibling drawn
        QCOMPARE(w.treeUndoStack()->count(), 1);
        QAction* undo = w.findChild<QAction*>("undoAction");
        QVERIFY(undo && undo->isEnabled());
        undo->trigger();
        QVERIFY(!w.minimaModel()->isHidden(1));
        clickRow(w, 2);
        QCOMPARE(w.sceneView()->builder().ribbonCount(), 2);

        // The artifact: the whole window, mid-playback.
        w.playbackBar()->setPosition(0.5);
        QTest::qWait(100);
        QDir().mkpath(MEX_ARTIFACTS_DIR);
        const QString artifact = QStringLiteral(MEX_ARTIFACTS_DIR "/end_to_end.png");
        QVERIFY(w.grab().save(artifact, "PNG"));
        QVERIFY(w.saveScreenshot(QStringLiteral(MEX_ARTIFACTS_DIR "/end_to_end_view.png")));
        QVERIFY(!QImage(artifact).isNull());
    }

    void bundleBudgetPerLevelAndItsSwitch() {
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        // The tee as it shipped until 24 Dec 2026, with budgets per level.
        QVERIFY(w.openScene(MEX_TEST_DATA "/solovey_tee_level_budgets.yaml"));
        auto* perLevel = w.findChild<QCheckBox*>("levelSamplesBox");
        auto* samples = w.findChild<QDoubleSpinBox*>("budgetSamplesBox");
        QVERIFY(perLevel && samples);
        QVERIFY(perLevel->isChecked());
        QCOMPARE(samples->value(), 20000);
        // Bundle '123' spends 5000 samples on its one-disk base level.
        QSignalSpy finished(w.worker(), &ExplorerWorker::finished);
        QVERIFY(w.expandNode(0));
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.last().at(1).value<ExpansionResult>().samples, 5000L);
        // Unchecked, the panel's budget applies on every level.
        perLevel->setChecked(false);
        samples->setValue(700);
        QVERIFY(w.expandNode(0));
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.last().at(1).value<ExpansionResult>().samples, 700L);
    }

    void aMinimumTakenOutLeavesTheWindowsTree() {
        // The crossing manipulators, seed 1 (10 of seeds 1-12 do, all but 2
        // and 3, by `explore --auto --json`, since early searches follow the
        // lifted minimum): the full level lists two minima that then converge
        // into one class, and the expansion takes one out
        // (ExpansionResult::joined; over seeds, test_joined_minima). The
        // window drops its row, says so, and its tree stays the explorer's.
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openScene(MEX_SOURCE_DIR "/scenes/manipulators_crossing.yaml"));
        auto* seed = w.findChild<QDoubleSpinBox*>("seedBox");
        QVERIFY(seed);
        seed->setValue(1);
        QSignalSpy finished(w.worker(), &ExplorerWorker::finished);
        QVERIFY(w.expandToFull(0));
        QTRY_VERIFY_WITH_TIMEOUT(!w.isExpandingToFull() && !w.worker()->isBusy(), 120000);
        std::vector<ExpansionResult::Joined> joined;
        for (const QList<QVariant>& args : finished) {
            const auto r = args.at(1).value<ExpansionResult>();
            joined.insert(joined.end(), r.joined.begin(), r.joined.end());
        }
        QVERIFY2(!joined.empty(), "seed 1 takes no minimum out now: choose a seed that does");
        const MinimaTreeModel& model = *w.minimaModel();
        for (const ExpansionResult::Joined& j : joined) {
            QVERIFY(!model.hasNode(j.id));
            QVERIFY(model.hasNode(j.into));
            QCOMPARE(model.record(j.id).joined, j.into);
            QVERIFY(!w.minimaView()->viewIndexOf(j.id).isValid());
        }
        QVERIFY(w.logView()->toPlainText().contains("took out"));
        Session s;
        QVERIFY(w.worker()->session(&s));
        QCOMPARE(int(s.nodes.size()), model.nodeCount());
        for (const MinimumNode& n : s.nodes) {
            QCOMPARE(model.hasNode(n.id), n.joined < 0);
            if (n.joined < 0)
                QCOMPARE(model.children(n.id), n.children);
        }
        QCOMPARE(model.minimaCount(), int(s.nodes.size() - joined.size()) - 1);
    }

    void escapeCancelsAndClosingDuringAnExpansionIsClean() {
        auto* w = new MainWindow;
        w->setErrorDialogsEnabled(false);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w));
        QVERIFY(w->openScene(MEX_SOURCE_DIR "/scenes/crossing_disks.yaml"));
        // A budget no test waits for.
        auto* samples = w->findChild<QDoubleSpinBox*>("budgetSamplesBox");
        QVERIFY(samples);
        samples->setValue(1000000000);
        QSignalSpy finished(w->worker(), &ExplorerWorker::finished);
        QVERIFY(w->expandNode(0));
        QTest::qWait(300);
        QVERIFY(w->worker()->isBusy());
        QDir().mkpath(MEX_ARTIFACTS_DIR);
        QVERIFY(w->grab().save(QStringLiteral(MEX_ARTIFACTS_DIR "/end_to_end_expanding.png")));
        // Esc is a window shortcut: it needs the window to be the active one
        // (Xvfb has no window manager to make it so).
        QApplication::setActiveWindow(w);
        QCOMPARE(QApplication::activeWindow(), w);
        QTest::keyClick(w, Qt::Key_Escape);
        QVERIFY(finished.wait(2000));
        QCOMPARE(finished.last().at(1).value<ExpansionResult>().status,
                 ExpansionResult::Status::Cancelled);
        QVERIFY(w->logView()->toPlainText().contains("cancelled"));

        QVERIFY(w->expandNode(0));
        QTest::qWait(200);
        QThread* thread = w->worker()->thread();
        QVERIFY(thread->isRunning());
        // The first search may have listed minima by now (unsaved work): the
        // window asks before it closes, and is told to discard them.
        const bool listed = w->minimaModel()->nodeCount() > 1;
        int asked = 0;
        w->setUnsavedWorkQuestion([&](const QString&) {
            ++asked;
            return MainWindow::UnsavedChoice::Discard;
        });
        QElapsedTimer clock;
        clock.start();
        w->close();
        delete w;
        QVERIFY2(clock.elapsed() < 2000, qPrintable(QString::number(clock.elapsed())));
        QCOMPARE(asked, listed ? 1 : 0);
    }
};

QTEST_MAIN(TestEndToEnd)
#include "test_end_to_end.moc"
