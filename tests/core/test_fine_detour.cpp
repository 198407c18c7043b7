// The optimizer's repair of grazed contacts (minima/FineDetour): a motion
// that the coarse check passes and the fine one refuses gets a short detour
// that the fine check passes, on the same side of the obstacle; a motion
// through the obstacle gets none, and a stop request ends it; a roadmap
// route that grazes is repaired, not dropped.
#include <QtTest>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "ExplorerFor.h"
#include "TestUtil.h"
#include "exploration/Exploration.h"
#include "minima/FineDetour.h"
#include "minima/PathOptimizer.h"
#include "minima/Winding.h"

using namespace mex;

namespace {

/// A disk (radius 0.1) in the plane and a pillar (radius 0.15) at the origin:
/// the disk touches the pillar at centre distance 0.25.
struct Pillar {
    std::shared_ptr<Scene> scene;
    Exploration e;
    std::unique_ptr<LevelContext> context;
};

std::unique_ptr<Pillar> pillar() {
    auto p = std::make_unique<Pillar>();
    p->scene = std::make_shared<Scene>(test::sceneFromText(R"(
workspace: {min: [-1, -1, -0.1], max: [1, 1, 0.1]}
robots:
  - {name: disk, shape: {type: disk, radius: 0.1, height: 0.1}, space: R2, start: [-0.8, 0], goal: [0.8, 0]}
obstacles:
  - {name: pillar, shape: {type: cylinder, radius: 0.15, length: 0.2}, pose: {xyz: [0, 0, 0]}}
)"));
    Diagnostics d;
    if (!openBundle(p->scene, p->scene->fullBundle(), &p->e, d))
        qFatal("%s", d.format().c_str());
    p->context = std::make_unique<LevelContext>(*p->scene, p->e.bundle->levels().back(), 0.01);
    return p;
}

double coarseStep(const LevelContext& c) {
    return c.si()->getStateSpace()->getLongestValidSegmentLength();
}

/// A horizontal motion over the pillar that dents it by less than a coarse
/// step, placed where the coarse check's points miss the dent and the fine
/// check's do not; none if no shift along the line finds one.
std::optional<Path> grazingMotion(const LevelContext& c) {
    const double step = coarseStep(c);
    // The dent is 0.6 coarse steps wide: the fine check (a tenth of a step)
    // sees it wherever it lies, the coarse one only where a point falls in it.
    const double halfWidth = 0.3 * step;
    const double y = std::sqrt(0.25 * 0.25 - halfWidth * halfWidth);
    for (int k = 0; k < 50; ++k) {
        const double shift = step * k / 50.0;
        const Path p = {{-0.5 + shift, y}, {0.5 + shift * 0.7, y}};
        if (c.checkMotion(p[0], p[1], c.si()) && !c.checkMotion(p[0], p[1], c.fineSi()))
            return p;
    }
    return std::nullopt;
}

}  // namespace

class TestFineDetour : public QObject {
    Q_OBJECT

  private slots:
    void detoursAGrazedPillar() {
        auto p = pillar();
        const LevelContext& c = *p->context;
        const std::optional<Path> grazing = grazingMotion(c);
        QVERIFY2(grazing, "no motion found that only the fine check refuses");
        const double length = c.length(*grazing), y = (*grazing)[0][1];
        for (unsigned long seed : {1ul, 2ul, 3ul, 4ul, 5ul}) {
            Path path = *grazing;
            std::mt19937_64 rng(seed);
            QVERIFY(detourFineContacts(c, path, rng, ompl::base::plannerNonTerminatingCondition()));
            QVERIFY(path.size() > 2);
            QVERIFY(c.pathValid(path, c.fineSi()));
            QCOMPARE(path.front(), grazing->front());
            QCOMPARE(path.back(), grazing->back());
            // Short, and over the pillar still: every waypoint a few coarse
            // steps from the line at most, far from the pillar's other side.
            QVERIFY2(c.length(path) < 1.01 * length, qPrintable(QString::number(c.length(path))));
            for (const auto& x : path)
                QVERIFY(std::abs(x[1] - y) < 5.0 * coarseStep(c));
        }
    }

    void noDetourThroughThePillar() {
        // A motion that the coarse check refuses too is no grazed contact:
        // left for the caller, however the detours would chase round it.
        auto p = pillar();
        const LevelContext& c = *p->context;
        Path path = {{-0.5, 0.0}, {0.5, 0.0}};
        QVERIFY(!c.checkMotion(path[0], path[1], c.si()));
        std::mt19937_64 rng(1);
        QVERIFY(!detourFineContacts(c, path, rng, ompl::base::plannerNonTerminatingCondition()));
        QCOMPARE(path.size(), size_t(2));
    }

    void stopsWhenTold() {
        auto p = pillar();
        const LevelContext& c = *p->context;
        const std::optional<Path> grazing = grazingMotion(c);
        QVERIFY(grazing);
        Path path = *grazing;
        std::mt19937_64 rng(1);
        QVERIFY(!detourFineContacts(c, path, rng,
                                    ompl::base::PlannerTerminationCondition([] { return true; })));
    }

    void aRouteThatGrazesIsRepairedNotDropped() {
        // A roadmap route of the tee whose own motions the fine check
        // refuses, where no descent round and no blend toward it passes
        // either: the optimizer detours the route's contacts and descends
        // from there, in the route's class, where it returned no path.
        const auto ex = test::explorerFor("scenes/solovey_tee.yaml", "321", 1);
        nlohmann::json j;
        std::ifstream(test::dataPath("tee_grazing_route.json")) >> j;
        const LevelContext& c = ex->level(j["level"].get<int>());
        const Path route = j["route"].get<Path>();
        QVERIFY(c.pathValid(route, c.si()));
        QVERIFY(!c.pathValid(route, c.fineSi()));
        const Path opt = PathOptimizer(c).optimize(route, j["seed"].get<unsigned long>());
        QVERIFY(!opt.empty());
        QVERIFY(c.pathValid(opt, c.fineSi()));
        QVERIFY(c.length(opt) < c.length(route));
        QVERIFY(!windingsDiffer(windings(ex->scene(), c, route), windings(ex->scene(), c, opt)));
    }

    void optimizedPathsPassTheFineCheck() {
        // The optimizer's result is certified at the fine resolution, whether
        // it needed detours or not, and is as short as the taut route over
        // the pillar allows (the straight legs to the tangent points and the
        // arc between them, for the disk's centre on a circle of 0.25).
        auto p = pillar();
        const LevelContext& c = *p->context;
        const double r = 0.25, d = 0.8, tangent = std::sqrt(d * d - r * r);
        const double optimum = 2.0 * tangent + r * (M_PI - 2.0 * std::acos(r / d));
        const PathOptimizer optimizer(c);
        for (unsigned long seed : {1ul, 2ul, 3ul}) {
            const Path over = {{-0.8, 0.0}, {-0.3, 0.4}, {0.3, 0.4}, {0.8, 0.0}};
            const Path opt = optimizer.optimize(over, seed);
            QVERIFY(c.pathValid(opt, c.fineSi()));
            QVERIFY(c.length(opt) >= optimum - 1e-6);
            QVERIFY2(c.length(opt) < 1.005 * optimum,
                     qPrintable(QString("%1 vs %2").arg(c.length(opt)).arg(optimum)));
        }
    }
};

QTEST_APPLESS_MAIN(TestFineDetour)
#include "test_fine_detour.moc"
