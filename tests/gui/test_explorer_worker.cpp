// The explorer thread: the GUI thread keeps running during an expansion,
// cancel returns within 100 ms, a second expansion is refused, and closing
// during an expansion joins the thread cleanly.
#include <QtTest>
#include <map>

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTimer>

#include "ExplorerWorker.h"
#include "TestUtil.h"
#include "bundle/FiberBundle.h"

using namespace mex;

class TestExplorerWorker : public QObject {
    Q_OBJECT
  private:
    std::shared_ptr<const Scene> scene_;
    std::shared_ptr<const FiberBundle> bundle_;

    /// Parameters of an expansion that runs until cancelled (far more
    /// samples than a test waits for).
    ExplorerParams endless() const {
        ExplorerParams p = scene_->params;
        p.budgetSamples = 1000000000;
        return p;
    }

  private slots:
    void initTestCase() {
        Diagnostics d;
        scene_ = std::make_shared<const Scene>(
            loadScene(test::sourcePath("scenes/crossing_disks.yaml"), d));
        bundle_ = FiberBundle::build(*scene_, scene_->bundles.front(), d);
        QVERIFY(bundle_);
    }

    void runsOnItsOwnThreadAndReportsMinima() {
        ExplorerWorker worker;
        QVERIFY(worker.thread() != QThread::currentThread());
        QSignalSpy minima(&worker, &ExplorerWorker::minimumFound);
        QSignalSpy finished(&worker, &ExplorerWorker::finished);
        QSignalSpy roadmap(&worker, &ExplorerWorker::roadmapGrown);
        worker.setExplorer(scene_, bundle_, scene_->params);  // a 300-sample budget
        QVERIFY(worker.expand(0, scene_->params));
        QVERIFY(worker.isBusy());
        QVERIFY(finished.wait(60000));
        QVERIFY(!worker.isBusy());
        const auto result = finished.last().at(1).value<ExpansionResult>();
        QCOMPARE(result.status, ExpansionResult::Status::Found);
        QCOMPARE(minima.count(), static_cast<int>(result.added.size()));
        QCOMPARE(minima.count(), 2);  // the scene's expected count
        QCOMPARE(roadmap.count(), 1);
        QVERIFY(!roadmap.last().at(0).value<RoadmapSnapshot>().vertices.empty());
        QString error;
        const std::string json = worker.treeJson(&error);
        QVERIFY2(json.find("\"nodes\"") != std::string::npos, json.c_str());
    }

    void guiKeepsRunningAndCancelIsFast() {
        ExplorerWorker worker;
        worker.setExplorer(scene_, bundle_, endless());
        QSignalSpy progress(&worker, &ExplorerWorker::progress);
        QSignalSpy finished(&worker, &ExplorerWorker::finished);
        int ticks = 0;
        QTimer timer;
        connect(&timer, &QTimer::timeout, [&] { ++ticks; });
        timer.start(10);
        QVERIFY(worker.expand(0, endless()));
        QTest::qWait(500);
        // The expansion has no budget: it is still running, and yet the
        // event loop ran the timer and delivered progress.
        QVERIFY(worker.isBusy());
        QVERIFY2(ticks >= 10, qPrintable(QString::number(ticks)));
        QVERIFY(progress.count() >= 2);
        QVERIFY(progress.last().at(0).value<ExplorerProgress>().samples > 0);

        QElapsedTimer clock;
        clock.start();
        worker.cancel();
        QVERIFY(finished.wait(1000));
        const qint64 ms = clock.elapsed();
        QVERIFY2(ms < 100, qPrintable(QString("cancel took %1 ms").arg(ms)));
        QCOMPARE(finished.last().at(1).value<ExpansionResult>().status,
                 ExpansionResult::Status::Cancelled);
    }

    void secondExpansionIsRefused() {
        ExplorerWorker worker;
        worker.setExplorer(scene_, bundle_, endless());
        QSignalSpy refused(&worker, &ExplorerWorker::refused);
        QSignalSpy started(&worker, &ExplorerWorker::started);
        QSignalSpy finished(&worker, &ExplorerWorker::finished);
        QVERIFY(worker.expand(0, endless()));
        QVERIFY(!worker.expand(0, endless()));
        QCOMPARE(refused.count(), 1);
        QVERIFY(refused.last().at(0).toString().contains("already running"));
        worker.cancel();
        QVERIFY(finished.wait(5000));
        QTest::qWait(50);
        QCOMPARE(started.count(), 1);
        QCOMPARE(finished.count(), 1);
        // Idle again: the next one is taken.
        QVERIFY(worker.expand(0, endless()));
        worker.cancel();
        QVERIFY(finished.wait(5000));
    }

    void destroyingDuringAnExpansionJoinsTheThread() {
        QElapsedTimer clock;
        QThread* thread = nullptr;
        {
            ExplorerWorker worker;
            thread = worker.thread();
            worker.setExplorer(scene_, bundle_, endless());
            QVERIFY(worker.expand(0, endless()));
            QTest::qWait(200);
            QVERIFY(worker.isBusy());
            QVERIFY(thread->isRunning());
            clock.start();
        }
        QVERIFY2(clock.elapsed() < 1000, qPrintable(QString::number(clock.elapsed())));
    }

    void theWindowsCopyOfANodeFollowsItsExpansions() {
        ExplorerWorker worker;
        worker.setExplorer(scene_, bundle_, scene_->params);
        QSignalSpy updated(&worker, &ExplorerWorker::nodeUpdated);
        QSignalSpy minima(&worker, &ExplorerWorker::minimumFound);
        QSignalSpy finished(&worker, &ExplorerWorker::finished);
        QVERIFY(worker.expand(0, scene_->params));
        QVERIFY(finished.wait(60000));
        QVERIFY(updated.count() >= 1);
        // The root's latest copy; the minima that the expansion polished as
        // it ended come after it, each one found before and now shorter.
        std::map<int, double> found;
        for (const QList<QVariant>& m : minima) {
            const auto r = m.at(0).value<MinimumRecord>();
            found[r.id] = r.cost;
        }
        MinimumRecord root;
        root.id = -1;
        for (const QList<QVariant>& u : updated) {
            const auto r = u.at(0).value<MinimumRecord>();
            if (r.id == 0) {
                root = r;
                continue;
            }
            QVERIFY(found.count(r.id));
            QVERIFY(r.cost < found[r.id]);
        }
        QCOMPARE(root.id, 0);
        QCOMPARE(root.expansions, 1);
        QVERIFY(minima.count() >= 1);
        QVERIFY(minima.first().at(0).value<MinimumRecord>().samplesWhenFound > 0);
    }

    void eachRequestRunsWithTheParametersItCarries() {
        ExplorerWorker worker;
        worker.setExplorer(scene_, bundle_, scene_->params);  // a 300-sample budget
        QSignalSpy finished(&worker, &ExplorerWorker::finished);
        ExplorerParams fewer = scene_->params;
        fewer.budgetSamples = 40;
        QVERIFY(worker.expand(0, fewer));
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.last().at(1).value<ExpansionResult>().samples, 40L);
        // Another resolution than the levels were built with is refused, not ignored.
        ExplorerParams coarser = scene_->params;
        coarser.resolution *= 2;
        QVERIFY(worker.expand(0, coarser));
        QVERIFY(finished.wait(60000));
        const auto refused = finished.last().at(1).value<ExpansionResult>();
        QCOMPARE(refused.status, ExpansionResult::Status::Invalid);
        QVERIFY2(QString::fromStdString(refused.message).contains("resolution"),
                 refused.message.c_str());
    }

    void newExplorerDropsTheOldOnesResults() {
        ExplorerWorker worker;
        worker.setExplorer(scene_, bundle_, endless());
        QSignalSpy finished(&worker, &ExplorerWorker::finished);
        QVERIFY(worker.expand(0, endless()));
        QTest::qWait(100);
        worker.setExplorer(scene_, bundle_, scene_->params);  // cancels the running one
        QTRY_VERIFY_WITH_TIMEOUT(!worker.isBusy(), 2000);
        QCOMPARE(finished.count(), 0);
        QVERIFY(worker.expand(0, scene_->params));
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.last().at(1).value<ExpansionResult>().status,
                 ExpansionResult::Status::Found);
    }
};

QTEST_MAIN(TestExplorerWorker)
#include "test_explorer_worker.moc"
