// Fiber-bundle suggestion: the candidates made from a scene's structure are
// admissible by the editor's rule on every shipped scene, reduce each kind of
// robot as documented, and their trial ranking is the same for the same seed
// and sample budget.
#include <QtTest>

#include <set>

#include "SceneTextUtil.h"
#include "TestUtil.h"
#include "bench/BundleRanking.h"
#include "bundle/BundleCandidates.h"
#include "bundle/FiberBundle.h"

using namespace mex;

namespace {

/// Whether \p a and \p b have the same levels (names and per-level lists aside).
bool sameLevels(BundleSpec a, const BundleSpec& b) {
    a.name = b.name;
    a.expected = b.expected;
    a.samples = b.samples;
    return test::sameBundle(a, b);
}

Scene load(const std::string& rel) {
    Diagnostics d;
    return loadScene(test::sourcePath(rel), d);
}

}  // namespace

class TestSuggest : public QObject {
    Q_OBJECT
  private slots:
    void everyShippedSceneGetsAdmissibleCandidates_data();
    void everyShippedSceneGetsAdmissibleCandidates();
    void proxiesFollowTheRobotsKind();
    void ordersBySizeAndInteraction();
    void rankingIsReproducible_data();
    void rankingIsReproducible();
};

void TestSuggest::everyShippedSceneGetsAdmissibleCandidates_data() {
    QTest::addColumn<QString>("file");
    const QDir scenes(QString(MEX_SOURCE_DIR) + "/scenes");
    for (const QString& f : scenes.entryList({"*.yaml"}, QDir::Files))
        QTest::newRow(qPrintable(f)) << "scenes/" + f;
    QTest::newRow("omplapp/pillars_planar.cfg") << "scenes/omplapp/pillars_planar.cfg";
    QTest::newRow("omplapp/windows.cfg") << "scenes/omplapp/windows.cfg";
}

void TestSuggest::everyShippedSceneGetsAdmissibleCandidates() {
    QFETCH(QString, file);
    const Scene s = load(file.toStdString());
    int rejected = -1;
    const auto candidates = suggestBundles(s, &rejected);
    QVERIFY(rejected >= 0);
    std::set<std::string> names;
    const LevelSpec full = s.fullBundle().levels.front();
    for (const BundleCandidate& c : candidates) {
        QVERIFY2(names.insert(c.bundle.name).second, c.bundle.name.c_str());
        QVERIFY(!c.recipe.empty());
        Diagnostics d;
        QVERIFY2(validateBundle(s, c.bundle, d), (c.bundle.name + ": " + d.format()).c_str());
        QVERIFY(c.bundle.levels.size() >= 2);
        QVERIFY(sameLevels(BundleSpec{"", {c.bundle.levels.back()}, {}, {}, {}},
                           BundleSpec{"", {full}, {}, {}, {}}));
        for (const BundleSpec& own : s.bundles)
            QVERIFY2(!sameLevels(c.bundle, own), c.bundle.name.c_str());
        for (const BundleCandidate& other : candidates)
            QVERIFY(&other == &c || !sameLevels(other.bundle, c.bundle));
    }
    // Every scene with a robot that has a stand-in gets at least one sequence
    // besides its own, unless its own are all there is to propose.
    if (s.robots.size() > 1 || s.robots[0].space.kind == SpaceKind::SE2 ||
        s.robots[0].space.kind == SpaceKind::SE3)
        QVERIFY2(!candidates.empty() || file.contains("solovey_tee"), qPrintable(file));
}

void TestSuggest::proxiesFollowTheRobotsKind() {
    ComponentSpec c;
    const Scene drones = load("scenes/drones_tree.yaml");  // SE3 quadrotors
    QVERIFY(coarsestProxy(drones, 0, &c));
    QCOMPARE(c.geometry.kind, GeometrySpec::Kind::Sphere);
    QCOMPARE(c.space, (SpaceSpec{SpaceKind::R3, 0}));
    const Scene mobile = load("scenes/manipulators_crossing.yaml");  // SE2xR6
    QVERIFY(coarsestProxy(mobile, 0, &c));
    QCOMPARE(c.space, (SpaceSpec{SpaceKind::R2, 0}));
    const Scene arms = load("scenes/drone_manipulators.yaml");  // R7 arms and a drone
    QVERIFY(coarsestProxy(arms, 0, &c));
    QCOMPARE(c.geometry.kind, GeometrySpec::Kind::Links);
    QCOMPARE(c.geometry.links, 3);
    QCOMPARE(c.space, (SpaceSpec{SpaceKind::Rn, 3}));
    const Scene disks = load("scenes/crossing_disks.yaml");  // segments: nothing smaller
    QVERIFY(!coarsestProxy(disks, 0, &c));
    const Scene car = load("scenes/omplapp/pillars_planar.cfg");  // an SE2 mesh
    QVERIFY(coarsestProxy(car, 0, &c));
    QCOMPARE(c.space, (SpaceSpec{SpaceKind::R2, 0}));
    // The car as its inscribed disk, then the car: admissible, and proposed.
    const auto candidates = suggestBundles(car);
    QCOMPARE(candidates.size(), size_t(1));
    QCOMPARE(candidates[0].bundle.levels.size(), size_t(2));
    QCOMPARE(candidates[0].bundle.levels[0].components[0].space, (SpaceSpec{SpaceKind::R2, 0}));
    // The paper's hand-made drone sequence is what "proxies one by one" makes,
    // so it is not proposed again.
    for (const BundleCandidate& d : suggestBundles(drones))
        QVERIFY(d.bundle.name.rfind("proxies one by one", 0) != 0);
}

void TestSuggest::ordersBySizeAndInteraction() {
    // Two R7 arms and a drone: the arms are larger than the drone.
    const Scene s = load("scenes/drone_manipulators.yaml");
    const auto orders = robotOrders(s);
    QCOMPARE(orders.front().first, std::string("as listed"));
    QCOMPARE(orders.front().second, (std::vector<int>{0, 1, 2}));
    bool bySize = false;
    for (const auto& [name, order] : orders) {
        QCOMPARE(order.size(), size_t(3));
        if (name == "by size") {
            bySize = true;
            QCOMPARE(order.back(), s.robotIndex("drone"));
        }
    }
    // By size equals the listed order (the drone is listed last) and is not repeated.
    QVERIFY(!bySize);
    QVERIFY(orders.size() >= 1 && orders.size() <= 3);
}

void TestSuggest::rankingIsReproducible_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("crossing disks") << "scenes/crossing_disks.yaml";
    QTest::newRow("three spheres") << "scenes/three_spheres.yaml";
}

void TestSuggest::rankingIsReproducible() {
    QFETCH(QString, file);
    auto scene = std::make_shared<const Scene>(load(file.toStdString()));
    const auto candidates = suggestBundles(*scene);
    TrialSettings settings;
    settings.samples = 500;
    settings.seed = 3;
    int calls = 0;
    const auto a = rankBundles(scene, candidates, settings, [&calls](int, int) { ++calls; });
    const auto b = rankBundles(scene, candidates, settings);
    QCOMPARE(a.size(), candidates.size() + scene->bundles.size());
    QCOMPARE(calls, int(a.size()));
    for (std::size_t i = 0; i < a.size(); ++i) {
        QCOMPARE(a[i].candidate.bundle.name, b[i].candidate.bundle.name);
        QCOMPARE(a[i].checks, b[i].checks);
        QCOMPARE(a[i].fullMinima, b[i].fullMinima);
        QVERIFY(a[i].checks > 0);
    }
    // Best first by the documented rule.
    for (std::size_t i = 0; i + 1 < a.size(); ++i) {
        QVERIFY(a[i].reachedFull >= a[i + 1].reachedFull);
        if (a[i].reachedFull == a[i + 1].reachedFull) {
            QVERIFY(a[i].fullMinima >= a[i + 1].fullMinima);
            if (a[i].fullMinima == a[i + 1].fullMinima)
                QVERIFY(a[i].checks <= a[i + 1].checks);
        }
    }
    QVERIFY(a.front().reachedFull);
}

QTEST_GUILESS_MAIN(TestSuggest)
#include "test_suggest.moc"
