// The paper's demonstrations (section 4) as shipped scenes: with each
// scene's parameters (a sample budget, or the stopping rule) and seeds 1, 2
// and 3 or more (issue #14: a result holds when it holds over seeds), the
// explorer expands the cheapest minimum level by level (as `explore
// --auto`), and each level reaches the paper's count of distinct minima
// where this implementation does; the minima are told apart by a property
// of their paths, not only counted, and below a minimum that the seed chose,
// relative to that minimum.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <set>

#include "TestUtil.h"
#include "bench/Benchmark.h"
#include "explorer/Explorer.h"

using namespace mex;

namespace {

struct Auto {
    std::unique_ptr<Explorer> ex;
    std::vector<int> expanded;  ///< The node expanded on each level.
    /// Children of the node expanded on level k.
    const std::vector<int>& minima(int k) const { return ex->tree().node(expanded[k]).children; }
    const Path& path(int id) const { return ex->tree().node(id).path; }
};

/// Explores \p bundle of scene \p file with its parameters, and with \p seed in
/// place of its seed when that is not 0.
Auto explore(const std::string& file, const std::string& bundle, unsigned seed = 0) {
    Diagnostics d;
    auto scene = std::make_shared<Scene>(loadScene(test::sourcePath(file), d));
    auto fb = FiberBundle::build(*scene, *scene->bundle(bundle), d);
    if (!fb)
        qFatal("%s", d.format().c_str());
    Auto a;
    ExplorerParams params = scene->params;
    if (seed != 0)
        params.seed = seed;
    a.ex = std::make_unique<Explorer>(scene, fb, params);
    int node = 0;
    for (;;) {
        a.ex->expand(node);
        a.expanded.push_back(node);
        const int next = a.ex->tree().cheapestChild(node);
        if (next < 0 || a.ex->tree().node(next).level + 1 >= fb->size())
            break;
        node = next;
    }
    return a;
}

/// The seeds every demonstration is explored with.
const unsigned kSeeds[] = {1u, 2u, 3u};

/// Every minimum of level k runs from start to goal and is valid at ten
/// times the resolution, and no two are one class by the explorer's own
/// test (minima that converged after they were listed are taken out).
void verifyLevel(const Auto& a, int k) {
    const LevelContext& c = a.ex->level(k);
    std::vector<Path> paths;
    for (int id : a.minima(k)) {
        const Path& p = a.path(id);
        QVERIFY(c.distance(p.front(), c.level().start) < 1e-9);
        QVERIFY(c.distance(p.back(), c.level().goal) < 1e-9);
        QVERIFY2(c.pathValid(p, c.fineSi()), qPrintable(QString("minimum %1 not valid").arg(id)));
        paths.push_back(p);
    }
    QVERIFY2(joinedByOwnTest(a.ex->scene(), c, paths) == 0,
             qPrintable(QString("level %1: minima of one class listed apart").arg(k + 1)));
}

/// Total signed angle swept by the vector from robot A's position (reals
/// a, a+1) to robot B's (b, b+1) along a path: +-pi for passing each other.
double relativeWinding(const Path& p, int a, int b) {
    double total = 0.0;
    for (size_t i = 1; i < p.size(); ++i) {
        const double x0 = p[i - 1][b] - p[i - 1][a], y0 = p[i - 1][b + 1] - p[i - 1][a + 1];
        const double x1 = p[i][b] - p[i][a], y1 = p[i][b + 1] - p[i][a + 1];
        total += std::atan2(x0 * y1 - y0 * x1, x0 * x1 + y0 * y1);
    }
    return total;
}

/// Where a drone (reals o, o+1, o+2: x, y, z) passes the trunk's plane
/// x = 0, as the side of the trunk and the height band: "left"/"right" below
/// the branches (z < 1.2), "left crown"/"right crown" among branches and
/// crown, "over" above the crown (z > 2.2). Empty if it never crosses.
std::string trunkPassage(const Path& p, int o) {
    for (size_t i = 1; i < p.size(); ++i) {
        const double x0 = p[i - 1][o], x1 = p[i][o];
        if (!(x0 < 0.0 && x1 >= 0.0))
            continue;
        const double t = -x0 / (x1 - x0);
        const double y = p[i - 1][o + 1] + t * (p[i][o + 1] - p[i - 1][o + 1]);
        const double z = p[i - 1][o + 2] + t * (p[i][o + 2] - p[i - 1][o + 2]);
        if (z > 2.2)
            return "over";
        const std::string side = y > 0.0 ? "left" : "right";
        return z < 1.2 ? side : side + " crown";
    }
    return {};
}

}  // namespace

class TestDemonstrations : public QObject {
    Q_OBJECT
  private slots:
    void soloveyTee123();
    void soloveyTee321();
    void bhattacharyaSquare();
    void dronesTree();
    void twoArmTorso();
    void manipulatorsCrossing();
    void droneThroughManipulators();
};

void TestDemonstrations::soloveyTee123() {
    for (unsigned seed : kSeeds) {
        const Auto a = explore("scenes/solovey_tee.yaml", "123", seed);
        QCOMPARE(a.expanded.size(), size_t(3));
        for (int k = 0; k < 3; ++k) {
            QVERIFY2(a.minima(k).size() >= 1,  // paper: one per level
                     qPrintable(QString("seed %1, level %2").arg(seed).arg(k + 1)));
            verifyLevel(a, k);
        }
        // On the full problem disk 3 (reals 4, 5) ends where disk 1 started: the order reversed.
        const Path& p = a.path(a.minima(2).front());
        QVERIFY(p.back()[4] < -0.4 && p.back()[0] > 0.4);
    }
}

void TestDemonstrations::soloveyTee321() {
    // No sample budget since 24 Dec 2026: the stopping rule. Both ways into
    // the stem (below) with 19 of seeds 1-20 (`explore --bundle 321 --auto
    // --seed S --json`; seed 2 lists three minima with disk 3 deepest, and
    // the disk-1 minimum that the old 40000-sample budget gave it is not
    // among the last search's 250 routes of the grown roadmap). With that
    // budget: 18 of 20 (seeds 5 and 19 missed one). So over five seeds,
    // four at least.
    int seedsWithBoth = 0;
    for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
        const Auto a = explore("scenes/solovey_tee.yaml", "321", seed);
        QCOMPARE(a.expanded.size(), size_t(3));
        for (int k = 0; k < 3; ++k) {
            QVERIFY(a.minima(k).size() >= 1);
            verifyLevel(a, k);
        }
        // Paper: two minima on the full problem. Disks 1 and 3 swap sides
        // past disk 2, so two of the disks wait in the stem, one above the
        // other: ours are told apart by which disk goes deepest into it.
        // Which two disks those are depends on the second level's minimum
        // that the seed makes the cheapest: disks 2 and 3 below the one seeds
        // 1 and 3 expand (disk 2 first into the stem with disk 3 below it,
        // or disk 2 stepping aside so that disk 3 goes in first), disks 1
        // and 3 below seed 2's.
        std::set<int> deepest;
        for (int id : a.minima(2)) {
            double top = -1.0;
            int disk = 0;
            for (const auto& x : a.path(id))
                for (int d = 0; d < 3; ++d)
                    if (x[2 * d + 1] > top) {
                        top = x[2 * d + 1];
                        disk = d + 1;
                    }
            // Disk centres stay below 0.08 in the corridor; above it is the stem.
            QVERIFY2(top > 0.1, qPrintable(QString("seed %1: minimum %2 never enters the stem "
                                                   "(top %3)")
                                               .arg(seed)
                                               .arg(id)
                                               .arg(top)));
            deepest.insert(disk);
        }
        // Both classes (issue #14: the one with disk 2 deepest was missed
        // with seed 1 until pocket variants of one class were merged, which
        // left room under the minima cap for it).
        QVERIFY2(!deepest.empty(), qPrintable(QString("seed %1: no minimum").arg(seed)));
        seedsWithBoth += deepest.size() >= 2 ? 1 : 0;
        qInfo("Solovey tee 321, seed %u: %d full-level minima, %d ways into the stem", seed,
              int(a.minima(2).size()), int(deepest.size()));
    }
    QVERIFY2(seedsWithBoth >= 4,
             qPrintable(QString("both ways with %1 of 5 seeds").arg(seedsWithBoth)));
}

void TestDemonstrations::bhattacharyaSquare() {
    // No sample budget: the stopping rule and N = 5. Measured over seeds
    // 1-20 at 7d073e0 (`explore --auto --seed S`): all four bundle classes in
    // 19, three with seed 3, where two variants of listed classes took two
    // of the five places. Every seed here must reach three, two of the
    // three seeds all four.
    int seedsWithAll = 0;
    for (unsigned seed : kSeeds) {
        const Auto a = explore("scenes/bhattacharya_square.yaml", "disks12", seed);
        verifyLevel(a, 0);
        // Base: disks 1 and 2 swap along a diagonal, passing each other on
        // one side or the other: the vector from 1 to 2 turns by +pi or -pi.
        int left = 0, right = 0;
        for (int id : a.minima(0)) {
            const double w = relativeWinding(a.path(id), 0, 2);
            if (std::abs(w - M_PI) < 0.5)
                ++left;
            if (std::abs(w + M_PI) < 0.5)
                ++right;
        }
        QVERIFY2(left >= 1 && right >= 1,
                 qPrintable(QString("seed %1: left %2 right %3").arg(seed).arg(left).arg(right)));
        // Bundle: the minima project onto the selected base minimum, so
        // disks 1 and 2 still pass each other on its side. The paper's four
        // classes are told apart by the side on which disk 3 passes disk 1
        // and disk 2 (the windings 1->3 and 2->3, each +-pi).
        QVERIFY(a.minima(1).size() >= 1);
        verifyLevel(a, 1);
        const double parentSide = relativeWinding(a.path(a.expanded[1]), 0, 2);
        std::set<std::pair<int, int>> classes;
        for (int id : a.minima(1)) {
            const Path& p = a.path(id);
            QVERIFY(std::abs(relativeWinding(p, 0, 2) - parentSide) < 0.5);
            const double w13 = relativeWinding(p, 0, 4), w23 = relativeWinding(p, 2, 4);
            QVERIFY2(std::abs(std::abs(w13) - M_PI) < 0.5 && std::abs(std::abs(w23) - M_PI) < 0.5,
                     qPrintable(QString("seed %1: windings %2 %3").arg(seed).arg(w13).arg(w23)));
            classes.emplace(w13 > 0 ? 1 : -1, w23 > 0 ? 1 : -1);
        }
        // Disk 3 passes disk 1 on the left or right and disk 2 on the left
        // or right (the paper found two of the four).
        QVERIFY2(classes.size() >= 3,
                 qPrintable(QString("seed %1: %2 of the 4 classes").arg(seed).arg(classes.size())));
        seedsWithAll += classes.size() == 4 ? 1 : 0;
        qInfo("Bhattacharya bundle level, seed %u: %d minima in %d of the 4 classes", seed,
              int(a.minima(1).size()), int(classes.size()));
    }
    QVERIFY2(seedsWithAll >= 2,
             qPrintable(QString("all four classes with %1 of 3 seeds").arg(seedsWithAll)));
}

void TestDemonstrations::dronesTree() {
    for (unsigned seed : kSeeds) {
        const Auto a = explore("scenes/drones_tree.yaml", "spheres", seed);
        const QString s = QString("seed %1: ").arg(seed);
        QCOMPARE(a.expanded.size(), size_t(3));
        // Paper: 5 ways around the tree for drone 1. With the scene's 1000
        // samples this lists at least 4: left, right, through the right of
        // the crown and over it (5 with seed 1). Before polished minima were
        // compared it listed 5 of which two were variants, a second left and
        // a second right-crown path within 0.1 % of the cost of the first.
        QVERIFY2(a.minima(0).size() >= 4, qPrintable(s + QString::number(a.minima(0).size())));
        // Paper: 3 for drone 2 under the chosen one, a valid minimum on the full problem.
        QVERIFY2(a.minima(1).size() >= 3, qPrintable(s + QString::number(a.minima(1).size())));
        QVERIFY2(a.minima(2).size() >= 1, qPrintable(s + "none on the full problem"));
        // Level 1 (drone 1's sphere): left and right of the trunk below the
        // branches, and a longer way through or over the crown.
        std::set<std::string> drone1;
        for (int id : a.minima(0))
            drone1.insert(trunkPassage(a.path(id), 0));
        QVERIFY2(drone1.count("left") && drone1.count("right"), qPrintable(s + "left, right"));
        QVERIFY(drone1.count("left crown") || drone1.count("right crown") || drone1.count("over"));
        // None listed twice: two minima passing the trunk the same way at
        // nearly the same cost are one path found twice.
        for (int i : a.minima(0))
            for (int j : a.minima(0))
                if (i < j && trunkPassage(a.path(i), 0) == trunkPassage(a.path(j), 0)) {
                    const double ci = a.ex->tree().node(i).cost, cj = a.ex->tree().node(j).cost;
                    QVERIFY2(
                        std::abs(ci - cj) > 2e-3 * std::min(ci, cj),
                        qPrintable(s + QString("minima %1 and %2: %3, costs %4 and %5")
                                           .arg(i)
                                           .arg(j)
                                           .arg(QString::fromStdString(trunkPassage(a.path(i), 0)))
                                           .arg(ci)
                                           .arg(cj)));
                }
        // Level 2 below the cheapest minimum (drone 1 left or right of the
        // trunk; the paper chose left): drone 1 keeps its side, and drone 2
        // passes the trunk left, right and a third way (among the branches
        // or over the crown).
        const std::string chosen = trunkPassage(a.path(a.expanded[1]), 0);
        QVERIFY2(chosen == "left" || chosen == "right", qPrintable(s + chosen.c_str()));
        std::set<std::string> drone2;
        for (int id : a.minima(1)) {
            QVERIFY2(
                trunkPassage(a.path(id), 0).rfind(chosen, 0) == 0,
                qPrintable(s + trunkPassage(a.path(id), 0).c_str() + " under " + chosen.c_str()));
            drone2.insert(trunkPassage(a.path(id), 3));
        }
        QVERIFY2(drone2.count("left") && drone2.count("right"), qPrintable(s + "drone 2"));
        QVERIFY2(drone2.size() >= 3,
                 qPrintable(s + QString("%1 ways for drone 2").arg(drone2.size())));
        // The full level's cheapest minimum flies both drones unturned, as
        // they start and end: a turn there would be a stall of the
        // optimizer, whose whole-drone moves and tightening left turns of
        // 0.014 to 0.041 rad (seeds 1-4 at f48eb8b, before a drone's
        // rotation was straightened alone).
        int cheapest = a.minima(2).front();
        for (int id : a.minima(2))
            if (a.ex->tree().node(id).cost < a.ex->tree().node(cheapest).cost)
                cheapest = id;
        for (int drone = 0; drone < 2; ++drone) {
            double turn = 0.0;
            for (const auto& x : a.path(cheapest))  // SE3: x, y, z, qx, qy, qz, qw
                turn = std::max(turn, 2.0 * std::acos(std::min(1.0, std::abs(x[7 * drone + 6]))));
            QVERIFY2(turn < 5e-3,
                     qPrintable(s + QString("drone %1 turns %2 rad").arg(drone + 1).arg(turn)));
        }
        // Paper: one minimum on the full problem. No listed one flips a drone
        // once about itself: the drones start and end unturned (the
        // identity), and such a loop of a rotation passes half a turn from
        // it (a quaternion going to its negative passes w = 0); it is hidden
        // as cycling (Cycling.h). Before, seed 1 listed four such flips
        // beside the unturned way.
        for (int id : a.minima(2))
            for (int drone = 0; drone < 2; ++drone) {
                double widest = 0.0;
                for (const auto& x : a.path(id))
                    widest = std::max(widest,
                                      2.0 * std::acos(std::min(1.0, std::abs(x[7 * drone + 6]))));
                QVERIFY2(widest < 0.9 * M_PI, qPrintable(s + QString("minimum %1: drone %2 turns "
                                                                     "%3 rad from the identity")
                                                                 .arg(id)
                                                                 .arg(drone + 1)
                                                                 .arg(widest)));
            }
        for (int k = 0; k < 3; ++k)
            verifyLevel(a, k);
    }
}

void TestDemonstrations::twoArmTorso() {
    for (unsigned seed : kSeeds) {
        const Auto a = explore("scenes/two_arm_torso.yaml", "full", seed);
        QVERIFY(a.minima(0).size() >= 2);  // paper: left arm backward-down / forward-down
        verifyLevel(a, 0);
        // The left forearm starts above the right one and ends below it; it
        // passes behind it (backward-down) or in front of it (forward-down):
        // the sign of the forward (x) offset between the two wrists (link 7)
        // where their heights cross.
        const Robot& torso = a.ex->scene().robots.front();
        const RobotModel& model = *torso.model;
        const int left = model.linkIndex("left_link7"), right = model.linkIndex("right_link7");
        QVERIFY(left >= 0 && right >= 0);
        std::set<std::string> ways;
        for (int id : a.minima(0)) {
            std::vector<Eigen::Isometry3d> poses;
            double previous = 0.0;
            for (const auto& q : a.path(id)) {
                model.linkPoses(torso.base, q.data(), poses);
                const Eigen::Vector3d l = poses[left].translation(), r = poses[right].translation();
                const double dz = l.z() - r.z();
                if (previous > 0.0 && dz <= 0.0) {
                    ways.insert(l.x() < r.x() ? "backward-down" : "forward-down");
                    qInfo("seed %u, minimum %d: the left wrist passes %s the right one (dx %.3f m)",
                          seed, id, l.x() < r.x() ? "behind" : "in front of", l.x() - r.x());
                    break;
                }
                previous = dz;
            }
        }
        QVERIFY2(ways.size() == 2,
                 qPrintable(QString("seed %1: %2 ways").arg(seed).arg(ways.size())));
    }
}

void TestDemonstrations::manipulatorsCrossing() {
    for (unsigned seed : kSeeds) {
        const Auto a = explore("scenes/manipulators_crossing.yaml", "bases", seed);
        verifyLevel(a, 0);
        // Bases (R2 x R2): m1 crosses x = 0 first, or m2 crosses y = 0 first.
        int m1First = 0, m2First = 0;
        for (int id : a.minima(0))
            (test::passesFirst(a.path(id), 0, 0.0, 3, 0.0) ? m1First : m2First)++;
        QVERIFY2(m1First >= 1 && m2First >= 1,
                 qPrintable(QString("seed %1: %2 / %3").arg(seed).arg(m1First).arg(m2First)));
        // Paper: 3 arm motions under the chosen order. This lists 2 with seed 1;
        // the 4 it listed before their polished paths were compared held 3 that
        // straight rungs deform into one another.
        QVERIFY2(a.minima(1).size() >= 2,
                 qPrintable(QString("seed %1: %2").arg(seed).arg(a.minima(1).size())));
        verifyLevel(a, 1);
    }
}

void TestDemonstrations::droneThroughManipulators() {
    for (unsigned seed : kSeeds) {
        const Auto a = explore("scenes/drone_manipulators.yaml", "arms-first", seed);
        QCOMPARE(a.expanded.size(), size_t(3));
        // Paper: 5 on the arms. Those are not classes: two arms in a box pass
        // each other one way here (checked below), and the 4 or 5 this listed
        // with seeds 1 to 4 were variants that only their polished paths show
        // to be one (straight rungs join them with 400 rungs as with 48).
        QVERIFY(a.minima(0).size() >= 1);
        // Paper: 2 for the drone sphere (above / below), 4 on the full problem.
        QVERIFY2(a.minima(1).size() >= 2,
                 qPrintable(QString("seed %1: %2").arg(seed).arg(a.minima(1).size())));
        QVERIFY2(a.minima(2).size() >= 4,
                 qPrintable(QString("seed %1: %2").arg(seed).arg(a.minima(2).size())));
        for (int k = 0; k < 3; ++k)
            verifyLevel(a, k);
        const Scene& scene = a.ex->scene();
        const Robot &arm1 = scene.robots[0], &arm2 = scene.robots[1];
        std::vector<Eigen::Isometry3d> poses;
        auto tip = [&](const Robot& arm, const double* q) {
            arm.model->linkPoses(arm.base, q, poses);
            return Eigen::Vector3d(poses[arm.model->tipLink()].translation());
        };
        // Arms: arm 1's hand starts above arm 2's and ends below it. Where their
        // heights cross the hands pass side by side, about 0.19 m apart across
        // the box (y), in every minimum; the few centimetres between them along
        // x changed sign between variants, so "in front" and "behind" were no
        // classes (this test counted both until the variants were merged).
        for (int id : a.minima(0)) {
            double previous = 0.0, apart = -1.0;
            for (const auto& q : a.path(id)) {
                const Eigen::Vector3d t1 = tip(arm1, q.data()), t2 = tip(arm2, q.data() + 7);
                const double dz = t1.z() - t2.z();
                if (previous > 0.0 && dz <= 0.0) {
                    apart = std::abs(t1.y() - t2.y());
                    break;
                }
                previous = dz;
            }
            QVERIFY2(
                apart > 0.1,
                qPrintable(
                    QString("seed %1: minimum %2: hands %3 m apart").arg(seed).arg(id).arg(apart)));
        }
        // Drone sphere: where it reaches x = 0.3 (over the arms' crossing), it is
        // above every arm link or under the highest one.
        std::set<std::string> drone;
        for (int id : a.minima(1)) {
            for (const auto& q : a.path(id)) {
                if (q[14] < 0.3)
                    continue;
                double highest = -1e9;
                for (int r = 0; r < 2; ++r) {
                    const Robot& arm = r == 0 ? arm1 : arm2;
                    arm.model->linkPoses(arm.base, q.data() + 7 * r, poses);
                    for (const auto& pose : poses)
                        highest = std::max(highest, pose.translation().z());
                }
                drone.insert(q[16] > highest ? "over the arms" : "under the upper arm");
                break;
            }
        }
        QVERIFY2(
            drone.size() == 2,
            qPrintable(QString("seed %1: the drone passes %2 way(s)").arg(seed).arg(drone.size())));
    }
}

QTEST_APPLESS_MAIN(TestDemonstrations)
#include "test_demonstrations.moc"
