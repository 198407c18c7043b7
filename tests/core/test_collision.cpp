// Collision checking: analytic cases against their closed forms, FCL paths,
// self-collision of a chain, and that absent robots are never checked.
#include <QtTest>

#include <random>

#include "TestUtil.h"
#include "bundle/FiberBundle.h"
#include "collision/CollisionChecker.h"
#include "collision/CollisionGeometry.h"
#include "spaces/LevelContext.h"

using namespace mex;

namespace {

const char* kTwoDisks = R"(
workspace: {min: [-2, -2, -1], max: [2, 2, 1]}
robots:
  - {name: a, shape: {type: disk, radius: 0.2}, space: R2, start: [0, 0], goal: [1, 0]}
  - {name: b, shape: {type: disk, radius: 0.3}, space: R2, start: [1, 1], goal: [0, 1]}
obstacles:
  - {name: wall, shape: {type: box, size: [0.2, 1.0, 0.5]}, pose: {xyz: [-1.5, 0, 0], rpy: [0, 0, 0.5]}}
bundles:
  - name: a-only
    levels: [[a]]
)";

const char* kSphereBox = R"(
workspace: {min: [-3, -3, -3], max: [3, 3, 3]}
robots:
  - {name: s, shape: {type: sphere, radius: 0.25}, space: R3, start: [2, 2, 2], goal: [2, 2, 2.5]}
  - {name: c, shape: {type: capsule, radius: 0.1, length: 0.6}, space: SE3, start: [-2, -2, -2, 0, 0, 0], goal: [-2, -2, -2, 0, 0, 0]}
obstacles:
  - {name: box, shape: {type: box, size: [1, 2, 0.5]}, pose: {xyz: [0, 0, 0]}}
)";

}  // namespace

class TestCollision : public QObject {
    Q_OBJECT
  private slots:
    void disksAtDistance_data();
    void disksAtDistance();
    void sphereAgainstBox_data();
    void sphereAgainstBox();
    void capsuleThroughFcl();
    void rotatedWallIsAnalyticAndExact();
    void absentRobotNeverChecked();
    void chainSelfCollision();
    void separatingAxesAgreeWithFcl();
    void chainBoxesKeepEveryVerdict();
    void motionBetweenLeavesTheEndToTheCaller();
};

void TestCollision::disksAtDistance_data() {
    QTest::addColumn<double>("d");
    QTest::addColumn<bool>("collide");
    // radius sum 0.5
    QTest::newRow("far") << 1.0 << false;
    QTest::newRow("just apart") << 0.5001 << false;
    QTest::newRow("just overlapping") << 0.4999 << true;
    QTest::newRow("concentric") << 0.0 << true;
}

void TestCollision::disksAtDistance() {
    QFETCH(double, d);
    QFETCH(bool, collide);
    const Scene s = test::sceneFromText(kTwoDisks);
    Diagnostics diag;
    auto fb = FiberBundle::build(s, s.fullBundle(), diag);
    QVERIFY(fb);
    CollisionChecker checker(s, fb->levels()[0]);
    const double x[4] = {0.3, 0.1, 0.3 + d / std::sqrt(2.0), 0.1 + d / std::sqrt(2.0)};
    QCOMPARE(!checker.isValid(x), collide);
}

void TestCollision::sphereAgainstBox_data() {
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("y");
    QTest::addColumn<double>("z");
    QTest::addColumn<bool>("collide");
    // Box half extents 0.5, 1, 0.25; sphere radius 0.25.
    QTest::newRow("face, apart") << 0.76 << 0.0 << 0.0 << false;
    QTest::newRow("face, touching") << 0.74 << 0.0 << 0.0 << true;
    QTest::newRow("top, apart") << 0.0 << 0.0 << 0.51 << false;
    QTest::newRow("top, overlapping") << 0.0 << 0.5 << 0.49 << true;
    const double c = 0.25 / std::sqrt(3.0);
    QTest::newRow("corner, apart") << 0.5 + c + 1e-3 << 1.0 + c + 1e-3 << 0.25 + c + 1e-3 << false;
    QTest::newRow("corner, overlapping")
        << 0.5 + c - 1e-3 << 1.0 + c - 1e-3 << 0.25 + c - 1e-3 << true;
    QTest::newRow("inside") << 0.1 << 0.2 << 0.0 << true;
}

void TestCollision::sphereAgainstBox() {
    QFETCH(double, x);
    QFETCH(double, y);
    QFETCH(double, z);
    QFETCH(bool, collide);
    const Scene s = test::sceneFromText(kSphereBox);
    Diagnostics d;
    auto fb = FiberBundle::build(s, s.fullBundle(), d);
    QVERIFY(fb);
    CollisionChecker checker(s, fb->levels()[0]);
    const double cfg[10] = {x, y, z, -2, -2, -2, 0, 0, 0, 1};
    QCOMPARE(!checker.isValid(cfg), collide);
}

void TestCollision::capsuleThroughFcl() {
    const Scene s = test::sceneFromText(kSphereBox);
    Diagnostics d;
    auto fb = FiberBundle::build(s, s.fullBundle(), d);
    CollisionChecker checker(s, fb->levels()[0]);
    // Capsule along z (length 0.6 + caps 0.1) above the box top at z = 0.25.
    double cfg[10] = {2, 2, 2, 0, 0, 0.66, 0, 0, 0, 1};
    QVERIFY(checker.isValid(cfg));
    cfg[5] = 0.6;
    QVERIFY(!checker.isValid(cfg));
    // Tipped on its side (90 degrees about x), it lies flat: 0.1 above the top is enough.
    const double h = std::sqrt(0.5);
    double side[10] = {2, 2, 2, 0, 0, 0.36, h, 0, 0, h};
    QVERIFY(checker.isValid(side));
    side[5] = 0.34;
    QVERIFY(!checker.isValid(side));
    QCOMPARE(checker.firstCollision(side), std::string("c / box"));
}

void TestCollision::rotatedWallIsAnalyticAndExact() {
    const Scene s = test::sceneFromText(kTwoDisks);
    Diagnostics d;
    auto fb = FiberBundle::build(s, s.fullBundle(), d);
    CollisionChecker checker(s, fb->levels()[0]);
    // Wall: centre (-1.5, 0), rotated by 0.5 rad, half thickness 0.1. Disk a (r 0.2)
    // placed along the wall's normal at distance 0.1 + 0.2 +- 1e-4.
    const Eigen::Vector2d n(std::cos(0.5), std::sin(0.5));
    for (double eps : {1e-4, -1e-4}) {
        const Eigen::Vector2d p = Eigen::Vector2d(-1.5, 0) + (0.3 + eps) * n;
        const double x[4] = {p.x(), p.y(), 1.5, 1.5};
        QCOMPARE(checker.isValid(x), eps > 0);
    }
}

void TestCollision::absentRobotNeverChecked() {
    const Scene s = test::sceneFromText(kTwoDisks);
    Diagnostics d;
    auto fb = FiberBundle::build(s, *s.bundle("a-only"), d);
    QVERIFY2(fb, d.format().c_str());
    QCOMPARE(fb->levels()[0].components.size(), size_t(1));
    CollisionChecker base(s, fb->levels()[0]);
    CollisionChecker full(s, fb->levels()[1]);
    // Robot b stands at (1, 1); a on top of it is free on the base level only.
    const double aOnB[2] = {1.0, 1.0};
    QVERIFY(base.isValid(aOnB));
    const double both[4] = {1.0, 1.0, 1.0, 1.0};
    QVERIFY(!full.isValid(both));
    QCOMPARE(full.firstCollision(both), std::string("b / a"));
}

void TestCollision::chainSelfCollision() {
    const std::string yaml =
        "robots:\n  - name: arm\n    urdf: two_link.urdf\n    space: R2\n"
        "    start: [0, 0]\n    goal: [1, 0]\n";
    const Scene s = test::sceneFromText(yaml);
    Diagnostics d;
    auto fb = FiberBundle::build(s, s.fullBundle(), d);
    CollisionChecker checker(s, fb->levels()[0]);
    // base-l2 is the only pair that is neither joined nor touching at zero.
    QCOMPARE(checker.selfPairs(0), 1);
    const double straight[2] = {0.0, 0.0};
    QVERIFY(checker.isValid(straight));
    // Folding l2 back over l1 brings it across the base box.
    const double folded[2] = {0.0, 3.1};
    QVERIFY(!checker.isValid(folded));
    QCOMPARE(checker.firstCollision(folded), std::string("arm.base / arm.l2"));
}

void TestCollision::separatingAxesAgreeWithFcl() {
    // Random pairs of boxes, cylinders, capsules and spheres at random poses:
    // the separating-axis pre-test, the exact box-box answer and the sphere's
    // distance to a round shape must give FCL's answer every time, near
    // contact included (poses drawn so that about half the pairs touch).
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0), len(0.05, 0.8);
    auto pose = [&] {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.linear() =
            Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized())
                .toRotationMatrix();
        t.translation() = 0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng));
        return t;
    };
    auto shape = [&](int kind) {
        Shape s;
        const ShapeType kinds[4] = {ShapeType::Box, ShapeType::Cylinder, ShapeType::Capsule,
                                    ShapeType::Sphere};
        s.type = kinds[kind];
        s.size = Eigen::Vector3d(len(rng), len(rng), len(rng));
        s.radius = 0.3 * len(rng);
        s.length = len(rng);
        return CollisionGeometry::make(s);
    };
    int hits = 0, misses = 0;
    for (int i = 0; i < 20000; ++i) {
        const auto a = shape(i % 4), b = shape((i / 4) % 4);
        const Eigen::Isometry3d ta = pose(), tb = pose();
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        fcl::collide(a->fcl.get(), ta, b->fcl.get(), tb, request, result);
        const bool ours = shapesCollide(*a, ta, *b, tb);
        QVERIFY2(ours == result.isCollision(), qPrintable(QString("pair %1").arg(i)));
        (ours ? hits : misses)++;
    }
    QVERIFY(hits > 2000);
    QVERIFY(misses > 2000);
    // Touching faces of two axis-aligned boxes, just apart and just overlapping.
    Shape unit;
    unit.type = ShapeType::Box;
    unit.size = Eigen::Vector3d::Ones();
    const auto box = CollisionGeometry::make(unit);
    Eigen::Isometry3d near = Eigen::Isometry3d::Identity();
    near.translation().x() = 1.0 + 1e-6;
    QVERIFY(!shapesCollide(*box, Eigen::Isometry3d::Identity(), *box, near));
    near.translation().x() = 1.0 - 1e-6;
    QVERIFY(shapesCollide(*box, Eigen::Isometry3d::Identity(), *box, near));
    // Parallel and coaxial round shapes (the axes' distance test has no
    // unique closest points there), just apart and just overlapping.
    for (ShapeType type : {ShapeType::Cylinder, ShapeType::Capsule}) {
        Shape rod;
        rod.type = type;
        rod.radius = 0.1;
        rod.length = 0.6;
        const auto g = CollisionGeometry::make(rod);
        const double ends = type == ShapeType::Capsule ? 0.8 : 0.6;  // coaxial, touching
        for (const auto& [offset, hit] :
             std::vector<std::pair<Eigen::Vector3d, bool>>{{{0.2 + 1e-6, 0, 0.3}, false},
                                                           {{0.2 - 1e-6, 0, 0.3}, true},
                                                           {{0, 0, ends + 1e-6}, false},
                                                           {{0, 0, ends - 1e-6}, true}}) {
            Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
            t.translation() = offset;
            QCOMPARE(shapesCollide(*g, Eigen::Isometry3d::Identity(), *g, t), hit);
        }
    }
}

void TestCollision::motionBetweenLeavesTheEndToTheCaller() {
    // checkBetween() is checkMotion() less the check of the end: for a valid
    // end both agree, for an invalid one checkBetween() says whether the
    // points strictly between are free, each checked by hand here at the
    // validator's own points.
    const Scene s = test::sceneFromText(kTwoDisks);
    Diagnostics d;
    auto fb = FiberBundle::build(s, *s.bundle("a-only"), d);
    QVERIFY2(fb, d.format().c_str());
    const LevelContext c(s, fb->levels()[0], 0.01);
    const auto& space = c.si()->getStateSpace();
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    int endOnly = 0, free = 0, blocked = 0;
    for (int i = 0; i < 4000; ++i) {
        const std::vector<double> a{u(rng), u(rng)};
        // Ends near the wall at (-1.5, 0), where some collide alone.
        const std::vector<double> b{-1.5 + 0.25 * u(rng), 0.25 * u(rng)};
        if (!c.isValid(a))
            continue;
        const auto sa = c.state(a), sb = c.state(b);
        const unsigned n = space->validSegmentCount(sa.get(), sb.get());
        bool interior = true;
        for (unsigned k = 1; k < n && interior; ++k)
            interior = c.isValid(c.interpolate(a, b, double(k) / n));
        QCOMPARE(c.checkBetween(a, b, c.si()), interior);
        QCOMPARE(c.checkMotion(a, b), interior && c.isValid(b));
        endOnly += interior && !c.isValid(b) ? 1 : 0;
        (interior ? free : blocked)++;
    }
    QVERIFY(endOnly > 10);
    QVERIFY(free > 100);
    QVERIFY(blocked > 100);
}

void TestCollision::chainBoxesKeepEveryVerdict() {
    // Two 7-dof arms 0.5 m apart (the shipped arm), a tilted post beside
    // them, and a sphere robot among them: the checker skips the pairs of
    // shapes and obstacles outside each chain's box, so its verdict must be
    // that of each arm alone without obstacles (its self-collisions) and of
    // every other pair of shapes, and of shape and obstacle, tested one by one.
    const std::string arm = MEX_SOURCE_DIR "/assets/robots/arm7.urdf";
    const std::string robots =
        "workspace: {min: [-1.5, -1.5, 0], max: [1.5, 1.5, 1.6]}\n"
        "robots:\n"
        "  - {name: a, urdf: " +
        arm +
        ", space: R7, base: {xyz: [0, -0.25, 0]},\n"
        "     start: [0, 0, 0, 0, 0, 0, 0], goal: [0, 0, 0, 0, 0, 0, 0]}\n"
        "  - {name: b, urdf: " +
        arm +
        ", space: R7, base: {xyz: [0, 0.25, 0]},\n"
        "     start: [0, 0, 0, 0, 0, 0, 0], goal: [0, 0, 0, 0, 0, 0, 0]}\n"
        "  - {name: c, shape: {type: sphere, radius: 0.12}, space: R3,\n"
        "     start: [1, 1, 1], goal: [1, 1, 1]}\n"
        "bundles:\n"
        "  - {name: a-first, levels: [[a]]}\n"
        "  - {name: b-first, levels: [[b]]}\n";
    const std::string obstacles =
        "obstacles:\n"
        "  - {name: floor, shape: {type: box, size: [3, 3, 0.1]}, pose: {xyz: [0, 0, -0.051]}}\n"
        "  - {name: post, shape: {type: box, size: [0.1, 0.3, 0.6]},\n"
        "     pose: {xyz: [0.45, 0.05, 0.5], rpy: [0.3, 0.2, 0.7]}}\n";
    const Scene s = test::sceneFromText(robots + obstacles), bare = test::sceneFromText(robots);
    Diagnostics d;
    auto full = FiberBundle::build(s, *s.bundle("a-first"), d);
    auto fa = FiberBundle::build(bare, *bare.bundle("a-first"), d);
    auto fb = FiberBundle::build(bare, *bare.bundle("b-first"), d);
    QVERIFY2(full && fa && fb, d.format().c_str());
    const Level& all = full->levels()[1];
    QCOMPARE(all.reals(), 17);
    CollisionChecker checker(s, all), selfA(bare, fa->levels()[0]), selfB(bare, fb->levels()[0]);
    using Placed = std::pair<std::shared_ptr<const CollisionGeometry>, Eigen::Isometry3d>;
    auto shapes = [&](int robot, const double* x) {
        const LevelComponent& c = *all.component(robot);
        std::vector<Eigen::Isometry3d> links;
        c.linkPoses(s, x, links);
        std::vector<Placed> out;
        for (size_t l = 0; l < links.size(); ++l)
            for (const Shape& sh : c.model->links()[l].collisions)
                out.emplace_back(CollisionGeometry::make(sh), links[l] * sh.origin);
        return out;
    };
    auto touch = [](const std::vector<Placed>& p, const std::vector<Placed>& q) {
        for (const auto& [ga, ta] : p)
            for (const auto& [gb, tb] : q)
                if (shapesCollide(*ga, ta, *gb, tb))
                    return true;
        return false;
    };
    std::vector<Placed> world;
    for (const Obstacle& o : s.obstacles)
        world.emplace_back(CollisionGeometry::make(o.shape), o.shape.origin);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-2.5, 2.5), v(-0.8, 0.8), h(0.0, 1.2);
    int between = 0, post = 0, sphere = 0, free = 0;
    for (int i = 0; i < 4000; ++i) {
        double x[17];
        for (int k = 0; k < 14; ++k)
            x[k] = u(rng);
        x[14] = v(rng), x[15] = v(rng), x[16] = h(rng);
        const auto A = shapes(0, x), B = shapes(1, x), C = shapes(2, x);
        const bool ab = touch(A, B), obstacle = touch(A, world) || touch(B, world);
        const bool c = touch(C, A) || touch(C, B) || touch(C, world);
        const bool expected = selfA.isValid(x) && selfB.isValid(x + 7) && !ab && !obstacle && !c;
        QVERIFY2(checker.isValid(x) == expected, qPrintable(QString("configuration %1").arg(i)));
        between += ab ? 1 : 0;
        post += touch(A, {world[1]}) || touch(B, {world[1]}) ? 1 : 0;
        sphere += touch(C, A) || touch(C, B) ? 1 : 0;
        free += expected ? 1 : 0;
    }
    QVERIFY(between > 200);  // the arms reach each other often,
    QVERIFY(post > 100);     // the post,
    QVERIFY(sphere > 100);   // and the sphere
    QVERIFY(free > 100);
}

QTEST_APPLESS_MAIN(TestCollision)
#include "test_collision.moc"
