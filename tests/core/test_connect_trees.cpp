// The tree search that joins a roadmap's start and goal across a narrow
// passage (roadmap/ConnectTrees), and the explorer's use of it: a path of
// valid short motions from start to goal through a slit, straightened
// (the straight motion where it is free), the same path
// whether the trees grow at once or in slices, none to an enclosed goal or
// after a stop request, probes taken before a chain still good; and the
// Solovey tee's full level, which without the trees listed its first
// minimum after 7540 to 20176 samples with seeds 1, 3 and 6, lists it
// within 6000.
#include <QtTest>

#include <array>
#include <cmath>

#include "TestUtil.h"
#include "exploration/Exploration.h"
#include "explorer/Explorer.h"
#include "roadmap/ConnectTrees.h"
#include "roadmap/SparseRoadmap.h"

using namespace mex;

namespace {

/// One disk (radius 0.08) in a square split by a wall with a slit 0.2 wide.
const char* kSlit = R"(
workspace: {min: [-1, -1, -0.1], max: [1, 1, 0.1]}
robots:
  - {name: disk, shape: {type: disk, radius: 0.08, height: 0.1}, space: R2, start: [-0.8, 0.6], goal: [0.8, -0.6]}
obstacles:
  - {name: upper, shape: {type: box, size: [0.1, 0.9, 0.2]}, pose: {xyz: [0, 0.55, 0]}}
  - {name: lower, shape: {type: box, size: [0.1, 0.9, 0.2]}, pose: {xyz: [0, -0.55, 0]}}
)";

/// The same disk in an open square.
const char* kOpen = R"(
workspace: {min: [-1, -1, -0.1], max: [1, 1, 0.1]}
robots:
  - {name: disk, shape: {type: disk, radius: 0.08, height: 0.1}, space: R2, start: [-0.8, 0.6], goal: [0.8, -0.6]}
obstacles: []
)";

/// The same disk with its goal inside a closed box.
const char* kEnclosed = R"(
workspace: {min: [-1, -1, -0.1], max: [1, 1, 0.1]}
robots:
  - {name: disk, shape: {type: disk, radius: 0.08, height: 0.1}, space: R2, start: [-0.8, 0], goal: [0.6, 0]}
obstacles:
  - {name: west, shape: {type: box, size: [0.05, 0.5, 0.2]}, pose: {xyz: [0.4, 0, 0]}}
  - {name: east, shape: {type: box, size: [0.05, 0.5, 0.2]}, pose: {xyz: [0.8, 0, 0]}}
  - {name: north, shape: {type: box, size: [0.45, 0.05, 0.2]}, pose: {xyz: [0.6, 0.225, 0]}}
  - {name: south, shape: {type: box, size: [0.45, 0.05, 0.2]}, pose: {xyz: [0.6, -0.225, 0]}}
)";

struct Level {
    std::shared_ptr<Scene> scene;
    Exploration e;
    std::unique_ptr<LevelContext> context;
};

std::unique_ptr<Level> level(const char* yaml) {
    auto l = std::make_unique<Level>();
    l->scene = std::make_shared<Scene>(test::sceneFromText(yaml));
    Diagnostics d;
    if (!openBundle(l->scene, l->scene->fullBundle(), &l->e, d))
        qFatal("%s", d.format().c_str());
    l->context = std::make_unique<LevelContext>(*l->scene, l->e.bundle->levels().back(), 0.01);
    return l;
}

/// Uniform targets from \p rng, counted in \p drawn.
TargetSampler uniform(const LevelContext& c, Rng& rng, long& drawn) {
    return [&c, &rng, &drawn](std::vector<double>& x) {
        x.resize(c.level().reals());
        c.sampler().sample(rng, x.data());
        ++drawn;
        return true;
    };
}

constexpr double kRange = 0.1;

/// The path of trees grown on \p c from its start to its goal toward
/// \p targets uniform targets of seed \p seed; empty if they did not meet.
Path joined(const LevelContext& c, unsigned long seed, long targets) {
    ConnectTrees trees(c, c.level().start, c.level().goal, kRange);
    Rng rng(seed);
    long drawn = 0;
    return trees.grow(uniform(c, rng, drawn), targets,
                      ompl::base::plannerNonTerminatingCondition());
}

/// Checks that \p path runs from start to goal in valid steps of at most
/// the range, each passed by the motion check.
void verifySteps(const LevelContext& c, const Path& path) {
    QVERIFY(!path.empty());
    QCOMPARE(path.front(), c.level().start);
    QCOMPARE(path.back(), c.level().goal);
    for (size_t i = 0; i < path.size(); ++i) {
        QVERIFY(c.isValid(path[i]));
        if (i == 0)
            continue;
        QVERIFY(c.distance(path[i - 1], path[i]) <= kRange * (1 + 1e-9));
        QVERIFY(c.checkMotion(path[i - 1], path[i]));
    }
}

}  // namespace

class TestConnectTrees : public QObject {
    Q_OBJECT

  private slots:
    void joinsThroughASlit() {
        auto l = level(kSlit);
        const LevelContext& c = *l->context;
        const auto& start = c.level().start;
        const auto& goal = c.level().goal;
        QVERIFY(!c.checkMotion(start, goal));  // the wall is between them
        for (unsigned long seed : {1ul, 2ul, 3ul}) {
            const Path path = joined(c, seed, 20000);
            QVERIFY2(!path.empty(), qPrintable(QString("seed %1: not joined").arg(seed)));
            verifySteps(c, path);
            if (QTest::currentTestFailed())
                return;
        }
    }

    void pathIsStraightened() {
        // In an open square the trees meet with the first target: a step
        // from start toward it, the goal tree's steps to that vertex, a
        // kink; straightened, the path is the straight motion from start to
        // goal, cut into steps of the range.
        auto l = level(kOpen);
        const LevelContext& c = *l->context;
        const auto& start = c.level().start;
        const auto& goal = c.level().goal;
        for (unsigned long seed : {1ul, 2ul, 3ul}) {
            const Path path = joined(c, seed, 100);
            verifySteps(c, path);
            if (QTest::currentTestFailed())
                return;
            QVERIFY2(std::abs(c.length(path) - c.distance(start, goal)) < 1e-9,
                     qPrintable(QString("seed %1: length %2, straight %3")
                                    .arg(seed)
                                    .arg(c.length(path))
                                    .arg(c.distance(start, goal))));
        }
    }

    void slicesGiveTheSamePath() {
        // The trees are kept between calls: growing by 50 targets at a time
        // draws the same targets and ends on the same path as one call.
        auto l = level(kSlit);
        const LevelContext& c = *l->context;
        const auto ptc = ompl::base::plannerNonTerminatingCondition();
        ConnectTrees once(c, c.level().start, c.level().goal, kRange);
        Rng rngOnce(7);
        long drawnOnce = 0;
        const Path whole = once.grow(uniform(c, rngOnce, drawnOnce), 20000, ptc);
        QVERIFY(!whole.empty());
        ConnectTrees sliced(c, c.level().start, c.level().goal, kRange);
        Rng rngSliced(7);
        long drawnSliced = 0;
        Path path;
        for (int call = 0; call < 400 && path.empty(); ++call)
            path = sliced.grow(uniform(c, rngSliced, drawnSliced), 50, ptc);
        QCOMPARE(drawnSliced, drawnOnce);
        QCOMPARE(path, whole);
        QCOMPARE(sliced.vertices(), once.vertices());
        QCOMPARE(sliced.targets(), once.targets());
        QCOMPARE(once.targets(), drawnOnce);
    }

    void noPathToAnEnclosedGoal() {
        auto l = level(kEnclosed);
        const LevelContext& c = *l->context;
        ConnectTrees trees(c, c.level().start, c.level().goal, kRange);
        Rng rng(1);
        long drawn = 0;
        QVERIFY(
            trees.grow(uniform(c, rng, drawn), 3000, ompl::base::plannerNonTerminatingCondition())
                .empty());
        QCOMPARE(drawn, 3000l);
        QCOMPARE(trees.targets(), 3000l);
        // Both trees grew, the one from the goal inside its box.
        QVERIFY(trees.vertices()[0] > 1);
        QVERIFY(trees.vertices()[1] > 1);
    }

    void stopsWhenAsked() {
        auto l = level(kSlit);
        const LevelContext& c = *l->context;
        ConnectTrees trees(c, c.level().start, c.level().goal, kRange);
        Rng rng(1);
        long drawn = 0;
        QVERIFY(trees
                    .grow(uniform(c, rng, drawn), 20000,
                          ompl::base::plannerAlwaysTerminatingCondition())
                    .empty());
        QCOMPARE(drawn, 0l);
        QCOMPARE(trees.targets(), 0l);
        QCOMPARE(trees.vertices(), (std::array<int, 2>{1, 1}));
    }

    void chainJoinsTheSparseRoadmap() {
        auto l = level(kSlit);
        const LevelContext& c = *l->context;
        SparseRoadmap sparse(c, 0.3);
        sparse.setStartGoal(c.level().start, c.level().goal);
        QVERIFY(!sparse.solved());
        const Path path = joined(c, 2, 20000);
        QVERIFY(!path.empty());
        sparse.addChain(path);
        QVERIFY(sparse.solved());
        const auto route = sparse.graph().shortestPath(sparse.start(), sparse.goal());
        QCOMPARE(route.size(), path.size());
        QCOMPARE(sparse.graph().toPath(route), path);
    }

    void chainKeepsTheProbesAnswers() {
        // Probes computed before a chain was added (a batch drawn ahead of
        // the tree search) still give add() the answers it gets without them,
        // and the roadmap they make is the same.
        auto l = level(kSlit);
        const LevelContext& c = *l->context;
        SparseRoadmap probed(c, 0.3), plain(c, 0.3);
        for (SparseRoadmap* r : {&probed, &plain})
            r->setStartGoal(c.level().start, c.level().goal);
        Rng rng(5);
        auto freeSample = [&] {
            std::vector<double> x(c.level().reals());
            do
                c.sampler().sample(rng, x.data());
            while (!c.isValid(x));
            return x;
        };
        for (int i = 0; i < 40; ++i) {
            const auto x = freeSample();
            QCOMPARE(probed.add(x), plain.add(x));
        }
        std::vector<std::vector<double>> batch;
        std::vector<SparseRoadmap::Probe> probes;
        for (int i = 0; i < 60; ++i) {
            batch.push_back(freeSample());
            probes.push_back(probed.probe(batch.back(), probed.near(batch.back())));
        }
        ConnectTrees trees(c, c.level().start, c.level().goal, kRange);
        long drawn = 0;
        const Path path =
            trees.grow(uniform(c, rng, drawn), 20000, ompl::base::plannerNonTerminatingCondition());
        QVERIFY(!path.empty());
        const int before = probed.graph().capacity();
        probed.addChain(path);
        plain.addChain(path);
        QCOMPARE(probed.graph().capacity(), before + static_cast<int>(path.size()) - 2);
        QVERIFY(probed.solved());
        for (size_t i = 0; i < batch.size(); ++i)
            QCOMPARE(probed.add(batch[i], &probes[i]), plain.add(batch[i]));
        QCOMPARE(probed.graph().vertexCount(), plain.graph().vertexCount());
        QCOMPARE(probed.graph().edgeCount(), plain.graph().edgeCount());
        QVERIFY(probed.graph().vertexCount() > before + static_cast<int>(path.size()) - 2);
    }

    void teeFullLevelConnectsSooner() {
        // Samples to the full level's first minimum over seeds 1 to 10
        // (`bench scenes/solovey_tee.yaml --seeds 10`): a median 13082
        // without the trees (7c9f7e0), 7194 with them (targets about the
        // selected minimum), 1506 with uniform targets and a straightened
        // path (8bc050b). Seeds 1, 3 and 6 took 12651, 7540 and 20176
        // without the trees, 4004, 2002 and 1006 with the old targets (at
        // 4f72e87), 1003, 1009 and 2001 now (`explore --auto --minima 1`).
        // (Not every seed gains: where the trees' path gives no minimum, the
        // next search waits for the samples to double.)
        for (unsigned seed : {1u, 3u, 6u}) {
            Diagnostics d;
            auto scene =
                std::make_shared<Scene>(loadScene(test::sourcePath("scenes/solovey_tee.yaml"), d));
            auto fb = FiberBundle::build(*scene, *scene->bundle("123"), d);
            QVERIFY2(fb, d.format().c_str());
            ExplorerParams params = scene->params;
            params.seed = seed;
            Explorer ex(scene, fb, params);
            int node = 0;
            for (;;) {
                ex.expand(node);
                const int next = ex.tree().cheapestChild(node);
                if (next < 0 || ex.tree().node(next).level + 1 >= fb->size())
                    break;
                node = next;
            }
            QCOMPARE(ex.tree().node(node).level + 2, fb->size());  // the full level expanded
            const auto& children = ex.tree().node(node).children;
            QVERIFY2(!children.empty(),
                     qPrintable(QString("seed %1: no full-level minimum").arg(seed)));
            long first = -1;
            for (int child : children)
                if (first < 0 || ex.tree().node(child).samplesWhenFound < first)
                    first = ex.tree().node(child).samplesWhenFound;
            QVERIFY2(first <= 3000,
                     qPrintable(
                         QString("seed %1: first minimum after %2 samples").arg(seed).arg(first)));
        }
    }
};

QTEST_APPLESS_MAIN(TestConnectTrees)
#include "test_connect_trees.moc"
