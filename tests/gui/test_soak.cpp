// Soak: 200 expand/cancel cycles in the explorer thread, then 100 windows
// opened on a scene and closed. No crash, no hang (every wait is bounded),
// and resident memory stays within a stated bound of the first cycle's.
#include <QtTest>

#include <QTemporaryDir>

#include <memory>

#include "ExplorerWorker.h"
#include "IsolatedSettings.h"
#include "MainWindow.h"
#include "MinimaTreeModel.h"

using namespace mex;

namespace {

/// Resident memory of this process in kB (VmRSS of /proc/self/status), -1 if unknown.
long residentKb() {
    QFile f("/proc/self/status");
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return -1;
    for (const QByteArray& line : f.readAll().split('\n'))
        if (line.startsWith("VmRSS:"))
            return line.mid(6).trimmed().split(' ').front().toLong();
    return -1;
}

}  // namespace

class TestSoak : public QObject {
    Q_OBJECT
  private:
    QTemporaryDir dir_;

  private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        test::isolateSettings(dir_, "test_soak");
        test::isolateRecovery(dir_, "no");
    }

    void expandCancelThenOpenCloseStayBounded() {
        QElapsedTimer clock;
        clock.start();
        long afterFirst = -1;
        {
            MainWindow w;
            QVERIFY(w.openScene(MEX_SOURCE_DIR "/scenes/crossing_disks.yaml"));
            QSignalSpy finished(w.worker(), &ExplorerWorker::finished);
            for (int i = 0; i < 200; ++i) {
                // Root and its children in turn, cancelled at once or a few ms in.
                const int id = i % std::max(1, w.minimaModel()->nodeCount());
                QVERIFY2(w.expandNode(id), qPrintable(QString("cycle %1").arg(i)));
                if (i % 4)
                    QTest::qWait(i % 4);
                w.cancelExpansion();
                // Counted first: an expansion that ends at once (a top-level
                // child, listed by a root expansion's first search) finishes
                // during the qWait above, and wait() would wait for another.
                QVERIFY2(finished.count() == i + 1 || finished.wait(10000),
                         qPrintable(QString("cycle %1 did not finish").arg(i)));
                QCOMPARE(finished.count(), i + 1);
                QVERIFY(!w.worker()->isBusy());
                if (i == 0)
                    afterFirst = residentKb();
            }
        }
        const long afterExpand = residentKb();
        const QString scenes[] = {MEX_SOURCE_DIR "/scenes/crossing_disks.yaml",
                                  MEX_SOURCE_DIR "/scenes/three_spheres.yaml"};
        long afterFirstOpen = -1;
        for (int i = 0; i < 100; ++i) {
            auto w = std::make_unique<MainWindow>();
            QVERIFY(w->openScene(scenes[i % 2]));
            QCOMPARE(w->minimaModel()->nodeCount(), 1);
            w->close();
            w.reset();
            QCoreApplication::processEvents();
            if (i == 0)
                afterFirstOpen = residentKb();
        }
        const long atEnd = residentKb();
        qInfo(
            "VmRSS kB: after first expand/cancel %ld, after 200: %ld; after first open/close "
            "%ld, after 100: %ld; %lld ms",
            afterFirst, afterExpand, afterFirstOpen, atEnd,
            static_cast<long long>(clock.elapsed()));
        QVERIFY(afterFirst > 0 && atEnd > 0);
        // Measured (offscreen, Release, Qt 5.15): 49.4 MB after the first
        // cycle, 51.2 MB after 200 expand/cancel cycles (the roadmaps keep
        // their samples), 52.7 MB after 100 open/close cycles; about 2 s in
        // all. Bound: +16 MB over the first cycle, five times what was seen;
        // a window or explorer leaked per cycle would pass it.
#if defined(__SANITIZE_ADDRESS__)
        // AddressSanitizer keeps freed blocks in its quarantine (up to 256 MB)
        // to catch use after free, so resident memory grows without a leak;
        // the bound means nothing there, and LeakSanitizer checks leaks at exit.
        qInfo("ASan build: resident-memory bound not applied (%ld kB over the first cycle)",
              atEnd - afterFirst);
#else
        const long boundKb = 16 * 1024;
        QVERIFY2(afterExpand - afterFirst < boundKb, "expand/cancel cycles grew memory by 16 MB");
        QVERIFY2(atEnd - afterFirst < boundKb, "open/close cycles grew memory by 16 MB");
#endif
    }
};

QTEST_MAIN(TestSoak)
#include "test_soak.moc"
