// Playback: the bar's controls, the arc-length parametrisation, and in the
// window, robots standing at the path's configuration at the slider's time.
#include <QtTest>

#include <QSignalSpy>
#include <QSlider>

#include "ExplorerWorker.h"
#include "MainWindow.h"
#include "MinimaTreeModel.h"
#include "PlaybackBar.h"
#include "SceneView.h"
#include "TestUtil.h"
#include "spaces/PathInterpolator.h"

using namespace mex;

namespace {
/// Independent reference for crossing_disks (two R1-line components, one
/// flat space of two reals): Euclidean arc length, linear interpolation.
std::vector<double> referenceAt(const Path& path, double s) {
    std::vector<double> cum{0.0};
    for (size_t i = 1; i < path.size(); ++i) {
        double d = 0.0;
        for (size_t k = 0; k < path[i].size(); ++k)
            d += (path[i][k] - path[i - 1][k]) * (path[i][k] - path[i - 1][k]);
        cum.push_back(cum.back() + std::sqrt(d));
    }
    const double target = s * cum.back();
    for (size_t i = 1; i < path.size(); ++i)
        if (target <= cum[i] || i + 1 == path.size()) {
            const double seg = cum[i] - cum[i - 1];
            const double t = seg > 0 ? (target - cum[i - 1]) / seg : 0.0;
            std::vector<double> x(path[i].size());
            for (size_t k = 0; k < x.size(); ++k)
                x[k] = path[i - 1][k] + t * (path[i][k] - path[i - 1][k]);
            return x;
        }
    return path.front();
}
}  // namespace

class TestPlayback : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName("mex-tests");
        QCoreApplication::setApplicationName("test_playback");
    }

    void interpolatorIsArcLength() {
        Diagnostics d;
        const Scene scene = loadScene(test::sourcePath("scenes/crossing_disks.yaml"), d);
        auto bundle = FiberBundle::build(scene, scene.bundles.front(), d);
        const Level& level = bundle->levels().back();
        // Segment lengths 0.2 and 0.6.
        const Path path{{0.0, 0.0}, {0.12, 0.16}, {0.12, 0.76}};
        PathInterpolator p(scene, level, path);
        QCOMPARE(p.length(), 0.8);
        const std::vector<double> quarter = p.at(0.25);  // 0.2 along: the middle waypoint
        QCOMPARE(quarter[0], 0.12);
        QCOMPARE(quarter[1], 0.16);
        const std::vector<double> half = p.at(0.5);  // 0.4 along: a third into the second
        QVERIFY(std::abs(half[1] - 0.36) < 1e-9);
        const std::vector<double> fractions = p.waypointFractions();
        QCOMPARE(fractions.size(), size_t(3));
        QCOMPARE(fractions[1], 0.25);
        QCOMPARE(p.at(2.0), path.back());
    }

    void barPlaysStepsAndLoops() {
        PlaybackBar bar;
        QVERIFY(!bar.isEnabled());
        bar.setTrack(1.0, {0.0, 0.3, 1.0});
        QVERIFY(bar.isEnabled());
        QSignalSpy moved(&bar, &PlaybackBar::positionChanged);
        bar.stepForward();
        QCOMPARE(bar.position(), 0.3);
        bar.stepForward();
        QCOMPARE(bar.position(), 1.0);
        bar.stepBack();
        QCOMPARE(bar.position(), 0.3);
        bar.slider()->setValue(PlaybackBar::kSliderSteps / 2);
        QCOMPARE(bar.position(), 0.5);
        QCOMPARE(moved.last().at(0).toDouble(), 0.5);
        bar.setSpeed(8.0);
        QCOMPARE(bar.speed(), 8.0);
        bar.setLoop(false);
        bar.play();
        QVERIFY(bar.isPlaying());
        // At 8x a 1 s track ends in 1/16 s of the remaining half; without loop it stops at the end.
        QTRY_VERIFY_WITH_TIMEOUT(!bar.isPlaying(), 3000);
        QCOMPARE(bar.position(), 1.0);
        bar.setLoop(true);
        bar.play();  // from the start again
        QTest::qWait(400);
        QVERIFY(bar.isPlaying());
        QVERIFY(bar.position() < 1.0);
        bar.togglePlay();
        QVERIFY(!bar.isPlaying());
    }

    void aClickOnTheGrooveSeeksThere() {
        PlaybackBar bar;
        bar.resize(600, 40);
        bar.setTrack(1.0, {0.0, 1.0});
        bar.show();
        QVERIFY(QTest::qWaitForWindowExposed(&bar));
        QSlider* s = bar.slider();
        // Three quarters along the groove: the position jumps there, not one
        // page (a tenth) towards it.
        const QPoint at(s->width() * 3 / 4, s->height() / 2);
        QTest::mouseClick(s, Qt::LeftButton, Qt::NoModifier, at);
        QVERIFY2(std::abs(bar.position() - 0.75) < 0.05,
                 qPrintable(QString("position %1").arg(bar.position())));
    }

    void robotsStandWhereThePathIsAtTheSlider() {
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openScene(MEX_SOURCE_DIR "/scenes/crossing_disks.yaml"));
        QSignalSpy finished(w.worker(), &ExplorerWorker::finished);
        QVERIFY(w.expandNode(0));
        QVERIFY(finished.wait(60000));
        QVERIFY(w.minimaModel()->nodeCount() >= 3);
        w.selectMinimum(2);
        QCOMPARE(w.selectedMinimum(), 2);
        const Path& path = w.minimaModel()->record(2).path;
        QVERIFY(w.playbackBar()->isEnabled());
        const SceneGraphBuilder& b = w.sceneView()->builder();
        for (int v : {0, 137, 500, 861, 1000}) {
            w.playbackBar()->slider()->setValue(v);
            const std::vector<double> expected =
                referenceAt(path, double(v) / PlaybackBar::kSliderSteps);
            const std::vector<double>& shown = b.configuration();
            QCOMPARE(shown.size(), expected.size());
            for (size_t k = 0; k < shown.size(); ++k)
                QVERIFY2(std::abs(shown[k] - expected[k]) < 1e-9,
                         qPrintable(QString("slider %1 real %2: %3 vs %4")
                                        .arg(v)
                                        .arg(k)
                                        .arg(shown[k])
                                        .arg(expected[k])));
            // The robot node stands there too.
            for (const LevelComponent& c : b.level().components) {
                const osg::Vec3d at = SceneGraphBuilder::tracePoint(b.scene(), c, expected.data());
                const osg::Vec3d node = b.robotNode(c.robot)->getMatrix().getTrans();
                QVERIFY((node - at).length() < 1e-6);
            }
        }
    }
};

QTEST_MAIN(TestPlayback)
#include "test_playback.moc"
