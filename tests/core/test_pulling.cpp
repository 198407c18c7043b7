// Deformation by pulling (minima/Pulling): three disks in the
// Bhattacharya square that pass each other pair after pair, and the same
// three passing nearly at once, are one class (the braid relation), which
// no straight rung, staggered rung or mix joins. Pairs listed twice by the
// explorer (tests/data/bhattacharya_braid.json says where from), and disks
// in single file in the Solovey tee that wait for each other differently
// (tests/data/solovey_tee_waits.json); their
// classes are checked here by the pairwise windings, an invariant that no
// deformation test shares.
#include <QtTest>

#include "RecordedPaths.h"
#include "TestUtil.h"
#include "exploration/Exploration.h"
#include "minima/Deformation.h"
#include "minima/KnownClasses.h"
#include "minima/Pulling.h"
#include "minima/Winding.h"

using namespace mex;

namespace {

struct Problem {
    Exploration e;
    std::unique_ptr<LevelContext> context;
};

/// The full level of scene \p file.
std::unique_ptr<Problem> fullLevel(const char* file) {
    auto c = std::make_unique<Problem>();
    Diagnostics d;
    if (!openScene(test::sourcePath(file), {}, &c->e, d) ||
        !openBundle(c->e.scene, c->e.scene->fullBundle(), &c->e, d))
        qFatal("%s", d.format().c_str());
    c->context = std::make_unique<LevelContext>(*c->e.scene, c->e.bundle->levels().back(), 0.01);
    return c;
}

/// The Bhattacharya square's full level (three disks).
std::unique_ptr<Problem> square() {
    return fullLevel("scenes/bhattacharya_square.yaml");
}

/// Path \p key of the test data file \p file (tests/data/bhattacharya_braid.json
/// by default).
Path listed(const char* key, const char* file = "tests/data/bhattacharya_braid.json") {
    return test::recordedPath(file, key);
}

}  // namespace

class TestPulling : public QObject {
    Q_OBJECT
  private slots:
    void braidVariantsMeetByPulling_data() {
        QTest::addColumn<QString>("first");
        QTest::addColumn<QString>("second");
        QTest::newRow("all pairs -pi") << "pinwheel"
                                       << "passing";
        QTest::newRow("disks 2, 3 +pi") << "short"
                                        << "long";
    }
    void braidVariantsMeetByPulling() {
        QFETCH(QString, first);
        QFETCH(QString, second);
        auto c = square();
        const LevelContext& lc = *c->context;
        const auto& eroded = lc.erodedSi();
        const Path a = listed(first.toLatin1().constData());
        const Path b = listed(second.toLatin1().constData());
        QVERIFY(lc.pathValid(a, lc.si()));
        QVERIFY(lc.pathValid(b, lc.si()));
        QVERIFY(!windingsDiffer(windings(*c->e.scene, lc, a), windings(*c->e.scene, lc, b)));
        // What the explorer had: none of these joins the pair.
        QVERIFY(!deformableStaggered(lc, a, b, 48, eroded));
        QVERIFY(!deformableThroughMixes(lc, a, b, 48, eroded));
        // Pulled onto each other, the disks pushed apart where they would touch,
        // they meet.
        QVERIFY(deformableByPulling(lc, a, b, 48, eroded));
        QCOMPARE(deformableByPulling(lc, b, a, 48, eroded), true);
        KnownClasses known(*c->e.scene, lc, 0.015 * lc.measure());
        QCOMPARE(known.add(a), 0);
        QCOMPARE(known.find(b), 0);
    }
    void pullingKeepsOtherClassesApart() {
        auto c = square();
        const LevelContext& lc = *c->context;
        const auto& eroded = lc.erodedSi();
        // The four listed minima span two classes: across them nothing joins.
        for (const char* x : {"pinwheel", "passing"})
            for (const char* y : {"short", "long"}) {
                const Path a = listed(x), b = listed(y);
                QVERIFY(windingsDiffer(windings(*c->e.scene, lc, a), windings(*c->e.scene, lc, b)));
                QVERIFY2(!deformableByPulling(lc, a, b, 48, eroded),
                         (std::string(x) + " " + y).c_str());
            }
    }
    void obstaclesKeepTheCorridorsSidesApart() {
        // Two disks in the corridor with two pockets: which side disk 1 passes
        // disk 2 on is the class, and the corridor's walls lie between the two.
        auto c = fullLevel("scenes/fidelity/corridor_two_pockets.yaml");
        const LevelContext& lc = *c->context;
        QVERIFY(pullable(lc.level()));
        const char* file = "tests/data/corridor_pocket_timing.json";
        const Path north = listed("north", file), south = listed("south", file);
        auto mirrored = [](Path p) {
            for (auto& x : p) {
                x[1] = -x[1];
                x[3] = -x[3];
            }
            return p;
        };
        for (const Path& same : {north, south})
            for (const Path& other : {mirrored(north), mirrored(south)}) {
                QVERIFY(lc.pathValid(other, lc.si()));
                QVERIFY(!deformableByPulling(lc, same, other, 48, lc.erodedSi()));
            }
    }
    void teeWaitsMeetOnlyWithinTheirClass() {
        // Disks in single file in the Solovey tee: one minimum lets disk 3
        // wait deep in the stem, the other moves disk 2 aside. A step that
        // moves every disk at once cuts a wall's corner or pushes a disk into
        // a wall; moving some disks while the others wait, or sliding one
        // along a wall, joins them. The pair across classes stays apart.
        auto c = fullLevel("scenes/solovey_tee.yaml");
        const LevelContext& lc = *c->context;
        const auto& eroded = lc.erodedSi();
        const char* file = "tests/data/solovey_tee_waits.json";
        const Path deep = listed("deep", file), aside = listed("aside", file),
                   other = listed("other", file);
        for (const Path* p : {&deep, &aside, &other})
            QVERIFY(lc.pathValid(*p, lc.si()));
        const Scene& scene = *c->e.scene;
        QVERIFY(!windingsDiffer(windings(scene, lc, deep), windings(scene, lc, aside)));
        QVERIFY(windingsDiffer(windings(scene, lc, deep), windings(scene, lc, other)));
        QVERIFY(!deformableStaggered(lc, deep, aside, 48, eroded));
        QVERIFY(!deformableThroughMixes(lc, deep, aside, 48, eroded));
        QVERIFY(deformableByPulling(lc, deep, aside, 48, eroded));
        QVERIFY(!deformableByPulling(lc, deep, other, 48, eroded));
        QVERIFY(!deformableByPulling(lc, aside, other, 48, eroded));
    }
    void onlyTranslatingBodiesArePulled() {
        // One robot has nothing to be pushed from; a mobile manipulator
        // (SE2 x R6) is not a body that a push between centres moves.
        QVERIFY(!pullable(fullLevel("scenes/fidelity/pillar_beside.yaml")->context->level()));
        QVERIFY(!pullable(fullLevel("scenes/manipulators_crossing.yaml")->context->level()));
    }
};

QTEST_GUILESS_MAIN(TestPulling)
#include "test_pulling.moc"
