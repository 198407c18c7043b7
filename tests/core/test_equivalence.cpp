// The explorer's equivalence test (minima/KnownClasses): eroded robots for
// the rungs, the planar winding certificate, deformation through a path
// mixing two paths' robots (on warped timings), and transitivity through
// variants. Hand-made
// paths in the two-pocket corridor, whose classes are known by
// construction: which disk steps aside, into which pocket, is one class for
// each side disk 1 passes disk 2 on.
#include <QtTest>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "ExplorerFor.h"
#include "RecordedPaths.h"
#include "TestUtil.h"
#include "bench/Benchmark.h"
#include "exploration/Exploration.h"
#include "geometry/Shape.h"
#include "minima/Deformation.h"
#include "minima/KnownClasses.h"
#include "minima/PathOptimizer.h"
#include "minima/Retiming.h"
#include "minima/Winding.h"

using namespace mex;

namespace {

/// Two disks (radius 0.1) at (x1, y1) and (x2, y2), one waypoint of a path.
std::vector<double> at(double x1, double y1, double x2, double y2) {
    return {x1, y1, x2, y2};
}

/// Disk \p mover passes while disk \p waiter waits in the pocket on side
/// \p side (+1 north, -1 south) of x = 0. Disk 1 goes west to east, disk 2
/// east to west.
Path waitInPocket(int waiter, double side) {
    const double depth = 0.22 * side;  // deep enough for the other to pass at y = 0
    Path p;
    auto put = [&](double xw, double yw, double xm) {
        // Disk 1 heads east, disk 2 west: the waiter's x keeps its own sign.
        if (waiter == 1)
            p.push_back(at(xw, yw, xm, 0.0));
        else
            p.push_back(at(xm, 0.0, xw, yw));
    };
    const double w = waiter == 1 ? -1.0 : 1.0;  // the waiter's start side
    put(0.7 * w, 0.0, -0.7 * w);
    put(0.05 * w, 0.0, -0.45 * w);
    put(0.0, depth, -0.35 * w);
    put(0.0, depth, 0.35 * w);
    put(-0.05 * w, 0.0, 0.45 * w);
    put(-0.7 * w, 0.0, 0.7 * w);
    return p;
}

/// Both disks step aside, disk 1 into the pocket on side \p side (+1 north)
/// and disk 2 into the other, and pass each other there.
Path bothStepAside(double side) {
    Path p = {at(-0.7, 0, 0.7, 0),      at(-0.03, 0, 0.3, 0),         at(-0.03, 0.2, 0.3, 0),
              at(-0.03, 0.2, 0.03, 0),  at(-0.03, 0.11, 0.03, -0.11), at(0.03, 0.11, -0.03, -0.11),
              at(0.03, 0, -0.03, -0.2), at(0.3, 0, -0.03, -0.2),      at(0.3, 0, -0.03, 0),
              at(0.7, 0, -0.7, 0)};
    for (auto& x : p) {
        x[1] *= side;
        x[3] *= side;
    }
    return p;
}

/// \p p mirrored in the corridor's axis (y = 0): the other class.
Path mirror(Path p) {
    for (auto& x : p) {
        x[1] = -x[1];
        x[3] = -x[3];
    }
    return p;
}

/// Paths \p first and \p second of the test data file \p file (see its note).
std::pair<Path, Path> listedPair(const char* file, const char* first, const char* second) {
    return {test::recordedPath(file, first), test::recordedPath(file, second)};
}

/// The two minima of tests/data/corridor_dance.json.
std::pair<Path, Path> listedDance() {
    return listedPair("tests/data/corridor_dance.json", "minimum", "dance");
}

struct Corridor {
    Exploration e;
    std::unique_ptr<LevelContext> context;
};

std::unique_ptr<Corridor> corridor() {
    auto c = std::make_unique<Corridor>();
    Diagnostics d;
    if (!openScene(test::sourcePath("scenes/fidelity/corridor_two_pockets.yaml"), {}, &c->e, d) ||
        !openBundle(c->e.scene, c->e.scene->fullBundle(), &c->e, d))
        qFatal("%s", d.format().c_str());
    c->context = std::make_unique<LevelContext>(*c->e.scene, c->e.bundle->levels().back(), 0.01);
    return c;
}

}  // namespace

class TestEquivalence : public QObject {
    Q_OBJECT
  private slots:
    void erosionThinsEveryPartAlike() {
        Shape box;
        box.type = ShapeType::Box;
        box.size = {1.0, 0.2, 0.4};
        const Shape b = eroded(box, 0.1);
        // 10 % of the thinnest half extent (0.1) off every face.
        QVERIFY(std::abs(b.size.x() - 0.98) < 1e-12);
        QVERIFY(std::abs(b.size.y() - 0.18) < 1e-12);
        QVERIFY(std::abs(b.size.z() - 0.38) < 1e-12);
        Shape disk;
        disk.type = ShapeType::Disk;
        disk.radius = 0.1;
        disk.length = 0.02;  // drawn flat; only its radius meets anything
        QVERIFY(std::abs(eroded(disk, 0.1).radius - 0.09) < 1e-12);
        auto mesh = std::make_shared<TriangleMesh>();
        mesh->vertices = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        mesh->faces = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
        Shape m;
        m.type = ShapeType::Mesh;
        m.mesh = mesh;
        const Shape e = eroded(m, 0.2);
        // Depth 0.1 (20 % of the thinnest half extent, 0.5) off each side of its box.
        QVERIFY((e.mesh->vertices[1] - Eigen::Vector3d(1.9, 0.1, 0.1)).norm() < 1e-12);
        QVERIFY((e.mesh->vertices[0] - Eigen::Vector3d(0.1, 0.1, 0.1)).norm() < 1e-12);
        QCOMPARE(m.mesh->vertices[1], Eigen::Vector3d(2, 0, 0));  // the source is untouched
    }

    void erodedRobotsAcceptWhatFullOnesDo() {
        auto c = corridor();
        const auto& eroded = c->context->erodedSi();
        // Touching by 0.005 (centres 0.195 apart): a collision for the
        // full disks, none for the eroded ones (0.18 apart suffices).
        const auto touching = c->context->state(at(-0.3, 0.0, -0.105, 0.0));
        QVERIFY(!c->context->si()->isValid(touching.get()));
        QVERIFY(eroded->isValid(touching.get()));
        // Walls stay: a disk in the wall is invalid for both.
        const auto inWall = c->context->state(at(-0.5, 0.3, 0.5, 0.0));
        QVERIFY(!eroded->isValid(inWall.get()));
        for (const Path& p : {waitInPocket(1, 1), waitInPocket(2, -1), bothStepAside(1)}) {
            QVERIFY(c->context->pathValid(p, c->context->si()));
            QVERIFY(c->context->pathValid(p, eroded));
        }
    }

    void windingsCertifyOnlyDifferences() {
        auto c = corridor();
        const Scene& s = *c->e.scene;
        const Windings north = windings(s, *c->context, waitInPocket(1, 1));
        const Windings alsoNorth = windings(s, *c->context, waitInPocket(2, -1));
        const Windings south = windings(s, *c->context, waitInPocket(1, -1));
        // Disks hold their roots, so the pair's winding is an invariant.
        QCOMPARE(north.pairInvariant.size(), size_t(1));
        QVERIFY(north.pairInvariant[0]);
        QVERIFY(std::abs(std::abs(north.pairs[0]) - M_PI) < 0.05);
        QVERIFY(std::abs(north.pairs[0] + south.pairs[0]) < 0.05);
        QVERIFY(windingsDiffer(north, south));
        QVERIFY(!windingsDiffer(north, alsoNorth));
        // A disk passes under a box hung above its plane: winding about that
        // box's centre proves nothing; about the one in the plane it does.
        const Scene hung = test::sceneFromText(R"(
workspace: {min: [-2, -2, -1], max: [2, 2, 1]}
robots:
  - {name: a, shape: {type: disk, radius: 0.1, height: 0.1}, space: R2, start: [-1, 0], goal: [1, 0]}
obstacles:
  - {name: above, shape: {type: box, size: [0.2, 0.2, 0.2]}, pose: {xyz: [0, 0.5, 0.6]}}
  - {name: in plane, shape: {type: box, size: [0.2, 0.2, 0.2]}, pose: {xyz: [0, -0.5, 0]}}
)");
        auto scene = std::make_shared<Scene>(hung);
        Exploration e;
        Diagnostics d;
        QVERIFY(openBundle(scene, scene->fullBundle(), &e, d));
        LevelContext hc(*scene, e.bundle->levels().back(), 0.01);
        const Windings w = windings(*scene, hc, {{-1, 0}, {1, 0}});
        QCOMPARE(w.obstacleInvariant, std::vector<bool>({false, true}));
        QVERIFY(allRigidPlanar(e.bundle->levels().back()));
    }

    void pocketMinimaAreOneClassPerSide() {
        auto c = corridor();
        const double tube = 0.015 * c->context->measure();
        const PathOptimizer optimizer(*c->context);
        // The three ways disk 1 passes north (disk 1 waits, disk 2 waits, both
        // step aside), then their mirror images, optimized to minima: one
        // class per side. Several optimizer seeds, several minima.
        for (unsigned long seed : {7ul, 11ul, 13ul}) {
            std::vector<Path> north, south;
            for (double side : {1.0, -1.0}) {
                auto& out = side > 0 ? north : south;
                for (const Path& p :
                     {waitInPocket(1, side), waitInPocket(2, -side), bothStepAside(side)})
                    out.push_back(
                        optimizer.optimize(p, seed, ompl::base::plannerNonTerminatingCondition()));
            }
            // As the explorer goes: each minimum joins the class it deforms
            // into, as a variant, or starts one. Seed 13's "disk 1 waits" and
            // "both step aside" deform into each other only through "disk 2
            // waits": the variants make the test transitive.
            KnownClasses known(*c->e.scene, *c->context, tube);
            std::vector<int> classes;
            for (size_t i = 0; i < 3; ++i)
                for (const auto* side : {&north, &south}) {
                    const Path& p = (*side)[i];
                    const int cls = known.find(p);
                    if (cls >= 0)
                        known.addVariant(cls, p);
                    classes.push_back(cls >= 0 ? cls : known.add(p));
                }
            QCOMPARE(known.size(), 2);
            QCOMPARE(classes, std::vector<int>({0, 1, 0, 1, 0, 1}));
            int straightFails = 0;
            for (const auto* side : {&north, &south})
                for (size_t i = 0; i < side->size(); ++i)
                    for (size_t k = 0; k < side->size(); ++k)
                        straightFails +=
                            deformable(*c->context, (*side)[i], (*side)[k], 48, tube) ? 0 : 1;
            // What the looser test is for: straight rungs for the full disks
            // part minima of one class.
            QVERIFY(straightFails > 0);
        }
    }

    void variantsAreMembers() {
        auto c = corridor();
        const double tube = 0.015 * c->context->measure();
        KnownClasses known(*c->e.scene, *c->context, tube);
        QCOMPARE(known.add(bothStepAside(1)), 0);
        QCOMPARE(known.find(bothStepAside(-1)), -1);
        // A member, once added, answers for its class.
        known.addVariant(0, bothStepAside(-1));
        QCOMPARE(known.find(bothStepAside(-1)), 0);
        QCOMPARE(known.size(), 1);
        QCOMPARE(known.add(waitInPocket(1, -1)), 1);
        QCOMPARE(known.size(), 2);
    }

    void aDanceDeformsByStaggeredRungs() {
        auto c = corridor();
        const LevelContext& lc = *c->context;
        const auto [minimum, dance] = listedDance();
        QVERIFY(lc.pathValid(minimum, lc.si()));
        QVERIFY(lc.pathValid(dance, lc.si()));
        const Windings w = windings(*c->e.scene, lc, dance);
        QVERIFY(!windingsDiffer(w, windings(*c->e.scene, lc, minimum)));
        // Straight rungs, even for eroded disks and through mixed paths, would
        // swap the disks through each other while both are in their pockets.
        QVERIFY(!deformable(lc, dance, minimum, 48, 0.0, lc.erodedSi()));
        QVERIFY(!deformableThroughMixes(lc, dance, minimum, 48, lc.erodedSi()));
        // Letting one out first, and stepping back along the dance, does not.
        QVERIFY(deformableStaggered(lc, dance, minimum, 48, lc.erodedSi()));
        QVERIFY(deformableStaggered(lc, minimum, dance, 48, lc.erodedSi()));
        KnownClasses known(*c->e.scene, lc, 0.015 * lc.measure());
        known.add(minimum);
        QCOMPARE(known.find(dance), 0);
        // Staggered rungs do not join the two sides: the mirror images of
        // both minima are of the other class, and none deforms into them.
        for (const Path& other : {mirror(minimum), mirror(dance)}) {
            QVERIFY(lc.pathValid(other, lc.si()));
            QVERIFY(!deformableStaggered(lc, dance, other, 48, lc.erodedSi()));
            QVERIFY(!deformableStaggered(lc, minimum, other, 48, lc.erodedSi()));
        }
    }

    void pocketVariantsMeetThroughAWarpedMix() {
        auto c = corridor();
        const LevelContext& lc = *c->context;
        const auto [north, south] =
            listedPair("tests/data/corridor_pocket_timing.json", "north", "south");
        QVERIFY(lc.pathValid(north, lc.si()));
        QVERIFY(lc.pathValid(south, lc.si()));
        QVERIFY(
            !windingsDiffer(windings(*c->e.scene, lc, north), windings(*c->e.scene, lc, south)));
        // Neither straight nor staggered rungs join disk 2 waiting in the
        // north pocket with disk 1 waiting in the south one.
        QVERIFY(!deformable(lc, north, south, 48, 0.0, lc.erodedSi()));
        QVERIFY(!deformableStaggered(lc, north, south, 48, lc.erodedSi()));
        // Both stepping aside does, once disk 1 is a little ahead of its own
        // timing: the mix on the two timings as they are grazes.
        QVERIFY(deformableThroughMixes(lc, north, south, 48, lc.erodedSi()));
        KnownClasses known(*c->e.scene, lc, 0.015 * lc.measure());
        known.add(north);
        QCOMPARE(known.find(south), 0);
        // No mix joins the other side: the mirror images pass south.
        for (const Path& other : {mirror(north), mirror(south)}) {
            QVERIFY(lc.pathValid(other, lc.si()));
            QVERIFY(!deformableThroughMixes(lc, north, other, 48, lc.erodedSi()));
            QVERIFY(!deformableThroughMixes(lc, south, other, 48, lc.erodedSi()));
        }
    }

    void aClassShowsItsShortestMember() {
        auto c = corridor();
        KnownClasses known(*c->e.scene, *c->context, 0.015 * c->context->measure());
        // Two ways of one class (disk 1 passes north), the longer found first.
        Path shorter = waitInPocket(1, 1), longer = bothStepAside(1);
        if (c->context->length(longer) < c->context->length(shorter))
            std::swap(shorter, longer);
        QVERIFY(c->context->length(longer) > c->context->length(shorter));
        QCOMPARE(known.add(longer), 0);
        QVERIFY(known.representative(0) == longer);
        QVERIFY(known.addVariant(0, shorter));
        QVERIFY(known.representative(0) == shorter);
        // A longer variant joins the class but does not stand for it.
        QVERIFY(!known.addVariant(0, longer));
        QVERIFY(known.representative(0) == shorter);
        QCOMPARE(known.find(longer), 0);
        QCOMPARE(known.size(), 1);
    }

    void minimaThatConvergedAfterListingAreCounted() {
        // Three full-level minima of the drones on a tree, seed 2, all
        // listed at e3dc815: the first was replaced by shorter members and
        // polished after the second came, and the two converged (issue #14;
        // since 5f98f49 an expansion takes such a minimum out). The third
        // differs from the first in when each drone passes the trunk: all
        // three pass it left, neither drone turning (by their paths'
        // crossings of the trunk's plane and the parity of their rotations,
        // test_demonstrations' reading), so they are one class, which a path
        // mixing the two drones' motions shows. The bench counts minima the
        // explorer's own test joins (joinedByOwnTest, "joined by own test").
        const auto ex = test::explorerFor("scenes/drones_tree.yaml", "spheres", 1);
        const Scene& scene = ex->scene();
        nlohmann::json j;
        std::ifstream(test::dataPath("drones_joined_minima.json")) >> j;
        const LevelContext& context = ex->level(j["level"].get<int>());
        const auto minima = j["minima"].get<std::vector<Path>>();
        QCOMPARE(minima.size(), size_t(3));
        QVERIFY(!allRigidPlanar(context.level()));  // no windings
        const double tube = kSameMinimumTube * context.measure();
        QVERIFY(deformable(context, minima[0], minima[1], 48, tube));
        // Straight rungs do not join the third; the mix does, checked for
        // the full drones.
        QVERIFY(!deformable(context, minima[0], minima[2], 48, tube));
        QVERIFY(!deformable(context, minima[1], minima[2], 48, tube));
        QVERIFY(deformableThroughMixes(context, minima[0], minima[2], 48, context.si()));
        KnownClasses known(scene, context, tube);
        known.add(minima[0]);
        QCOMPARE(known.find(minima[1]), 0);
        QCOMPARE(known.find(minima[2]), 0);
        QCOMPARE(joinedByOwnTest(scene, context, minima), 2);
        QCOMPARE(joinedByOwnTest(scene, context, {minima[0], minima[2]}), 1);
    }

    void minimaThatDifferInTimingAreOneClass() {
        // Two drones' minima that pass the trunk alike and differ mostly in
        // when each drone moves (drone 1 ahead in the second): neither
        // straight rungs nor mixes join them, re-timed they lie within the
        // tube. A minimum in which one drone turns a full turn is apart
        // (tests/data).
        const auto ex = test::explorerFor("scenes/drones_tree.yaml", "spheres", 1);
        nlohmann::json j;
        std::ifstream(test::dataPath("drones_timing_pairs.json")) >> j;
        const LevelContext& c = ex->level(j["level"].get<int>());
        const auto same = j["same"].get<std::vector<Path>>();
        const auto apart = j["apart"].get<std::vector<Path>>();
        const double tube = kSameMinimumTube * c.measure();
        QVERIFY(!deformable(c, same[0], same[1], 48, tube));
        QVERIFY(!deformableThroughMixes(c, same[0], same[1], 48, c.si()));
        QVERIFY(deformableByRetiming(c, same[0], same[1], 48, tube, c.si()));
        QVERIFY(deformableByRetiming(c, same[1], same[0], 48, tube, c.si()));
        QVERIFY(!deformableByRetiming(c, apart[0], apart[1], 48, tube, c.si()));
        KnownClasses known(ex->scene(), c, tube);
        known.add(same[0]);
        QCOMPARE(known.find(same[1]), 0);
        QCOMPARE(known.find(apart[1]), -1);
        // Re-timing keeps each robot on its track: at 0 it is the resampling,
        // at 1 each drone covers equal lengths of its track per step.
        const Path r0 = retimed(c, same[1], 41, 0.0), r1 = retimed(c, same[1], 41, 1.0);
        QVERIFY(frechetDistance(c, r0, resample(c, same[1], 41)) < 1e-12);
        for (const LevelComponent& part : c.level().components) {
            std::vector<double> steps;
            for (size_t i = 1; i < r1.size(); ++i)
                steps.push_back(
                    std::sqrt(std::pow(r1[i][part.offset] - r1[i - 1][part.offset], 2) +
                              std::pow(r1[i][part.offset + 1] - r1[i - 1][part.offset + 1], 2) +
                              std::pow(r1[i][part.offset + 2] - r1[i - 1][part.offset + 2], 2)));
            const auto [lo, hi] = std::minmax_element(steps.begin(), steps.end());
            QVERIFY2(*hi < 1.5 * *lo + 1e-3, qPrintable(QString("%1 .. %2").arg(*lo).arg(*hi)));
        }
    }

    void aFirstMinimumDoesNotScreenRoutes() {
        // A member added as not screening (a first search's minimum) is left
        // out of the screen for routes, not out of the class test; the first
        // member that joins its class screens.
        auto c = corridor();
        KnownClasses known(*c->e.scene, *c->context, 0.015 * c->context->measure());
        const Path first = waitInPocket(1, 1), route = bothStepAside(1);
        QCOMPARE(known.add(first, false), 0);
        QVERIFY(known.containsByStraightRungs(first) == false);
        QCOMPARE(known.find(first), 0);
        QVERIFY(!known.containsByStraightRungs(mirror(first)));
        known.addVariant(0, first);
        QVERIFY(known.containsByStraightRungs(first));
        QVERIFY(!known.containsByStraightRungs(mirror(first)));
        QCOMPARE(known.find(route), 0);
        // A screening class screens from the start.
        KnownClasses screening(*c->e.scene, *c->context, 0.015 * c->context->measure());
        screening.add(first);
        QVERIFY(screening.containsByStraightRungs(first));
    }

    void aFirstSearchScreensByWindings() {
        // On a planar level a route that winds as a known member does is
        // what a first search skips, screening or not; a mirror is not.
        auto c = corridor();
        KnownClasses known(*c->e.scene, *c->context, 0.015 * c->context->measure());
        known.add(waitInPocket(1, 1), false);
        QVERIFY(known.sharesWindings(waitInPocket(2, -1)));  // disk 1 passes north too
        QVERIFY(!known.sharesWindings(waitInPocket(1, -1)));
        // Off the plane windings tell nothing, so nothing is skipped by them;
        // a first minimum's class there screens once a shorter member
        // replaces it (the class keeps its shortest member only).
        const Scene open3d = test::sceneFromText(R"(
workspace: {min: [-2, -2, -2], max: [2, 2, 2]}
robots:
  - {name: a, shape: {type: sphere, radius: 0.1}, space: R3, start: [-1, 0, 0], goal: [1, 0, 0]}
)");
        auto scene = std::make_shared<Scene>(open3d);
        Exploration e;
        Diagnostics d;
        QVERIFY(openBundle(scene, scene->fullBundle(), &e, d));
        LevelContext lc(*scene, e.bundle->levels().back(), 0.01);
        KnownClasses offPlane(*scene, lc, 0.015 * lc.measure());
        const Path straight{{-1, 0, 0}, {1, 0, 0}}, bent{{-1, 0, 0}, {0, 0, 0.3}, {1, 0, 0}},
            moreBent{{-1, 0, 0}, {0, 0, 0.6}, {1, 0, 0}};
        QCOMPARE(offPlane.add(bent, false), 0);
        QVERIFY(!offPlane.sharesWindings(bent));
        QVERIFY(!offPlane.containsByStraightRungs(straight));
        QVERIFY(!offPlane.addVariant(0, moreBent));
        QVERIFY(!offPlane.containsByStraightRungs(straight));
        QVERIFY(offPlane.addVariant(0, straight));
        QVERIFY(offPlane.representative(0) == straight);
        QVERIFY(offPlane.containsByStraightRungs(bent));
    }

    void theExplorerListsTheShortestMinimumOfAClass() {
        // In the corridor a class's later minima are often shorter than its
        // first: the listed node takes the shorter path, and says so. Often,
        // not always: seeds 1, 3 and 4 improve a node, seed 2 none (its
        // variants of the first class deform into it unoptimized, and are
        // screened out).
        int seedsImproving = 0;
        for (unsigned seed : {1u, 2u, 3u, 4u}) {
            auto c = corridor();
            ExplorerParams params = c->e.scene->params;
            params.seed = seed;
            c->e.params = params;
            std::string error;
            auto explorer = c->e.makeExplorer(&error);
            QVERIFY2(explorer, error.c_str());
            std::map<int, double> firstCost;
            const ExpansionResult r =
                explorer->expand(0, params, ompl::base::plannerNonTerminatingCondition(), {},
                                 [&](int id) { firstCost[id] = explorer->tree().node(id).cost; });
            seedsImproving += r.improved.empty() ? 0 : 1;
            for (int id : r.improved) {
                const MinimumNode& n = explorer->tree().node(id);
                QVERIFY(n.cost < firstCost.at(id));
                QCOMPARE(n.cost, explorer->level(0).length(n.path));
                // Valid as every minimum is: at ten times the checker's
                // resolution (whose steps do not fall on the coarse ones, so
                // a path grazing a wall can pass the one and not the other).
                QVERIFY(c->context->pathValid(n.path, c->context->fineSi()));
            }
        }
        QVERIFY2(seedsImproving >= 2, qPrintable(QString("%1 of 4 seeds").arg(seedsImproving)));
    }
};

QTEST_APPLESS_MAIN(TestEquivalence)
#include "test_equivalence.moc"
