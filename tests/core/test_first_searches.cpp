// First searches (Explorer::Search::First) on a planar level: the shortest
// route of each winding signature is a class not yet listed however long it
// is, so a first search lists it as soon as the roadmap holds it, unless its
// minimum costs more than the slack over the cheapest listed one (then a
// poor member of a class that shorter routes hold too waits for the later
// searches). A first search with a candidate to spare optimizes a fresh
// tree search's route too, which often lies in a class the young roadmap
// lacks. Judged by the fidelity oracle's windings, not by the explorer's
// own class test; nothing here depends on machine speed. Off the plane, an
// early search lists a level's first minimum before the level's first
// sample, from the expanded minimum lifted (LiftedRoute) and repaired by
// tree searches where it collides.
#include <QtTest>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "ExplorerFor.h"
#include "bench/Fidelity.h"
#include "explorer/Explorer.h"
#include "roadmap/LiftedRoute.h"

using namespace mex;

namespace {

/// The Bhattacharya square's bundle level under its base level's cheapest
/// minimum, explored with the scene's parameters and \p seed.
struct BundleLevel {
    std::unique_ptr<Explorer> ex;
    int parent = -1;          ///< The expanded base minimum.
    long samples = 0;         ///< Samples the bundle level's expansion drew.
    std::vector<int> minima;  ///< Its minima.
};

BundleLevel exploreBundleLevel(unsigned seed) {
    BundleLevel b;
    b.ex = test::explorerFor("scenes/bhattacharya_square.yaml", "disks12", seed);
    b.ex->expand(0);
    b.parent = b.ex->tree().cheapestChild(0);
    if (b.parent < 0)
        return b;
    b.samples = b.ex->expand(b.parent).samples;
    b.minima = b.ex->tree().node(b.parent).children;
    return b;
}

/// Distinct non-cycling oracle signatures of \p b's minima; \p cycling
/// counts the cycling ones.
std::set<std::string> signatures(const BundleLevel& b, int* cycling) {
    std::set<std::string> found;
    *cycling = 0;
    const Level& level = b.ex->bundle().levels().back();
    for (int id : b.minima) {
        const WindingClass w = windingClass(b.ex->scene(), level, b.ex->tree().node(id).path);
        if (w.cycling)
            ++*cycling;
        else
            found.insert(w.signature);
    }
    return found;
}

}  // namespace

class TestFirstSearches : public QObject {
    Q_OBJECT
  private slots:
    void everyClassListedBeforeSamplingEnds() {
        // Seeds whose fourth class (disk 3 passing both others on the far
        // side, a route 1.7 times the shortest until the roadmap nears
        // saturation) came only at the last search at 26a1c50.
        for (unsigned seed : {2u, 3u, 4u}) {
            const BundleLevel b = exploreBundleLevel(seed);
            int cycling = 0;
            const auto classes = signatures(b, &cycling);
            QVERIFY2(classes.size() == 4 && b.minima.size() == 4 && cycling == 0,
                     qPrintable(QString("seed %1: %2 minima, %3 classes, %4 cycling")
                                    .arg(seed)
                                    .arg(b.minima.size())
                                    .arg(classes.size())
                                    .arg(cycling)));
            for (int id : b.minima) {
                const long at = b.ex->tree().node(id).samplesWhenFound;
                QVERIFY2(at < b.samples, qPrintable(QString("seed %1: minimum %2 at %3 of %4")
                                                        .arg(seed)
                                                        .arg(id)
                                                        .arg(at)
                                                        .arg(b.samples)));
            }
        }
    }

    void aLongRoutesPoorMinimumIsNotListed() {
        // Seeds whose first searches optimized a long route into a 2.8
        // minimum (the cheapest listed about 1.6): listed, it stood beside
        // the 1.85 member of its windings that the last search found.
        for (unsigned seed : {11u, 14u}) {
            const BundleLevel b = exploreBundleLevel(seed);
            int cycling = 0;
            const auto classes = signatures(b, &cycling);
            QVERIFY2(classes.size() == 4 && b.minima.size() == 4,
                     qPrintable(QString("seed %1: %2 minima, %3 classes")
                                    .arg(seed)
                                    .arg(b.minima.size())
                                    .arg(classes.size())));
            for (int id : b.minima)
                QVERIFY2(b.ex->tree().node(id).cost < 2.2,
                         qPrintable(QString("seed %1: minimum of cost %2")
                                        .arg(seed)
                                        .arg(b.ex->tree().node(id).cost)));
        }
    }

    void aTreeRouteListsAClassTheYoungRoadmapLacks() {
        // Two disks crossing: at the roadmap's first join it holds routes
        // of one passing order only with most seeds, and the other order
        // waited for the samples to double (with 2 of seeds 1-8 both were
        // listed at the join before tree routes, with all 8 after).
        int atJoin = 0;
        for (unsigned seed = 1; seed <= 8; ++seed) {
            auto ex = test::explorerFor("scenes/crossing_disks.yaml", "", seed);
            ex->expand(0);
            const std::vector<int>& minima = ex->tree().node(0).children;
            std::set<std::string> classes;
            for (int id : minima)
                classes.insert(windingClass(ex->scene(), ex->bundle().levels().back(),
                                            ex->tree().node(id).path)
                                   .signature);
            QVERIFY2(classes.size() == 2 && minima.size() == 2,
                     qPrintable(QString("seed %1: %2 minima, %3 classes")
                                    .arg(seed)
                                    .arg(minima.size())
                                    .arg(classes.size())));
            atJoin += ex->tree().node(minima[0]).samplesWhenFound ==
                              ex->tree().node(minima[1]).samplesWhenFound
                          ? 1
                          : 0;
        }
        QVERIFY2(atJoin >= 6, qPrintable(QString("both classes at the first join with %1 of 8 "
                                                 "seeds")
                                             .arg(atJoin)));
    }

    void offThePlaneAnEarlySearchListsBeforeSampling() {
        // The drones' full level (12 dof): its roadmap joins start and goal
        // after a median 338 samples (bench, 10 seeds, at f48eb8b), where an
        // early search's routes, the expanded minimum lifted and repaired,
        // give a minimum that projects onto it before the first sample. One
        // minimum per expansion, so that each level ends at its first.
        for (unsigned seed : {1u, 2u, 3u}) {
            auto ex = test::explorerFor("scenes/drones_tree.yaml", "spheres", seed,
                                        [](ExplorerParams& p) { p.minimaPerExpansion = 1; });
            int node = 0;
            for (int level = 0; level < 2 && node >= 0; ++level) {
                ex->expand(node);
                node = ex->tree().cheapestChild(node);
            }
            QVERIFY2(node >= 0, qPrintable(QString("seed %1: no second-level minimum").arg(seed)));
            const ExpansionResult r = ex->expand(node);
            const std::vector<int>& minima = ex->tree().node(node).children;
            QVERIFY2(minima.size() == 1, qPrintable(QString("seed %1: %2 full-level minima (%3)")
                                                        .arg(seed)
                                                        .arg(minima.size())
                                                        .arg(QString::fromStdString(r.message))));
            const MinimumNode& m = ex->tree().node(minima.front());
            QCOMPARE(m.level, 2);
            // Listed by the early search before any sample (Explorer::kEarlyAt;
            // a first search at a join would list it at the join's count),
            // and the expansion then ended: one minimum was wanted.
            QCOMPARE(m.samplesWhenFound, 0l);
            QCOMPARE(r.samples, 0l);
            const LevelContext& c = ex->level(2);
            QVERIFY(c.pathValid(m.path, c.fineSi()));
            // Both drones fly it flat: the lift's fiber is the identity all
            // along, and the optimizer straightened what the repair turned.
            for (const auto& x : m.path)
                for (int drone = 0; drone < 2; ++drone)
                    QVERIFY2(std::abs(x[7 * drone + 6]) > std::cos(0.01),
                             qPrintable(QString("seed %1: drone %2 turns").arg(seed).arg(drone)));
        }
    }

    void aLiftKeepsItsValidEnds() {
        // Full-level minima of the drones (tests/data), projected onto the
        // spheres' level and lifted back. The flat way, lifted with the
        // drones unturned as they start and end, is itself again: valid all
        // along. The way that turns drone 2 to pass closer to the trunk
        // collides there, flat: the lift keeps the valid stretches before
        // and after, and targets for its repair lie about the stretch
        // between them, their fibers near the identity.
        const auto ex = test::explorerFor("scenes/drones_tree.yaml", "spheres", 1);
        nlohmann::json j;
        std::ifstream(test::dataPath("drones_lifted_minima.json")) >> j;
        const auto flatWay = j["flat"].get<Path>(), closerWay = j["closer"].get<Path>();
        const LevelContext &base = ex->level(1), &top = ex->level(2);
        auto projected = [&](const Path& p) {
            Path out;
            for (const auto& x : p) {
                std::vector<double> y(base.level().reals());
                ex->bundle().project(1, x.data(), y.data());
                out.push_back(y);
            }
            return out;
        };
        const double step = 0.1;
        const LiftedRoute flat(ex->bundle(), 2, base, top, projected(flatWay), step);
        QVERIFY(flat.valid());
        QVERIFY(flat.path().size() >= 2.0 * base.length(projected(flatWay)) / step);
        QVERIFY(top.distance(flat.path().front(), top.level().start) < 1e-12);
        QVERIFY(top.distance(flat.path().back(), top.level().goal) < 1e-12);
        QVERIFY(top.pathValid(flat.path(), top.si()));

        const Path turned = projected(closerWay);
        const LiftedRoute lift(ex->bundle(), 2, base, top, turned, step);
        QVERIFY(!lift.valid());
        const Path prefix = lift.prefix(), suffix = lift.suffix();
        QVERIFY(!prefix.empty() && !suffix.empty());
        QVERIFY(prefix.size() + suffix.size() + 2 < lift.path().size());
        QVERIFY(top.distance(prefix.front(), lift.path()[1]) < 1e-12);
        QVERIFY(top.distance(suffix.front(), lift.path()[lift.path().size() - 2]) < 1e-12);
        for (const Path* chain : {&prefix, &suffix})
            for (const auto& x : *chain)
                QVERIFY(top.isValid(x));
        // The stretch between, on the base level: drone 2 passes the trunk
        // there (|x| small), not near start or goal.
        const std::vector<double>& gapStart = lift.path()[prefix.size()];
        QVERIFY(std::abs(gapStart[7]) < 0.6);
        Rng rng(5);
        int drawn = 0;
        for (int i = 0; i < 200; ++i) {
            std::vector<double> x;
            if (!lift.sampleGap(rng, 0.05, x))
                continue;
            ++drawn;
            QCOMPARE(x.size(), size_t(top.level().reals()));
            QVERIFY(std::abs(x[0]) < 0.8 && std::abs(x[7]) < 0.8);  // by the trunk, not at the ends
            for (int drone = 0; drone < 2; ++drone) {
                const double angle = 2.0 * std::acos(std::min(1.0, std::abs(x[7 * drone + 6])));
                QVERIFY(angle <= LiftedRoute::kFiberSpread * M_PI + 1e-9);
            }
        }
        QVERIFY(drawn > 100);
    }
};

QTEST_GUILESS_MAIN(TestFirstSearches)
#include "test_first_searches.moc"
