// Routes by winding signature (roadmap/WindingRoutes): one shortest route
// per combination of winding numbers, certified different by the windings,
// cheapest first, loops left out on request. On a hand-made ring about a
// pillar, whose routes are known by construction, and on the roadmap the
// explorer grows for four crossing disks, whose 24 passing orders are 24
// winding signatures.
#include <QtTest>

#include "TestUtil.h"
#include "bench/Fidelity.h"
#include "exploration/Exploration.h"
#include "minima/Cycling.h"
#include "minima/Winding.h"
#include "roadmap/Roadmap.h"
#include "roadmap/SparseRoadmap.h"
#include "roadmap/WindingRoutes.h"

using namespace mex;

namespace {

struct Problem {
    Exploration e;
    std::unique_ptr<LevelContext> context;
};

std::unique_ptr<Problem> open(const std::string& scene) {
    auto p = std::make_unique<Problem>();
    Diagnostics d;
    if (!openScene(test::sourcePath("scenes/" + scene), {}, &p->e, d) ||
        !openBundle(p->e.scene, p->e.scene->fullBundle(), &p->e, d))
        qFatal("%s", d.format().c_str());
    p->context = std::make_unique<LevelContext>(*p->e.scene, p->e.bundle->levels().back(), 0.01);
    return p;
}

/// Whether every pair of \p routes is certified different by its windings.
bool pairwiseDifferent(const Scene& scene, const LevelContext& c, const Roadmap& g,
                       const std::vector<std::vector<int>>& routes) {
    std::vector<Windings> w;
    for (const auto& r : routes)
        w.push_back(windings(scene, c, g.toPath(r)));
    for (size_t i = 0; i < w.size(); ++i)
        for (size_t j = i + 1; j < w.size(); ++j)
            if (!windingsDiffer(w[i], w[j]))
                return false;
    return true;
}

double routeLength(const Roadmap& g, const std::vector<int>& r) {
    double sum = 0.0;
    for (size_t i = 1; i < r.size(); ++i)
        sum += g.distance(r[i - 1], r[i]);
    return sum;
}

}  // namespace

class TestWindingRoutes : public QObject {
    Q_OBJECT
  private slots:
    void ringAboutAPillar() {
        // The disk's start and goal, and a ring of four vertices about the
        // pillar at (0, 0.3): below it (the straight line's side) and above.
        auto p = open("fidelity/pillar_beside.yaml");
        Roadmap g(*p->context);
        const int s = g.addVertex({-0.8, 0.0}), t = g.addVertex({0.8, 0.0});
        const int w = g.addVertex({-0.4, 0.3}), n = g.addVertex({0.0, 0.7}),
                  e = g.addVertex({0.4, 0.3}), south = g.addVertex({0.0, -0.1});
        for (auto [a, b] : {std::pair{s, w},
                            {s, south},
                            {w, n},
                            {n, e},
                            {e, south},
                            {south, w},
                            {e, t},
                            {south, t}})
            g.addEdge(a, b);
        const Scene& scene = *p->e.scene;
        // With no limit on winding, loops about the pillar come too: a full
        // turn more, or less, than either way past it.
        const WindingRoutes all(scene, g, s, t);
        QVERIFY2(all.routes().size() > 2, qPrintable(QString::number(all.routes().size())));
        QVERIFY(pairwiseDifferent(scene, *p->context, g, all.routes()));
        QCOMPARE(all.routes().front(), g.shortestPath(s, t));
        for (size_t i = 1; i < all.routes().size(); ++i)
            QVERIFY(routeLength(g, all.routes()[i - 1]) <= routeLength(g, all.routes()[i]));
        // Without loops: below the pillar and above it, exactly.
        const WindingRoutes twoWays(scene, g, s, t, kCyclingWinding);
        QCOMPARE(static_cast<int>(twoWays.routes().size()), 2);
        QCOMPARE(twoWays.routes()[0], (std::vector<int>{s, south, t}));
        QCOMPARE(twoWays.routes()[1], (std::vector<int>{s, w, n, e, t}));
        for (const auto& r : twoWays.routes())
            QVERIFY(!cycles(scene, *p->context, g.toPath(r)));
    }

    void fourCrossingDisksEveryOrderOnce() {
        // A sparse roadmap of the four disks holds all 24 passing orders;
        // the routes reach each, as the oracle counts them, with windings
        // that tell every two apart. (In the explorer, Yen's routes alone
        // reached 22 of them with seed 4 before their cap of 3500 routes.)
        const FidelityCase* c = findFidelityCase("fidelity/four_crossing_disks.yaml");
        QVERIFY(c);
        auto p = open(c->scene);
        const Scene& scene = *p->e.scene;
        const Level& level = p->e.bundle->levels().back();
        SparseRoadmap sparse(*p->context, 0.15 * p->context->measure());
        sparse.setStartGoal(level.start, level.goal);
        std::mt19937_64 rng(4);
        std::vector<double> x(level.reals());
        for (int k = 0; k < 20000; ++k) {
            p->context->sampler().sample(rng, x.data());
            if (p->context->isValid(x))
                sparse.add(x);
        }
        QVERIFY(sparse.solved());
        const WindingRoutes routes(scene, sparse.graph(), sparse.start(), sparse.goal(),
                                   kCyclingWinding);
        QVERIFY(pairwiseDifferent(scene, *p->context, sparse.graph(), routes.routes()));
        std::set<std::string> orders;
        for (const auto& r : routes.routes())
            orders.insert(classOf(*c, scene, level, sparse.graph().toPath(r)));
        int found = 0;
        for (const std::string& t : c->truth)
            found += orders.count(t) ? 1 : 0;
        QCOMPARE(found, static_cast<int>(c->truth.size()));
    }
};

QTEST_GUILESS_MAIN(TestWindingRoutes)
#include "test_winding_routes.moc"
