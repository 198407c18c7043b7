// The fidelity oracle (core/bench/Fidelity): it names a path's class from
// geometry alone, so its verdicts on hand-made paths are checked here, and a
// fast subset of the fidelity cases runs over several seeds.
#include <QtTest>

#include "TestUtil.h"
#include "bench/Fidelity.h"
#include "exploration/Exploration.h"

using namespace mex;

namespace {

struct Problem {
    Exploration e;
    const Level& level() const { return e.bundle->levels().back(); }
};

Problem open(const std::string& scene) {
    Problem p;
    Diagnostics d;
    if (!openScene(test::sourcePath("scenes/" + scene), {}, &p.e, d) ||
        !openBundle(p.e.scene, p.e.scene->fullBundle(), &p.e, d))
        qFatal("%s", d.format().c_str());
    return p;
}

}  // namespace

class TestFidelity : public QObject {
    Q_OBJECT
  private slots:
    void pillarsTellTheThreeRoutesApart() {
        const Problem p = open("fidelity/pillars_gap.yaml");
        const Scene& s = *p.e.scene;
        const Path gap = {{-0.8, 0.0}, {0.8, 0.0}};
        const Path over = {{-0.8, 0.0}, {-0.3, 0.7}, {0.3, 0.7}, {0.8, 0.0}};
        const Path under = {{-0.8, 0.0}, {-0.3, -0.7}, {0.3, -0.7}, {0.8, 0.0}};
        QCOMPARE(windingClass(s, p.level(), gap).signature,
                 std::string("disk@north:+1 disk@south:-1"));
        QCOMPARE(windingClass(s, p.level(), over).signature,
                 std::string("disk@north:-1 disk@south:-1"));
        QCOMPARE(windingClass(s, p.level(), under).signature,
                 std::string("disk@north:+1 disk@south:+1"));
        for (const Path& path : {gap, over, under})
            QVERIFY(!windingClass(s, p.level(), path).cycling);
        // Once around the north pillar and on: a loop, which cycles.
        const Path loop = {{-0.8, 0.0},  {0.0, 0.0},  {0.4, 0.35}, {0.0, 0.75},
                           {-0.4, 0.35}, {0.0, 0.05}, {0.8, 0.0}};
        QVERIFY(windingClass(s, p.level(), loop).cycling);
        // The ground truth lists exactly the three routes.
        for (const FidelityCase& c : fidelityCases())
            if (c.scene == "fidelity/pillars_gap.yaml")
                QCOMPARE(c.truth.size(), size_t(3));
    }

    void swappingDisksWindByPlusOrMinusPi() {
        const Problem p = open("fidelity/two_disks_swap.yaml");
        const Scene& s = *p.e.scene;
        // Disk 2 passes above disk 1, then below it; then once and a half around.
        const Path above = {{-0.6, 0, 0.6, 0}, {0, -0.25, 0, 0.25}, {0.6, 0, -0.6, 0}};
        const Path below = {{-0.6, 0, 0.6, 0}, {0, 0.25, 0, -0.25}, {0.6, 0, -0.6, 0}};
        const Path around = {{-0.6, 0, 0.6, 0},   {0, -0.25, 0, 0.25}, {0.25, 0, -0.25, 0},
                             {0, 0.25, 0, -0.25}, {-0.25, 0, 0.25, 0}, {0, -0.25, 0, 0.25},
                             {0.6, 0, -0.6, 0}};
        const WindingClass a = windingClass(s, p.level(), above);
        const WindingClass b = windingClass(s, p.level(), below);
        QVERIFY(a.signature != b.signature);
        QVERIFY(a.signature == "disk1-disk2:+1" || a.signature == "disk1-disk2:-1");
        QVERIFY(b.signature == "disk1-disk2:+1" || b.signature == "disk1-disk2:-1");
        QVERIFY(!a.cycling && !b.cycling);
        QVERIFY(windingClass(s, p.level(), around).cycling);
    }

    void crossingDisksFullRecallOverThreeSeeds() {
        // The paper's crossing disks: both passing orders, each once, every seed.
        const FidelityCase& c = fidelityCases().front();
        QCOMPARE(c.scene, std::string("crossing_disks.yaml"));
        for (unsigned seed : {1u, 2u, 3u}) {
            const FidelityRun r = runFidelity(c, test::sourcePath("scenes"), seed);
            QCOMPARE(r.found, 2);
            QCOMPARE(r.cycling, 0);
            QCOMPARE(r.unknown, 0);
            QVERIFY(r.timeToRecall >= 0);
        }
    }
};

QTEST_APPLESS_MAIN(TestFidelity)
#include "test_fidelity.moc"
