// The explorer on the paper's small examples: minima counts and identities,
// tree shape, validity of every minimum, determinism, cancellation and an
// infeasible level. Budgets are in samples, so nothing depends on speed.
#include <QtTest>
#include <atomic>
#include <chrono>
#include <thread>

#include "TestUtil.h"
#include "explorer/Explorer.h"
#include "explorer/Snapshots.h"
#include "minima/Deformation.h"
#include "minima/PathOptimizer.h"
#include "roadmap/SparseRoadmap.h"

using namespace mex;

namespace {

struct Run {
    std::shared_ptr<Scene> scene;
    std::unique_ptr<Explorer> explorer;
};

/// One data row per seed, named "seed N".
void seedRows(std::initializer_list<unsigned> seeds) {
    QTest::addColumn<unsigned>("seed");
    for (unsigned s : seeds)
        QTest::newRow(qPrintable(QString("seed %1").arg(s))) << s;
}

Run makeRun(const Scene& s, const std::string& bundle, int samples, unsigned seed) {
    Run r;
    r.scene = std::make_shared<Scene>(s);
    Diagnostics d;
    auto fb = FiberBundle::build(*r.scene, *r.scene->bundle(bundle), d);
    if (!fb)
        qFatal("%s", d.format().c_str());
    ExplorerParams p = r.scene->params;
    p.budgetSamples = samples;
    p.seed = seed;
    r.explorer = std::make_unique<Explorer>(r.scene, fb, p);
    return r;
}

Scene loadFile(const std::string& rel) {
    Diagnostics d;
    return loadScene(test::sourcePath(rel), d);
}

/// Checks everything a minimum must be on its level.
void verifyMinimum(const Explorer& ex, int id) {
    const MinimumNode& n = ex.tree().node(id);
    const LevelContext& c = ex.level(n.level);
    QVERIFY(n.path.size() >= 2);
    QCOMPARE(n.path.front(), c.level().start);
    QVERIFY(c.distance(n.path.back(), c.level().goal) < 1e-9);
    QVERIFY2(c.pathValid(n.path, c.fineSi()), "minimum not valid at 10x the checker's resolution");
    QVERIFY(std::abs(c.length(n.path) - n.cost) < 1e-9);
    // Phi leaves a minimum (nearly) unchanged: a fixed point of the optimizer.
    const Path again = PathOptimizer(c).optimize(n.path, 99);
    QVERIFY(!again.empty());
    QVERIFY2(c.length(again) > n.cost * 0.995,
             qPrintable(QString("%1 -> %2").arg(n.cost).arg(c.length(again))));
    QVERIFY(deformable(c, again, n.path));
}

}  // namespace

class TestExplorer : public QObject {
    Q_OBJECT
  private slots:
    void crossingDisksTwoMinima_data();
    void crossingDisksTwoMinima();
    void reExpandingAddsNone();
    void firstMinimumBeforeTheBudget_data();
    void firstMinimumBeforeTheBudget();
    void everyMinimumBeforeSamplingEnds_data();
    void everyMinimumBeforeSamplingEnds();
    void threeSpheresTreeShape();
    void snapshotsAreLossless();
    void perLevelSampleBudgets();
    void deformationTest();
    void sameSeedSameTree();
    void cancelStopsQuickly();
    void infeasibleLevelEnds();
    void topLevelAndBadNode();
};

void TestExplorer::crossingDisksTwoMinima_data() {
    seedRows({1, 2, 3, 4, 5});
}

void TestExplorer::crossingDisksTwoMinima() {
    QFETCH(unsigned, seed);
    Run r = makeRun(loadFile("scenes/crossing_disks.yaml"), "", 300, seed);
    const auto res = r.explorer->expand(0);
    QCOMPARE(res.status, ExpansionResult::Status::Found);
    const auto& kids = r.explorer->tree().node(0).children;
    QCOMPARE(kids.size(), size_t(2));
    // One minimum has disk 1 cross the centre (s = 0.5) first, the other disk 2.
    int disk1First = 0;
    for (int id : kids) {
        verifyMinimum(*r.explorer, id);
        disk1First += test::passesFirst(r.explorer->tree().node(id).path, 0, 0.5, 1, 0.5) ? 1 : 0;
    }
    QCOMPARE(disk1First, 1);
}

void TestExplorer::reExpandingAddsNone() {
    Run r = makeRun(loadFile("scenes/crossing_disks.yaml"), "", 300, 1);
    r.explorer->expand(0);
    QCOMPARE(r.explorer->tree().node(0).children.size(), size_t(2));
    const auto again = r.explorer->expand(0);
    QCOMPARE(again.status, ExpansionResult::Status::NoneNew);
    QCOMPARE(r.explorer->tree().node(0).children.size(), size_t(2));
    QVERIFY(again.samples == 300);
}

void TestExplorer::firstMinimumBeforeTheBudget_data() {
    seedRows({1, 2, 3});
}

void TestExplorer::firstMinimumBeforeTheBudget() {
    // The first minimum is sought as soon as the roadmap joins start and
    // goal, not once the budget is spent; the budget still brings the rest.
    QFETCH(unsigned, seed);
    const int budget = 3000;
    Run r = makeRun(loadFile("scenes/crossing_disks.yaml"), "", budget, seed);
    const auto res = r.explorer->expand(0);
    QCOMPARE(res.samples, long(budget));
    const auto& kids = r.explorer->tree().node(0).children;
    QCOMPARE(kids.size(), size_t(2));
    long earliest = budget;
    for (int id : kids) {
        verifyMinimum(*r.explorer, id);
        earliest = std::min(earliest, r.explorer->tree().node(id).samplesWhenFound);
    }
    QVERIFY2(earliest < budget / 2, qPrintable(QString("first after %1 samples").arg(earliest)));
}

void TestExplorer::everyMinimumBeforeSamplingEnds_data() {
    seedRows({1, 2, 3});
}

void TestExplorer::everyMinimumBeforeSamplingEnds() {
    // First searches go on each time the samples double: the second class
    // of the crossing disks comes while the stopping rule still samples,
    // not from the search after it (the roadmap holds it long before).
    QFETCH(unsigned, seed);
    Run r = makeRun(loadFile("scenes/crossing_disks.yaml"), "", 0, seed);
    const auto res = r.explorer->expand(0);
    QCOMPARE(res.stop, ExpansionResult::Stop::Saturated);
    const auto& kids = r.explorer->tree().node(0).children;
    QCOMPARE(kids.size(), size_t(2));
    for (int id : kids) {
        verifyMinimum(*r.explorer, id);
        const long at = r.explorer->tree().node(id).samplesWhenFound;
        QVERIFY2(at < res.samples / 2,
                 qPrintable(QString("found after %1 of %2 samples").arg(at).arg(res.samples)));
    }
}

void TestExplorer::perLevelSampleBudgets() {
    // The bundle's budgets replace the explorer's on their levels.
    Scene s = loadFile("scenes/three_spheres.yaml");
    for (BundleSpec& b : s.bundles)
        if (b.name == "remove-sphere3") {
            QCOMPARE(b.levels.size(), size_t(2));
            b.samples = {250, 700};
        }
    Run r = makeRun(s, "remove-sphere3", 1000, 1);
    Explorer& ex = *r.explorer;
    QCOMPARE(ex.sampleBudget(0), 250);
    QCOMPARE(ex.sampleBudget(1), 700);
    QCOMPARE(ex.expand(0).samples, 250L);
    const int child = ex.tree().cheapestChild(0);
    QVERIFY(child > 0);
    QCOMPARE(ex.expand(child).samples, 700L);
    // levelSamples off: the explorer's budget everywhere; by time: none.
    ExplorerParams p = ex.params();
    p.levelSamples = false;
    ex.setParams(p);
    QCOMPARE(ex.sampleBudget(0), 1000);
    QCOMPARE(ex.sampleBudget(1), 1000);
    QCOMPARE(ex.expand(child).samples, 1000L);
    p.levelSamples = true;
    p.budgetSamples = 0;
    ex.setParams(p);
    QCOMPARE(ex.sampleBudget(1), 0);
}

void TestExplorer::snapshotsAreLossless() {
    // What a front end keeps of a node (and saves during an expansion) is
    // the explorer's node; the roadmap copy holds every live vertex.
    Run r = makeRun(loadFile("scenes/three_spheres.yaml"), "remove-sphere3", 1000, 1);
    Explorer& ex = *r.explorer;
    ex.expand(0);
    ex.expand(ex.tree().node(0).children.front());
    QVERIFY(ex.tree().size() > 3);
    for (int id = 0; id < ex.tree().size(); ++id) {
        const MinimumNode& n = ex.tree().node(id);
        const MinimumNode back = nodeOf(recordOf(ex, id));
        QCOMPARE(back.id, n.id);
        QCOMPARE(back.parent, n.parent);
        QCOMPARE(back.level, n.level);
        QCOMPARE(back.cost, n.cost);
        QCOMPARE(back.timeFound, n.timeFound);
        QCOMPARE(back.samplesWhenFound, n.samplesWhenFound);
        QCOMPARE(back.expansions, n.expansions);
        QCOMPARE(back.path, n.path);
        QCOMPARE(back.invalid, n.invalid);
    }
    QCOMPARE(recordOf(ex, 0).expansions, 1);
    QVERIFY(recordOf(ex, 1).samplesWhenFound > 0);
    RoadmapSnapshot roadmap;
    QVERIFY(roadmapOf(ex, 0, &roadmap));
    QCOMPARE(static_cast<int>(roadmap.vertices.size()), ex.sparseRoadmap(0)->graph().vertexCount());
    QVERIFY(!roadmap.edges.empty());
    QVERIFY(!roadmapOf(ex, ex.tree().size() - 1, &roadmap));  // never expanded
}

void TestExplorer::threeSpheresTreeShape() {
    Run r = makeRun(loadFile("scenes/three_spheres.yaml"), "remove-sphere3", 1000, 1);
    Explorer& ex = *r.explorer;
    ex.expand(0);
    const auto base = ex.tree().node(0).children;
    QCOMPARE(base.size(), size_t(2));  // sphere 1 or sphere 2 first at the origin
    for (int b : base) {
        verifyMinimum(ex, b);
        QCOMPARE(ex.tree().node(b).level, 0);
        QCOMPARE(ex.tree().node(b).path.front().size(), size_t(2));
    }
    // Expand the base minimum where sphere 1 passes the origin first.
    const int p =
        test::passesFirst(ex.tree().node(base[0]).path, 0, 0.5, 1, 0.5) ? base[0] : base[1];
    const auto res = ex.expand(p);
    QCOMPARE(res.status, ExpansionResult::Status::Found);
    const auto kids = ex.tree().node(p).children;
    QCOMPARE(kids.size(), size_t(2));
    int threeFirst = 0;
    for (int k : kids) {
        verifyMinimum(ex, k);
        const MinimumNode& n = ex.tree().node(k);
        QCOMPARE(n.level, 1);
        QCOMPARE(n.parent, p);
        // Both project onto their parent: drop sphere 3, deform into p.
        Path proj;
        for (const auto& x : n.path)
            proj.push_back({x[0], x[1]});
        QVERIFY(deformable(ex.level(0), proj, ex.tree().node(p).path));
        // Sphere 3 crosses sphere 1's segment (s1 = 0.75 at s3 = 0.5) before or after it.
        threeFirst += test::passesFirst(n.path, 2, 0.5, 0, 0.75) ? 1 : 0;
    }
    QCOMPARE(threeFirst, 1);
}

void TestExplorer::deformationTest() {
    const Scene s = test::sceneFromText(R"(
workspace: {min: [-1, -1, -1], max: [1, 1, 1]}
robots:
  - {name: a, shape: {type: disk, radius: 0.05}, space: R2, start: [-0.8, 0], goal: [0.8, 0]}
obstacles:
  - {name: block, shape: {type: box, size: [0.4, 0.4, 1]}}
)");
    auto scene = std::make_shared<Scene>(s);
    Diagnostics d;
    auto fb = FiberBundle::build(*scene, scene->fullBundle(), d);
    LevelContext c(*scene, fb->levels()[0], 0.01);
    const Path above{{-0.8, 0}, {-0.3, 0.4}, {0.3, 0.4}, {0.8, 0}};
    const Path below{{-0.8, 0}, {-0.3, -0.4}, {0.3, -0.4}, {0.8, 0}};
    Path reparam{{-0.8, 0}};
    for (int i = 1; i <= 10; ++i)
        reparam.push_back(c.interpolate({-0.8, 0}, {-0.3, 0.4}, i / 10.0));
    reparam.push_back({0.3, 0.4});
    reparam.push_back({0.55, 0.2});
    reparam.push_back({0.8, 0});
    const Path higher{{-0.8, 0}, {-0.2, 0.7}, {0.8, 0}};
    QVERIFY(deformable(c, above, above));
    QVERIFY(deformable(c, above, reparam));
    QVERIFY(deformable(c, reparam, above));
    QVERIFY(deformable(c, above, higher));
    QVERIFY(!deformable(c, above, below));
    QVERIFY(!deformable(c, below, above));
}

void TestExplorer::sameSeedSameTree() {
    auto grow = [](unsigned seed) {
        Run r = makeRun(loadFile("scenes/three_spheres.yaml"), "remove-sphere3", 400, seed);
        r.explorer->expand(0);
        r.explorer->expand(1);
        std::vector<Path> paths;
        for (const auto& n : r.explorer->tree().nodes())
            paths.push_back(n.path);
        return paths;
    };
    const auto a = grow(7), b = grow(7), c = grow(8);
    QCOMPARE(a.size(), b.size());
    QVERIFY(a == b);
    QVERIFY(a != c);  // a different seed samples differently
}

void TestExplorer::cancelStopsQuickly() {
    Run r = makeRun(loadFile("scenes/three_spheres.yaml"), "remove-sphere3", 0, 1);
    ExplorerParams p = r.explorer->params();
    p.budgetSeconds = 120.0;
    r.explorer->setParams(p);
    std::atomic<bool> cancel{false};
    std::atomic<long> samples{0};
    using Clock = std::chrono::steady_clock;
    std::atomic<Clock::rep> cancelledAt{0};
    std::thread canceller([&] {
        while (samples.load() < 200)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        cancelledAt = Clock::now().time_since_epoch().count();
        cancel = true;
    });
    const auto res = r.explorer->expand(
        0, ompl::base::PlannerTerminationCondition([&] { return cancel.load(); }),
        [&](const ExplorerProgress& pr) { samples = pr.samples; });
    const auto returned = Clock::now().time_since_epoch().count();
    canceller.join();
    QCOMPARE(res.status, ExpansionResult::Status::Cancelled);
    const double ms =
        std::chrono::duration<double, std::milli>(Clock::duration(returned - cancelledAt.load()))
            .count();
    QVERIFY2(ms < 100.0, qPrintable(QString("returned %1 ms after cancel").arg(ms)));
}

void TestExplorer::infeasibleLevelEnds() {
    // Two disks must swap places in a corridor too narrow to pass each other.
    const Scene s = test::corridorTooNarrow();
    Run r = makeRun(s, "", 500, 1);
    const auto res = r.explorer->expand(0);
    QCOMPARE(res.status, ExpansionResult::Status::Infeasible);
    QVERIFY(QString::fromStdString(res.message).contains("infeasible so far"));
    QCOMPARE(res.samples, 500L);
    QVERIFY(r.explorer->tree().node(0).children.empty());
    // A time budget ends too (the earlier implementation looped forever).
    ExplorerParams p = r.explorer->params();
    p.budgetSamples = 0;
    p.budgetSeconds = 0.2;
    r.explorer->setParams(p);
    const auto timed = r.explorer->expand(0);
    QCOMPARE(timed.status, ExpansionResult::Status::Infeasible);
}

void TestExplorer::topLevelAndBadNode() {
    Run r = makeRun(loadFile("scenes/crossing_disks.yaml"), "", 300, 1);
    r.explorer->expand(0);
    const int leaf = r.explorer->tree().node(0).children.front();
    QCOMPARE(r.explorer->expand(leaf).status, ExpansionResult::Status::TopLevel);
    QCOMPARE(r.explorer->expand(42).status, ExpansionResult::Status::Invalid);
}

QTEST_APPLESS_MAIN(TestExplorer)
#include "test_explorer.moc"
