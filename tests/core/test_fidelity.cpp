// The fidelity oracle (core/bench/Fidelity): it names a path's class from
// geometry alone, so its verdicts on hand-made paths are checked here, and a
// fast subset of the fidelity cases runs over several seeds.
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <set>

#include "TestUtil.h"
#include "bench/Fidelity.h"
#include "exploration/Exploration.h"
#include "minima/Cycling.h"
#include "minima/PathOptimizer.h"

using namespace mex;

namespace {

struct Problem {
    Exploration e;
    const Level& level() const { return e.bundle->levels().back(); }
};

Problem open(const std::string& scene) {
    Problem p;
    Diagnostics d;
    if (!openScene(test::sourcePath("scenes/" + scene), {}, &p.e, d) ||
        !openBundle(p.e.scene, p.e.scene->fullBundle(), &p.e, d))
        qFatal("%s", d.format().c_str());
    return p;
}

}  // namespace

class TestFidelity : public QObject {
    Q_OBJECT
  private slots:
    void pillarsTellTheThreeRoutesApart() {
        const Problem p = open("fidelity/pillars_gap.yaml");
        const Scene& s = *p.e.scene;
        const Path gap = {{-0.8, 0.0}, {0.8, 0.0}};
        const Path over = {{-0.8, 0.0}, {-0.3, 0.7}, {0.3, 0.7}, {0.8, 0.0}};
        const Path under = {{-0.8, 0.0}, {-0.3, -0.7}, {0.3, -0.7}, {0.8, 0.0}};
        QCOMPARE(windingClass(s, p.level(), gap).signature,
                 std::string("disk@north:+1 disk@south:-1"));
        QCOMPARE(windingClass(s, p.level(), over).signature,
                 std::string("disk@north:-1 disk@south:-1"));
        QCOMPARE(windingClass(s, p.level(), under).signature,
                 std::string("disk@north:+1 disk@south:+1"));
        for (const Path& path : {gap, over, under})
            QVERIFY(!windingClass(s, p.level(), path).cycling);
        // Once around the north pillar and on: a loop, which cycles.
        const Path loop = {{-0.8, 0.0},  {0.0, 0.0},  {0.4, 0.35}, {0.0, 0.75},
                           {-0.4, 0.35}, {0.0, 0.05}, {0.8, 0.0}};
        QVERIFY(windingClass(s, p.level(), loop).cycling);
        // The ground truth lists exactly the three routes.
        for (const FidelityCase& c : fidelityCases())
            if (c.scene == "fidelity/pillars_gap.yaml")
                QCOMPARE(c.truth.size(), size_t(3));
    }

    void swappingDisksWindByPlusOrMinusPi() {
        const Problem p = open("fidelity/two_disks_swap.yaml");
        const Scene& s = *p.e.scene;
        // Disk 2 passes above disk 1, then below it; then once and a half around.
        const Path above = {{-0.6, 0, 0.6, 0}, {0, -0.25, 0, 0.25}, {0.6, 0, -0.6, 0}};
        const Path below = {{-0.6, 0, 0.6, 0}, {0, 0.25, 0, -0.25}, {0.6, 0, -0.6, 0}};
        const Path around = {{-0.6, 0, 0.6, 0},   {0, -0.25, 0, 0.25}, {0.25, 0, -0.25, 0},
                             {0, 0.25, 0, -0.25}, {-0.25, 0, 0.25, 0}, {0, -0.25, 0, 0.25},
                             {0.6, 0, -0.6, 0}};
        const WindingClass a = windingClass(s, p.level(), above);
        const WindingClass b = windingClass(s, p.level(), below);
        QVERIFY(a.signature != b.signature);
        QVERIFY(a.signature == "disk1-disk2:+1" || a.signature == "disk1-disk2:-1");
        QVERIFY(b.signature == "disk1-disk2:+1" || b.signature == "disk1-disk2:-1");
        QVERIFY(!a.cycling && !b.cycling);
        QVERIFY(windingClass(s, p.level(), around).cycling);
    }

    void threeCrossingDisksHaveTwelveClasses() {
        // Hand-made paths from crossing events: each event moves one disk
        // from before the crossing (0.2 of its segment) to after it (0.8), or
        // back. The 3! passing orders and the 6 walks in which one disk backs
        // up through the crossing once (a b a c a) are 12 classes: 12
        // passing words, every one in the truth, none cycling. The windings
        // cannot tell the back-ups apart (which disk backs up): they give
        // only the 2 cyclic sign combinations.
        const Problem p = open("fidelity/three_crossing_disks.yaml");
        auto pathOf = [](const std::vector<int>& events) {
            Path path = {{0.0, 0.0, 0.0}, {0.2, 0.2, 0.2}};
            for (int robot : events) {
                std::vector<double> x = path.back();
                x[robot] = x[robot] < 0.5 ? 0.8 : 0.2;
                path.push_back(x);
            }
            path.push_back({1.0, 1.0, 1.0});
            return path;
        };
        const std::vector<std::vector<int>> orders = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                                      {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
        const std::vector<std::vector<int>> backups = {{0, 1, 0, 2, 0}, {0, 2, 0, 1, 0},
                                                       {1, 0, 1, 2, 1}, {1, 2, 1, 0, 1},
                                                       {2, 0, 2, 1, 2}, {2, 1, 2, 0, 2}};
        const FidelityCase* c = findFidelityCase("fidelity/three_crossing_disks.yaml");
        QVERIFY(c);
        QCOMPARE(c->oracle, Oracle::PassingWord);
        QCOMPARE(c->truth.size(), size_t(12));
        const std::set<std::string> truth(c->truth.begin(), c->truth.end());
        std::set<std::string> words, windings, backupWindings;
        for (const auto* set : {&orders, &backups})
            for (const auto& events : *set) {
                const Path path = pathOf(events);
                const WindingClass w = windingClass(*p.e.scene, p.level(), path);
                const std::string word = classOf(*c, *p.e.scene, p.level(), path);
                QVERIFY(!w.cycling);
                QVERIFY2(truth.count(word), word.c_str());
                words.insert(word);
                windings.insert(w.signature);
                if (set == &backups)
                    backupWindings.insert(w.signature);
            }
        QCOMPARE(words.size(), size_t(12));
        QCOMPARE(windings.size(), size_t(8));
        QCOMPARE(backupWindings.size(), size_t(2));
        QCOMPARE(passingWord(*p.e.scene, p.level(), pathOf({0, 1, 0, 2, 0})),
                 std::string("disk1+ disk2+ disk1- disk3+ disk1+"));
        // A disk that backs up and passes again without anyone passing in
        // between stays in its passing order's class.
        QCOMPARE(passingWord(*p.e.scene, p.level(), pathOf({0, 0, 0, 1, 2})),
                 passingWord(*p.e.scene, p.level(), pathOf({0, 1, 2})));
    }

    void everyPassingWordCountsTheWalks() {
        // Reduced walks on the k-cube: k! orders; one back-up adds
        // k C(k,3) (k-1)!: 6 for three robots, 96 for four.
        auto names = [](int k) {
            std::vector<std::string> out;
            for (int i = 1; i <= k; ++i)
                out.push_back("r" + std::to_string(i));
            return out;
        };
        QCOMPARE(everyPassingWord(names(2), 0).size(), size_t(2));
        QCOMPARE(everyPassingWord(names(2), 1).size(), size_t(2));  // a b a b ends unpassed
        QCOMPARE(everyPassingWord(names(3), 0).size(), size_t(6));
        QCOMPARE(everyPassingWord(names(3), 1).size(), size_t(12));
        QCOMPARE(everyPassingWord(names(4), 1).size(), size_t(120));
        const std::vector<std::string> w = everyPassingWord(names(3), 1);
        QCOMPARE(std::set<std::string>(w.begin(), w.end()).size(), w.size());
    }

    void threeCrossingDisksEachClassOnceOverThreeSeeds() {
        // With the defaults and the stopping rule: all 6 passing orders and
        // at least 11 of the 12 classes, none listed twice, none cycling. A
        // class with two back-ups sometimes takes the last place under the
        // cap before the twelfth (issue #14: seed 3 today).
        const FidelityCase* c = findFidelityCase("fidelity/three_crossing_disks.yaml");
        QVERIFY(c);
        const std::vector<std::string> orders = everyPassingWord({"disk1", "disk2", "disk3"}, 0);
        for (unsigned seed : {1u, 2u, 3u}) {
            const FidelityRun r = runFidelity(*c, test::sourcePath("scenes"), seed);
            const QString what = QString("seed %1").arg(seed);
            QVERIFY2(r.found >= 11, qPrintable(what + QString(": %1 classes").arg(r.found)));
            QVERIFY2(r.duplicates == 0 && r.cycling == 0 && r.unknown == 0, qPrintable(what));
            QVERIFY2(r.found + r.beyond == r.listed, qPrintable(what));
            for (const std::string& order : orders)
                QVERIFY2(std::count(r.classes.begin(), r.classes.end(), order) == 1,
                         qPrintable(what + ": " + QString::fromStdString(order)));
            QVERIFY2(r.minimalityGap < 0.005, qPrintable(what));
        }
    }

    void optimizerKeepsTheClassAndConverges() {
        // The free straight line through the gap is a valid shortcut of the
        // routes over and under the pillars; an optimizer that takes it
        // turns every candidate into the gap route and the tree loses two
        // of its three minima.
        Problem p = open("fidelity/pillars_gap.yaml");
        auto explorer = p.e.makeExplorer(nullptr);
        const LevelContext& c = explorer->level(0);
        const PathOptimizer optimizer(c);
        const Path over = {{-0.8, 0.0}, {-0.3, 0.7}, {0.3, 0.7}, {0.8, 0.0}};
        const Path under = {{-0.8, 0.0}, {-0.3, -0.7}, {0.3, -0.7}, {0.8, 0.0}};
        double lengths[2];
        int i = 0;
        for (const Path& raw : {over, under}) {
            const Path opt = optimizer.optimize(raw, 5);
            QVERIFY(!opt.empty());
            QCOMPARE(windingClass(*p.e.scene, p.level(), opt).signature,
                     windingClass(*p.e.scene, p.level(), raw).signature);
            lengths[i++] = c.length(opt);
            // A fixed point: optimizing again gains less than 0.5 %.
            const Path again = optimizer.optimize(opt, 11);
            QVERIFY(c.length(again) > 0.995 * c.length(opt));
        }
        // Mirror images: the two routes end within 1 % of each other.
        QVERIFY2(std::abs(lengths[0] - lengths[1]) < 0.01 * lengths[0],
                 qPrintable(QString("%1 vs %2").arg(lengths[0]).arg(lengths[1])));
    }

    void cyclingIsToldFromPassing() {
        Problem p = open("fidelity/two_disks_swap.yaml");
        auto explorer = p.e.makeExplorer(nullptr);
        const LevelContext& c = explorer->level(0);
        const Path above = {{-0.6, 0, 0.6, 0}, {0, -0.25, 0, 0.25}, {0.6, 0, -0.6, 0}};
        const Path around = {{-0.6, 0, 0.6, 0},   {0, -0.25, 0, 0.25}, {0.25, 0, -0.25, 0},
                             {0, 0.25, 0, -0.25}, {-0.25, 0, 0.25, 0}, {0, -0.25, 0, 0.25},
                             {0.6, 0, -0.6, 0}};
        QVERIFY(!cycles(*p.e.scene, c, above));
        QVERIFY(cycles(*p.e.scene, c, around));
        // A saved session's flags are taken by the rule as it is now.
        std::vector<MinimumNode> nodes(3);
        nodes[0].id = 0;
        for (int i = 1; i < 3; ++i) {
            nodes[i].id = i;
            nodes[i].parent = 0;
            nodes[i].level = 0;
            nodes[0].children.push_back(i);
        }
        nodes[1].path = above;
        nodes[1].cycling = true;
        nodes[2].path = around;
        std::string error;
        QVERIFY2(explorer->restoreTree(nodes, &error), error.c_str());
        QVERIFY(!explorer->tree().node(1).cycling);
        QVERIFY(explorer->tree().node(2).cycling);
        // Once around a pillar is a loop too.
        Problem q = open("fidelity/pillars_gap.yaml");
        auto pillars = q.e.makeExplorer(nullptr);
        const Path loop = {{-0.8, 0.0},  {0.0, 0.0},  {0.4, 0.35}, {0.0, 0.75},
                           {-0.4, 0.35}, {0.0, 0.05}, {0.8, 0.0}};
        QVERIFY(cycles(*q.e.scene, pillars->level(0), loop));
        QVERIFY(!cycles(*q.e.scene, pillars->level(0), {{-0.8, 0.0}, {0.8, 0.0}}));
    }

    void aFullTurnAboutItselfCycles() {
        // A drone (SE3: x, y, z, qx, qy, qz, qw) flying along x while it
        // turns by the angles given, about the axis given, in steps of at
        // most 0.2 rad.
        auto flight = [](const std::vector<double>& angles, const Eigen::Vector3d& axis) {
            Path p;
            for (size_t i = 0; i + 1 < angles.size(); ++i) {
                const int steps = 1 + static_cast<int>(std::abs(angles[i + 1] - angles[i]) / 0.2);
                for (int k = 0; k < steps || (i + 2 == angles.size() && k == steps); ++k) {
                    const double a = angles[i] + (angles[i + 1] - angles[i]) * k / steps;
                    const Eigen::Quaterniond q(Eigen::AngleAxisd(a, axis.normalized()));
                    p.push_back(
                        {0.1 * static_cast<double>(p.size()), 0, 0.5, q.x(), q.y(), q.z(), q.w()});
                }
            }
            return p;
        };
        LevelComponent drone;
        drone.space = SpaceSpec{SpaceKind::SE3, 0};
        const std::vector<Eigen::Vector3d> axes = {
            Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d(1, 2, -1)};
        for (const Eigen::Vector3d& axis : axes) {
            // Once round, either way: a loop of the rotations.
            QVERIFY(turnsAboutItself(drone, flight({0.0, 2.0 * M_PI}, axis)));
            QVERIFY(turnsAboutItself(drone, flight({0.0, -2.0 * M_PI}, axis)));
            // Twice round deforms into not turning: SO(3) loops have two classes.
            QVERIFY(!turnsAboutItself(drone, flight({0.0, 4.0 * M_PI}, axis)));
            // Far out and back, or the long way to a goal turned from the start.
            QVERIFY(!turnsAboutItself(drone, flight({0.0, 0.95 * M_PI, 0.0}, axis)));
            QVERIFY(!turnsAboutItself(drone, flight({0.0, -1.1 * M_PI}, axis)));
            QVERIFY(!turnsAboutItself(drone, flight({0.0, 0.0}, axis)));
        }
        // Stored with either sign (interpolation may flip a quaternion's
        // sign), a turn reads the same: it is followed continuously.
        Path flipped = flight({0.0, 2.0 * M_PI}, Eigen::Vector3d::UnitY());
        for (size_t i = 1; i < flipped.size(); i += 2)
            for (int j = 3; j < 7; ++j)
                flipped[i][j] = -flipped[i][j];
        QVERIFY(turnsAboutItself(drone, flipped));
        for (auto& x : flipped)  // every waypoint flipped: the same rotations
            for (int j = 3; j < 7; ++j)
                x[j] = -x[j];
        QVERIFY(turnsAboutItself(drone, flipped));
        // The goal stored with the start's sign: the ends' own quaternions
        // agree, and only following the turn tells once round from twice.
        Path once = flight({0.0, 2.0 * M_PI}, Eigen::Vector3d::UnitZ());
        Path twice = flight({0.0, 4.0 * M_PI}, Eigen::Vector3d::UnitZ());
        for (int j = 3; j < 7; ++j) {
            once.back()[j] = -once.back()[j];
            twice.back()[j] = -twice.back()[j];
        }
        QVERIFY(turnsAboutItself(drone, once));
        QVERIFY(!turnsAboutItself(drone, twice));
        // A second drone, after the first's seven reals.
        LevelComponent second = drone;
        second.offset = 7;
        Path pair;
        for (const auto& x : flight({0.0, 2.0 * M_PI}, Eigen::Vector3d::UnitX())) {
            pair.push_back({0, 0, 0.5, 0, 0, 0, 1});
            pair.back().insert(pair.back().end(), x.begin(), x.end());
        }
        QVERIFY(turnsAboutItself(second, pair));
        QVERIFY(!turnsAboutItself(drone, pair));
        // In the plane (SE2: x, y, yaw, yaw wrapping at pi): the net turn.
        LevelComponent car;
        car.space = SpaceSpec{SpaceKind::SE2, 0};
        car.offset = 3;  // after another robot's three reals
        auto drive = [](double turn, double back) {
            Path p;
            for (int k = 0; k <= 40; ++k) {
                const double a = k <= 20 ? turn * k / 20 : turn + (back - turn) * (k - 20) / 20;
                p.push_back({0, 0, 0, 0.05 * k, 0, std::remainder(a, 2.0 * M_PI)});
            }
            return p;
        };
        QVERIFY(turnsAboutItself(car, drive(M_PI, 2.0 * M_PI)));
        QVERIFY(turnsAboutItself(car, drive(-M_PI, -2.0 * M_PI)));
        QVERIFY(!turnsAboutItself(car, drive(0.9 * M_PI, 0.0)));
        QVERIFY(!turnsAboutItself(car, drive(1.2 * M_PI, 1.2 * M_PI)));
        // A chain of continuous joints (SO2^2): each joint's net turn.
        LevelComponent chain;
        chain.space = SpaceSpec{SpaceKind::SO2n, 2};
        Path spin, wave;
        for (int k = 0; k <= 40; ++k) {
            spin.push_back({0.1, std::remainder(2.0 * M_PI * k / 40, 2.0 * M_PI)});
            wave.push_back({std::remainder(0.9 * M_PI * std::sin(M_PI * k / 40), 2.0 * M_PI), 0.0});
        }
        QVERIFY(turnsAboutItself(chain, spin));
        QVERIFY(!turnsAboutItself(chain, wave));
        // A robot that only moves (R2) never turns about itself.
        LevelComponent disk;
        disk.space = SpaceSpec{SpaceKind::R2, 0};
        QVERIFY(!turnsAboutItself(disk, {{0, 0}, {1, 0}}));
    }

    void cyclingMinimaShownOnlyWhenAsked() {
        // Two disks in the open also have minima that wind 3 pi: hidden by
        // default, listed and marked with show_cycling, and the oracle
        // agrees with every mark.
        int shown = 0;
        for (unsigned seed : {1u, 2u, 3u}) {
            Problem p = open("fidelity/two_disks_swap.yaml");
            ExplorerParams params = p.e.scene->params;
            params.seed = seed;
            params.budgetSamples = 1000;  // the switch is tested, not the rule
            params.showCycling = true;
            p.e.params = params;
            auto explorer = p.e.makeExplorer(nullptr);
            explorer->expand(0, params);
            for (int id : explorer->tree().node(0).children) {
                const MinimumNode& n = explorer->tree().node(id);
                QCOMPARE(n.cycling, windingClass(*p.e.scene, p.level(), n.path).cycling);
                shown += n.cycling ? 1 : 0;
            }
        }
        QVERIFY(shown > 0);
        // By default the same seeds hide them, and the result says so.
        int hidden = 0;
        for (unsigned seed : {1u, 2u, 3u}) {
            Problem p = open("fidelity/two_disks_swap.yaml");
            ExplorerParams params = p.e.scene->params;
            params.seed = seed;
            params.budgetSamples = 1000;
            p.e.params = params;
            auto explorer = p.e.makeExplorer(nullptr);
            const ExpansionResult r = explorer->expand(0, params);
            for (int id : explorer->tree().node(0).children)
                QVERIFY(!explorer->tree().node(id).cycling);
            if (r.cyclingHidden > 0)
                QVERIFY2(r.message.find("cycling hidden") != std::string::npos, r.message.c_str());
            hidden += r.cyclingHidden;
        }
        QVERIFY(hidden > 0);
    }

    void aMinimumCutShortIsNotListed() {
        // A cancel (or the time cap) that lands while candidates are being
        // optimized must not list their unfinished paths: every minimum the
        // tree shows is a fixed point. The cancel is armed by the first
        // minimum and fires k checks later, so it lands inside later
        // optimizations without depending on the machine's speed.
        for (long k : {1L, 20L, 400L, 8000L}) {
            Problem p = open("fidelity/three_crossing_disks.yaml");
            ExplorerParams params = p.e.scene->params;
            params.budgetSamples = 3000;
            p.e.params = params;
            auto explorer = p.e.makeExplorer(nullptr);
            std::atomic<bool> armed{false};
            std::atomic<long> checks{0};
            const ompl::base::PlannerTerminationCondition cancel(
                [&] { return armed && checks.fetch_add(1) >= k; });
            explorer->expand(0, params, cancel, {}, [&](int) { armed = true; });
            const auto& children = explorer->tree().node(0).children;
            QVERIFY(!children.empty());
            const PathOptimizer optimizer(explorer->level(0));
            for (int id : children) {
                const MinimumNode& n = explorer->tree().node(id);
                const Path again = optimizer.optimize(
                    n.path, 7919, ompl::base::timedPlannerTerminationCondition(5.0));
                const double gain = (n.cost - explorer->level(0).length(again)) / n.cost;
                QVERIFY2(gain < 0.005, qPrintable(QString("k %1, %2 minima listed: a gain of %3")
                                                      .arg(k)
                                                      .arg(children.size())
                                                      .arg(gain)));
            }
        }
    }

    void everyClassOnceOverThreeSeeds_data() {
        QTest::addColumn<QString>("scene");
        QTest::addColumn<double>("gap");
        QTest::newRow("two pillars") << "fidelity/pillars_gap.yaml" << 0.005;
        QTest::newRow("pillar beside") << "fidelity/pillar_beside.yaml" << 0.005;
        // Two disks in contact converge more slowly (issue #14: < 0.5 % is
        // the goal; today's worst over 20 seeds is 1.7 %).
        QTest::newRow("disks swapping") << "fidelity/two_disks_swap.yaml" << 0.03;
    }

    void everyClassOnceOverThreeSeeds() {
        QFETCH(QString, scene);
        QFETCH(double, gap);
        const FidelityCase* c = findFidelityCase(scene.toStdString());
        QVERIFY(c);
        for (unsigned seed : {1u, 2u, 3u}) {
            const FidelityRun r = runFidelity(*c, test::sourcePath("scenes"), seed);
            const QString what = QString("seed %1").arg(seed);
            QVERIFY2(r.found == static_cast<int>(c->truth.size()), qPrintable(what));
            QVERIFY2(r.duplicates == 0, qPrintable(what));
            QVERIFY2(r.cycling == 0, qPrintable(what));
            QVERIFY2(r.minimalityGap < gap,
                     qPrintable(what + QString(": gap %1").arg(r.minimalityGap)));
        }
    }

    void noExplorationHangsOverAHundredSeeds() {
        // Every run under a watchdog: the crossing disks take a tenth of a
        // second; one still running after 30 s counts as a hang.
        const FidelityCase& c = fidelityCases().front();
        int hangs = 0;
        for (unsigned seed = 1; seed <= 100; ++seed)
            hangs += runFidelity(c, test::sourcePath("scenes"), seed, 30.0).hung ? 1 : 0;
        QCOMPARE(hangs, 0);
    }

    void crossingDisksFullRecallOverThreeSeeds() {
        // The paper's crossing disks: both passing orders, each once, every seed.
        const FidelityCase& c = fidelityCases().front();
        QCOMPARE(c.scene, std::string("crossing_disks.yaml"));
        for (unsigned seed : {1u, 2u, 3u}) {
            const FidelityRun r = runFidelity(c, test::sourcePath("scenes"), seed);
            QCOMPARE(r.found, 2);
            QCOMPARE(r.cycling, 0);
            QCOMPARE(r.unknown, 0);
            QVERIFY(r.timeToRecall >= 0);
        }
    }
};

QTEST_APPLESS_MAIN(TestFidelity)
#include "test_fidelity.moc"
