// Fiber bundles: every projection type of DESIGN.md's table, and
// lift(project(x), fiber(x)) == x for each; the level spaces of every kind
// copy flat reals as OMPL's own copy does.
#include <QtTest>
#include <random>
#include <set>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include "TestUtil.h"
#include "bundle/FiberBundle.h"
#include "spaces/LevelSpace.h"

#include "spaces/ConfigurationSampler.h"
#include "spaces/LevelContext.h"
#include "spaces/RobotProductSpace.h"

using namespace mex;

namespace {

const char* kAllSpaces = R"(
workspace: {min: [-5, -5, -5], max: [5, 5, 5]}
robots:
  - {name: line, shape: {type: disk, radius: 0.1}, space: R1-line, start: [0, 0], goal: [1, 0]}
  - {name: disk, shape: {type: disk, radius: 0.1}, space: R2, start: [0, 1], goal: [1, 1]}
  - {name: ball, shape: {type: sphere, radius: 0.1}, space: R3, start: [0, 2, 0], goal: [1, 2, 0]}
  - {name: car, shape: {type: box, size: [0.4, 0.2, 0.1]}, space: SE2, start: [0, 3, 0], goal: [1, 3, 0]}
  - {name: drone, shape: {type: box, size: [0.3, 0.3, 0.1]}, space: SE3, start: [0, 4, 0, 0, 0, 0], goal: [1, 4, 0, 0, 0, 0]}
  - {name: arm, urdf: two_link.urdf, space: R2, start: [0, 0], goal: [1, 0], base: {xyz: [3, 0, 0]}}
  - {name: spinner, urdf: two_continuous.urdf, space: SO2^2, start: [0, 0], goal: [1, 1], base: {xyz: [3, 2, 0]}}
  - {name: mobile, urdf: two_continuous.urdf, space: SE2xR2, start: [-3, 0, 0, 0, 0], goal: [-3, 1, 0, 1, 1]}
  - {name: flyer, urdf: two_link.urdf, space: SE3xR2, start: [-3, -3, 0, 0, 0, 0, 0, 0], goal: [-3, -2, 0, 0, 0, 0, 1, 1]}
bundles:
  - name: first
    levels:
      - - line
        - {robot: ball, geometry: sphere, space: R3}
        - {robot: car, geometry: sphere, space: R2}
        - {robot: drone, geometry: sphere, space: R3}
        - {robot: arm, geometry: {links: 1}, space: R1}
        - {robot: spinner, geometry: {links: 1}, space: SO2^1}
        - {robot: mobile, geometry: {links: 0}, space: SE2}
        - {robot: flyer, geometry: {links: 1}, space: SE3xR1}
  - name: second
    levels:
      - - {robot: mobile, geometry: {links: 0}, space: R2}
        - {robot: flyer, geometry: sphere, space: R3}
      - - {robot: mobile, geometry: {links: 1}, space: SE2xR1}
        - {robot: flyer, geometry: {links: 0}, space: SE3}
  - name: third
    levels:
      - - {robot: mobile, geometry: {links: 0}, space: R2}
        - {robot: flyer, geometry: sphere, space: R3}
)";

/// Two uniform configurations of \p level, or one and another a hair from
/// it (\p near): the sampler's quaternions are unit, its angles wrapped.
std::pair<std::vector<double>, std::vector<double>> statePair(const Scene& scene,
                                                              const Level& level, Rng& rng,
                                                              bool near) {
    const ConfigurationSampler sampler(scene, level);
    std::vector<double> a(static_cast<size_t>(level.reals())), b(a.size());
    sampler.sample(rng, a.data());
    sampler.sample(rng, b.data());
    if (near) {
        std::normal_distribution<double> gauss(0.0, 1e-7);
        for (size_t i = 0; i < a.size(); ++i)
            b[i] = a[i] + gauss(rng);
        sampler.normalize(b.data());
    }
    return {a, b};
}

}  // namespace

class TestBundle : public QObject {
    Q_OBJECT
  private slots:
    void everyProjectionType();
    void roundTrip();
    void startAndGoalProjected();
    void robotMustStay();
    void aLevelMustSimplify();
    void levelSpacesCopyRealsAsOmplDoes();
    void realsDistanceIsOmplsToTheLastBit();
    void flatMotionIsOmplsInterpolationToTheLastBit();
    void realsBoundsAreOmpls();
    void flatMotionChecksAreOmpls();
};

void TestBundle::everyProjectionType() {
    const Scene s = test::sceneFromText(kAllSpaces);
    std::set<std::string> seen;
    for (const char* name : {"first", "second", "third"}) {
        Diagnostics d;
        auto fb = FiberBundle::build(s, *s.bundle(name), d);
        QVERIFY2(fb, d.format().c_str());
        for (int k = 0; k + 1 < fb->size(); ++k) {
            const Level& up = fb->levels()[k + 1];
            for (size_t i = 0; i < up.components.size(); ++i) {
                const auto* b = fb->levels()[k].component(up.components[i].robot);
                seen.insert(fb->projections(k)[i].describe(up.components[i].space,
                                                           b ? &b->space : nullptr));
            }
        }
    }
    for (const char* want : {"identity", "R2->{}", "SE2->R2", "SE3->R3", "R2->R1", "SO2^2->SO2^1",
                             "SE2xR2->SE2", "SE3xR2->SE3xR1", "SE2xR1->R2", "SE2xR2->SE2xR1",
                             "SE3xR2->SE3", "SE2xR2->R2", "SE3xR2->R3"})
        QVERIFY2(seen.count(want), want);
}

void TestBundle::roundTrip() {
    const Scene s = test::sceneFromText(kAllSpaces);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-2, 2);
    for (const char* name : {"first", "second", "third"}) {
        Diagnostics d;
        auto fb = FiberBundle::build(s, *s.bundle(name), d);
        for (int k = 0; k + 1 < fb->size(); ++k) {
            const int n = fb->levels()[k + 1].reals(), m = fb->levels()[k].reals(),
                      f = fb->fiberReals(k);
            int dropped = 0;
            for (const auto& p : fb->projections(k))
                dropped += p.bundleReals - (p.baseOffset >= 0 ? p.keep : 0);
            QCOMPARE(f, dropped);
            QCOMPARE(m + f, n);
            for (int trial = 0; trial < 20; ++trial) {
                std::vector<double> x(n), base(m), fib(f), back(n);
                for (double& v : x)
                    v = u(rng);
                fb->project(k, x.data(), base.data());
                fb->fiber(k, x.data(), fib.data());
                fb->lift(k, base.data(), fib.data(), back.data());
                QCOMPARE(back, x);
                // The base part is what the level below sees of the robot.
                for (size_t i = 0; i < fb->levels()[k + 1].components.size(); ++i) {
                    const auto& p = fb->projections(k)[i];
                    for (int j = 0; p.baseOffset >= 0 && j < p.keep; ++j)
                        QCOMPARE(base[p.baseOffset + j], x[p.bundleOffset + j]);
                }
            }
        }
    }
}

void TestBundle::startAndGoalProjected() {
    const Scene s = test::sceneFromText(kAllSpaces);
    Diagnostics d;
    auto fb = FiberBundle::build(s, *s.bundle("second"), d);
    QVERIFY(fb);
    for (int k = 0; k + 1 < fb->size(); ++k) {
        std::vector<double> p(fb->levels()[k].reals());
        fb->project(k, fb->levels()[k + 1].start.data(), p.data());
        QCOMPARE(p, fb->levels()[k].start);
        fb->project(k, fb->levels()[k + 1].goal.data(), p.data());
        QCOMPARE(p, fb->levels()[k].goal);
    }
    QCOMPARE(fb->levels()[0].dof(), 5);   // R2 + R3
    QCOMPARE(fb->levels()[1].dof(), 10);  // SE2xR1 + SE3
    QCOMPARE(fb->levels()[2].dof(), 1 + 2 + 3 + 3 + 6 + 2 + 2 + 5 + 8);
}

void TestBundle::robotMustStay() {
    const std::string yaml =
        std::string(kAllSpaces).substr(0, std::string(kAllSpaces).find("bundles:")) +
        "bundles:\n  - name: bad\n    levels:\n      - [disk, line]\n      - [line]\n";
    // The loader loads; admissibility is checked where bundles are built.
    Diagnostics d;
    const Scene scene = loadSceneFromString(yaml, "stay.yaml", MEX_TEST_DATA, d);
    Diagnostics built;
    QVERIFY(!FiberBundle::build(scene, *scene.bundle("bad"), built));
    QVERIFY2(
        built.format().find("robot 'disk' is on level 1 but not on level 2") != std::string::npos,
        built.format().c_str());
    QVERIFY(!validateBundle(scene, *scene.bundle("bad"), d));
}

void TestBundle::aLevelMustSimplify() {
    // A level repeating the one below it (the editor's Add makes one) is
    // refused with its line; changing its geometry or space makes it a level.
    const std::string head =
        std::string(kAllSpaces).substr(0, std::string(kAllSpaces).find("bundles:")) + "bundles:\n";
    Diagnostics d;
    const Scene twice = loadSceneFromString(
        head + "  - name: twice\n    levels:\n      - [disk, line]\n      - [disk, line]\n",
        "twice.yaml", MEX_TEST_DATA, d);
    Diagnostics built;
    QVERIFY(!FiberBundle::build(twice, *twice.bundle("twice"), built));
    QVERIFY2(built.format().find("twice.yaml:") != std::string::npos &&
                 built.format().find("level 2 is the same as level 1") != std::string::npos,
             built.format().c_str());
    const Scene grown = loadSceneFromString(
        head +
            "  - name: grown\n    levels:\n      - [{robot: car, geometry: sphere, space: R2}]\n"
            "      - [{robot: car, geometry: sphere, space: SE2}]\n"
            "      - [car]\n",
        "grown.yaml", MEX_TEST_DATA, d);
    Diagnostics fine;
    QVERIFY2(FiberBundle::build(grown, *grown.bundle("grown"), fine), fine.format().c_str());
}

void TestBundle::levelSpacesCopyRealsAsOmplDoes() {
    // fromReals()/toReals() copy a block of values per leaf space; OMPL's
    // copyFromReals()/copyToReals() go value by value. Both must agree on
    // every level, the full one holding every kind of space.
    const Scene s = test::sceneFromText(kAllSpaces);
    Diagnostics d;
    auto fb = FiberBundle::build(s, *s.bundle("first"), d);
    QVERIFY2(fb, d.format().c_str());
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (const Level& level : fb->levels()) {
        const auto si = makeSpaceInformation(s, level, nullptr, 0.01);
        const auto& space = *si->getStateSpace();
        QCOMPARE(static_cast<int>(space.getValueLocations().size()), level.reals());
        ompl::base::State* ours = space.allocState();
        ompl::base::State* theirs = space.allocState();
        for (int trial = 0; trial < 20; ++trial) {
            std::vector<double> x(static_cast<size_t>(level.reals()));
            for (double& v : x)
                v = u(rng);
            fromReals(space, x, ours);
            space.copyFromReals(theirs, x);
            std::vector<double> back, omplBack;
            space.copyToReals(omplBack, ours);
            QVERIFY(omplBack == x);  // every value where OMPL looks for it
            toReals(space, theirs, back);
            QVERIFY(back == x);
        }
        space.freeState(ours);
        space.freeState(theirs);
    }
}

void TestBundle::realsDistanceIsOmplsToTheLastBit() {
    // Every level measures distances on the reals; the result must be
    // OMPL's own, bit for bit, or a seed's tree would change with the path
    // taken to a distance.
    const Scene s = test::sceneFromText(kAllSpaces);
    Diagnostics d;
    auto third = FiberBundle::build(s, *s.bundle("third"), d);
    auto first = FiberBundle::build(s, *s.bundle("first"), d);
    QVERIFY2(third && first, d.format().c_str());
    // A disk in R2 and a sphere in R3; then SE2, SE3, SO2^n and SE3xRn.
    for (const Level* level : {&third->levels()[0], &first->levels().back()}) {
        const auto si = makeSpaceInformation(s, *level, nullptr, 0.01);
        const auto& space = *si->getStateSpace();
        QVERIFY(distanceOnReals(space));
        Rng rng(9);
        for (int trial = 0; trial < 1000; ++trial) {
            const auto [a, b] = statePair(s, *level, rng, trial % 2 == 1);  // near and far
            ompl::base::ScopedState<> sa(si), sb(si);
            fromReals(space, a, sa.get());
            fromReals(space, b, sb.get());
            const double ours = realsDistance(space, a.data(), b.data());
            const double ompl = space.distance(sa.get(), sb.get());
            QVERIFY2(ours == ompl,
                     qPrintable(QString("%1 vs %2").arg(ours, 0, 'g', 17).arg(ompl, 0, 'g', 17)));
        }
    }
}

void TestBundle::flatMotionIsOmplsInterpolationToTheLastBit() {
    // Motions are checked at points interpolated on flat reals, each
    // rotation's arc computed once per motion: every point must be OMPL's
    // own interpolation's, or a seed's tree would change with the path.
    const Scene s = test::sceneFromText(kAllSpaces);
    Diagnostics d;
    auto first = FiberBundle::build(s, *s.bundle("first"), d);
    auto second = FiberBundle::build(s, *s.bundle("second"), d);
    QVERIFY2(first && second, d.format().c_str());
    for (const Level* level : {&first->levels().back(), &second->levels().back()}) {
        const auto si = makeSpaceInformation(s, *level, nullptr, 0.01);
        const auto& space = *si->getStateSpace();
        const RobotProductSpace* flat = flatSpace(space);
        QVERIFY(flat);
        Rng rng(11);
        RobotProductSpace::Motion motion;
        ompl::base::ScopedState<> sa(si), sb(si), sx(si);
        std::vector<double> ours(static_cast<size_t>(level->reals())), theirs;
        for (int trial = 0; trial < 300; ++trial) {
            // Far, near, and from a configuration to itself (no arc at all).
            auto [a, b] = statePair(s, *level, rng, trial % 3 == 1);
            if (trial % 3 == 2)
                b = a;
            fromReals(space, a, sa.get());
            fromReals(space, b, sb.get());
            motion.reset(*flat, a.data(), b.data());
            for (double t : {0.0, 1e-3, 0.25, 0.5, 0.7, 1.0}) {
                motion.at(t, ours.data());
                space.interpolate(sa.get(), sb.get(), t, sx.get());
                space.copyToReals(theirs, sx.get());
                QVERIFY2(ours == theirs, qPrintable(QString("trial %1, t %2").arg(trial).arg(t)));
            }
        }
    }
}

void TestBundle::realsBoundsAreOmpls() {
    // The flat bounds check must refuse what OMPL's satisfiesBounds()
    // refuses and pass what it passes, at the bounds' very edges too.
    const Scene s = test::sceneFromText(kAllSpaces);
    Diagnostics d;
    auto first = FiberBundle::build(s, *s.bundle("first"), d);
    QVERIFY2(first, d.format().c_str());
    const auto si = makeSpaceInformation(s, first->levels().back(), nullptr, 0.01);
    const auto& space = *si->getStateSpace();
    const RobotProductSpace* flat = flatSpace(space);
    QVERIFY(flat);
    Rng rng(13);
    ompl::base::ScopedState<> sx(si);
    int refused = 0;
    // The workspace's and the line's bounds (OMPL allows them an epsilon),
    // and pi (SO(2) allows none).
    const double edges[] = {M_PI, -M_PI, 5.0, -5.0, 1.0, 0.0};
    for (int trial = 0; trial < 2000; ++trial) {
        std::vector<double> x = statePair(s, first->levels().back(), rng, false).first;
        // Move a few values onto or a few ulps past an edge, or scale one a
        // hair (a quaternion's unit norm).
        const int moves = std::uniform_int_distribution<int>(0, 3)(rng);
        for (int m = 0; m < moves; ++m) {
            double& v = x[std::uniform_int_distribution<size_t>(0, x.size() - 1)(rng)];
            const int pick = std::uniform_int_distribution<int>(0, 6)(rng);
            const int ulps = std::uniform_int_distribution<int>(-3, 3)(rng);
            if (pick == 6) {
                v *= 1.0 + ulps * 4e-10;
                continue;
            }
            v = edges[pick];
            for (int k = 0; k < std::abs(ulps); ++k)
                v = std::nextafter(v, ulps > 0 ? 1e9 : -1e9);
        }
        fromReals(space, x, sx.get());
        const bool ompl = space.satisfiesBounds(sx.get());
        refused += ompl ? 0 : 1;
        QVERIFY2(flat->realsInBounds(x.data()) == ompl, qPrintable(QString("trial %1").arg(trial)));
    }
    QVERIFY(refused > 100 && refused < 1900);  // both verdicts were tested
}

void TestBundle::flatMotionChecksAreOmpls() {
    // The level's motion validator checks a motion's points on flat reals;
    // OMPL's own validator, interpolating states, must reach the same
    // verdict on every motion (the same points, the same checker), among
    // obstacles that refuse some of them, on levels with SE(2), SE(3) and
    // SO(2) robots. A wrong checker, layout or bound fails it; that the
    // points are OMPL's is flatMotionIsOmplsInterpolationToTheLastBit's
    // (a point set shifted by a step's fraction passes here).
    const Scene s = test::sceneFromText(std::string(kAllSpaces) + R"(
obstacles:
  - {name: post, shape: {type: box, size: [0.6, 0.6, 3.0]}, pose: {xyz: [-3, -1.5, 0], rpy: [0, 0, 0.4]}}
  - {name: globe, shape: {type: sphere, radius: 0.5}, pose: {xyz: [-2.3, -3, 0]}}
  - {name: slab, shape: {type: box, size: [1.5, 0.2, 3.0]}, pose: {xyz: [-3.5, 0.6, 0]}}
  - {name: disc, shape: {type: cylinder, radius: 0.4, length: 3.0}, pose: {xyz: [3.4, 1.0, 0]}}
  - {name: wall, shape: {type: box, size: [0.02, 10, 10]}, pose: {xyz: [1.5, 0, 0], rpy: [0, 0, 0.3]}}
  - {name: floor, shape: {type: box, size: [10, 10, 0.02]}, pose: {xyz: [0, 0, -1]}}
)");
    Diagnostics d;
    auto first = FiberBundle::build(s, *s.bundle("first"), d);
    QVERIFY2(first, d.format().c_str());
    for (const Level* level : {&first->levels().front(), &first->levels().back()}) {
        const LevelContext c(s, *level, 0.01);
        QVERIFY(flatSpace(*c.si()->getStateSpace()));
        ompl::base::DiscreteMotionValidator omplValidator(c.si());
        Rng rng(17);
        std::normal_distribution<double> gauss(0.0, 0.8);
        int passed = 0, refused = 0;
        std::vector<double> a(static_cast<size_t>(level->reals())), b(a.size());
        while (passed + refused < 400) {
            c.sampler().sample(rng, a.data());
            for (size_t i = 0; i < a.size(); ++i)
                b[i] = a[i] + gauss(rng);
            c.sampler().normalize(b.data());
            if (!c.isValid(a) || !c.isValid(b))
                continue;
            const bool ours = c.checkMotion(a, b);
            const auto sa = c.state(a), sb = c.state(b);
            QCOMPARE(ours, omplValidator.checkMotion(sa.get(), sb.get()));
            QCOMPARE(c.checkBetween(a, b, c.si()), ours);  // b is valid
            (ours ? passed : refused)++;
        }
        QVERIFY2(passed > 40 && refused > 40,
                 qPrintable(QString("%1 passed, %2 refused").arg(passed).arg(refused)));
    }
}

QTEST_APPLESS_MAIN(TestBundle)
#include "test_bundle.moc"
