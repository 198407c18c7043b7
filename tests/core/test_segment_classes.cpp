// The three spheres on segments (paper Fig. 3) list more minima than the
// windings tell apart (a median 2.5 of 2 over 10 seeds): are the extra ones
// variants? Their own oracle (bench/SegmentClasses.h: the walk of sphere 1
// through the blocks it puts on the others' crossings) says they are
// classes; the bench counts them by it. Nothing here shares code with the
// explorer's class test, and nothing depends on machine speed.
#include <QtTest>

#include <set>

#include "ExplorerFor.h"
#include "bench/Benchmark.h"
#include "bench/SegmentClasses.h"
#include "explorer/Explorer.h"

using namespace mex;
using namespace mex::segments;

class TestSegmentClasses : public QObject {
    Q_OBJECT
  private slots:
    void oneWordIsOneClass() {
        // The oracle itself: a walk that goes back and forth, or crosses
        // where it could cross later, is the walk without the detour.
        QCOMPARE(canonical({"L", "A", "3+", "AB", "B", "2+", "R"}),
                 canonical({"L", "A", "3+", "AB", "B", "R", "2+"}));
        QCOMPARE(canonical({"L", "A", "AB", "A", "AB", "B", "R", "2+", "3-", "3+", "3+"}),
                 canonical({"L", "A", "AB", "B", "R", "3+", "2+"}));
        // Sphere 1 backing into A to let 3 by, after 2 passed: another class.
        QVERIFY(canonical({"L", "A", "AB", "B", "2+", "AB", "A", "3+", "AB", "B", "R"}) !=
                canonical({"L", "A", "3+", "AB", "B", "2+", "R"}));
    }

    void everyListedMinimumIsItsOwnClass() {
        // Seeds that list 3 and 4 minima under the expanded base minimum
        // (the windings name 2 classes among them; measured at f9f8216).
        for (unsigned seed : {3u, 4u, 6u}) {
            const auto explorer =
                test::explorerFor("scenes/three_spheres.yaml", "remove-sphere3", seed);
            Explorer& ex = *explorer;
            const Scene& scene = ex.scene();
            ex.expand(0);
            const int parent = ex.tree().cheapestChild(0);
            QVERIFY(parent > 0);
            ex.expand(parent);
            const Level& level = ex.bundle().levels().back();
            QVERIFY(applies(scene, level));
            QVERIFY(!applies(scene, ex.bundle().levels().front()));
            // Another geometry is not what the walk is for: sphere 3's
            // segment moved out of the overlap, or another file.
            Scene moved = scene;
            moved.robots[2].lineFrom.x() = moved.robots[2].lineTo.x() = 0.65;
            QVERIFY(!applies(moved, level));
            Scene other = scene;
            other.path = "scenes/other.yaml";
            QVERIFY(!applies(other, level));
            std::set<std::string> words;
            std::vector<Path> minima;
            for (int id : ex.tree().node(parent).children) {
                words.insert(classWord(scene, level, ex.tree().node(id).path));
                minima.push_back(ex.tree().node(id).path);
            }
            const size_t listed = ex.tree().node(parent).children.size();
            QVERIFY2(listed >= 2 && words.size() == listed,
                     qPrintable(QString("seed %1: %2 minima, %3 classes")
                                    .arg(seed)
                                    .arg(listed)
                                    .arg(words.size())));
            // The bench's oracle column counts by these walks too.
            QCOMPARE(oracleClasses(scene, level, minima), static_cast<int>(words.size()));
        }
    }

    void baselineReachesOurClassesOnlyByFindingEach() {
        // The bench times baseline A to the classes our full level listed
        // by its expected count, not to as many classes of any kind: the
        // full problem has 4 plain classes, the level under one base
        // minimum 2 of them. A run that found 2 others has not reached ours.
        for (unsigned seed : {1u, 2u, 3u}) {
            Diagnostics d;
            const auto scene = std::make_shared<const Scene>(
                loadScene(test::sourcePath("scenes/three_spheres.yaml"), d));
            const BundleSpec* spec = scene->bundle("remove-sphere3");
            QVERIFY(spec);
            const ExplorerRun run = runExplorer(scene, *spec, scene->params, seed);
            const LevelStats& top = run.levels.back();
            QCOMPARE(top.expected, 2);
            QVERIFY2(top.timeToExpected >= 0, qPrintable(QString("seed %1").arg(seed)));
            // Two names of the oracle's, distinct, both among the level's minima.
            QCOMPARE(top.expectedClasses.size(), size_t(2));
            QVERIFY(top.expectedClasses[0] != top.expectedClasses[1]);
            BaselineRun a;
            a.classesOverTime = {{0.1, "other"}, {0.2, top.expectedClasses[1]}, {0.3, "third"}};
            QCOMPARE(timeToClasses(a, top.expectedClasses), -1.0);
            a.classesOverTime.emplace_back(0.5, top.expectedClasses[0]);
            QCOMPARE(timeToClasses(a, top.expectedClasses), 0.5);
        }
        QCOMPARE(timeToClasses(BaselineRun{}, {}), -1.0);
    }
};

QTEST_GUILESS_MAIN(TestSegmentClasses)
#include "test_segment_classes.moc"
