// The one way into an exploration (core/exploration): scene files and
// sessions in, an explorer with its tree out, every failure a message that
// names the file.
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

#include "TestUtil.h"
#include "exploration/Exploration.h"
#include "minima/Comparison.h"

using namespace mex;

namespace {

void writeFile(const QString& path, const std::string& text) {
    std::ofstream(path.toStdString()) << text;
}

const std::string kTwoBundles =
    "name: two bundles\n"
    "workspace: {min: [-1, -1, -1], max: [1, 1, 1]}\n"
    "robots:\n"
    "  - {name: d1, shape: {type: disk, radius: 0.1, height: 0.1}, space: R2,\n"
    "     start: [-0.5, 0], goal: [0.5, 0]}\n"
    "  - {name: d2, shape: {type: disk, radius: 0.1, height: 0.1}, space: R2,\n"
    "     start: [0, -0.5], goal: [0, 0.5]}\n"
    "bundles:\n"
    "  - name: good\n"
    "    levels:\n"
    "      - [d1]\n"
    "  - name: drops\n"
    "    levels:\n"
    "      - [d1, d2]\n"
    "      - [d1]\n";

}  // namespace

class TestExploration : public QObject {
    Q_OBJECT
  private slots:
    void comparingTwoMinimaNamesTheRobotsThatMoveDifferently() {
        // Crossing disks, both orders: at half the playback one has disk 1 at
        // its goal and disk 2 at its start, the other the reverse, so both
        // disks are a segment's length (1.6 m) apart there. A path against
        // itself differs nowhere; a path of another level is refused.
        Exploration e;
        Diagnostics d;
        QVERIFY(openScene(test::sourcePath("scenes/crossing_disks.yaml"), {}, &e, d));
        const Level& level = e.bundle->levels().back();
        const Path oneFirst = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}};
        const Path twoFirst = {{0.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}};
        const auto diff = compareRobots(*e.scene, level, oneFirst, twoFirst, 0.02);
        QCOMPARE(diff.size(), size_t(2));
        for (const RobotDeviation& r : diff) {
            QVERIFY(std::abs(r.largest - 1.6) < 1e-6);
            QVERIFY(std::abs(r.at - 0.5) < 1e-9);
            QVERIFY(r.from > 0.0 && r.from < 0.05);
        }
        QCOMPARE(diff[0].robot, std::string("disk1"));  // ties keep the level's order
        for (const RobotDeviation& r : compareRobots(*e.scene, level, oneFirst, oneFirst, 0.02)) {
            QCOMPARE(r.largest, 0.0);
            QCOMPARE(r.from, -1.0);
        }
        QVERIFY(compareRobots(*e.scene, level, oneFirst, {{0.0}, {1.0}}, 0.02).empty());
        QVERIFY(compareRobots(*e.scene, level, {}, twoFirst, 0.02).empty());
    }

    void sceneOpensWithItsFirstBundleBuilt() {
        Exploration e;
        Diagnostics d;
        QVERIFY2(openScene(test::sourcePath("scenes/crossing_disks.yaml"), {}, &e, d),
                 d.format().c_str());
        QVERIFY(e.scene && e.bundle);
        QCOMPARE(e.bundle->name(), e.scene->bundles.front().name);
        QCOMPARE(e.params.budgetSamples, e.scene->params.budgetSamples);
        QVERIFY(e.nodes.empty());
        std::string error;
        auto explorer = e.makeExplorer(&error);
        QVERIFY2(explorer, error.c_str());
        QCOMPARE(explorer->tree().size(), 1);
    }

    void unknownBundleAndInadmissibleBundleAreRefusedWithTheirFile() {
        QTemporaryDir dir;
        const QString file = dir.filePath("two.yaml");
        writeFile(file, kTwoBundles);
        Exploration e;
        Diagnostics unknown;
        QVERIFY(!openScene(test::sourcePath("scenes/crossing_disks.yaml"), "nope", &e, unknown));
        QVERIFY2(unknown.format().find("no bundle named 'nope'") != std::string::npos,
                 unknown.format().c_str());
        // Every bundle is checked when the scene opens, not only the one picked.
        Diagnostics bad;
        QVERIFY(!openScene(file.toStdString(), "good", &e, bad));
        QVERIFY2(bad.format().find("two.yaml:") != std::string::npos &&
                     bad.format().find("'d2'") != std::string::npos,
                 bad.format().c_str());
    }

    void childPathsParseOnlyWhenWellFormed() {
        std::vector<int> p;
        QVERIFY(parseChildPath("0/1/12", &p));
        QCOMPARE(p, (std::vector<int>{0, 1, 12}));
        for (const char* bad : {"", "/", "0//1", "a", "-1", "1/", "0/x"})
            QVERIFY2(!parseChildPath(bad, &p), bad);
    }

    void expandAlongExpandsWhatItPassesAndNamesAMissingChild() {
        Exploration e;
        Diagnostics d;
        QVERIFY(openScene(test::sourcePath("scenes/crossing_disks.yaml"), {}, &e, d));
        std::string error;
        auto explorer = e.makeExplorer(&error);
        int expanded = 0;
        const int node = expandAlong(*explorer, {1}, e.params, &error,
                                     [&](int, const ExpansionResult&) { ++expanded; });
        QVERIFY2(node > 0, error.c_str());
        QCOMPARE(expanded, 1);
        QCOMPARE(explorer->tree().node(0).children[1], node);
        // The root has children now: walking again expands nothing.
        QCOMPARE(expandAlong(*explorer, {0}, e.params, &error,
                             [&](int, const ExpansionResult&) { ++expanded; }),
                 explorer->tree().node(0).children[0]);
        QCOMPARE(expanded, 1);
        QCOMPARE(expandAlong(*explorer, {7}, e.params, &error), -1);
        QVERIFY2(error.find("has no child 7") != std::string::npos, error.c_str());
    }

    void sessionOpensWithItsTreeAndASceneRelativeToIt() {
        QTemporaryDir dir;
        const QString scene = test::sceneCopy(dir, "crossing_disks.yaml", "crossing.yaml");
        QVERIFY(!scene.isEmpty());
        Exploration e;
        Diagnostics d;
        QVERIFY(openScene(scene.toStdString(), {}, &e, d));
        std::string error;
        auto explorer = e.makeExplorer(&error);
        explorer->expand(0, e.params);
        Session s = sessionOf(*explorer, 1);
        s.scenePath = "crossing.yaml";  // relative: taken from the session's folder
        const QString file = dir.filePath("s.json");
        QVERIFY(saveSession(s, file.toStdString(), &error));

        Exploration back;
        Diagnostics bd;
        QVERIFY2(openSessionFile(file.toStdString(), &back, bd), bd.format().c_str());
        QCOMPARE(back.nodes.size(), explorer->tree().nodes().size());
        QCOMPARE(back.selected, 1);
        QCOMPARE(back.sessionPath, file.toStdString());
        auto restored = back.makeExplorer(&error);
        QVERIFY2(restored, error.c_str());
        QCOMPARE(restored->tree().size(), explorer->tree().size());

        // The scene edited since: the session still opens, with a warning.
        std::ofstream(scene.toStdString(), std::ios::app) << "# edited\n";
        Diagnostics changed;
        QVERIFY(openSessionFile(file.toStdString(), &back, changed));
        QVERIFY2(changed.format().find("changed since the session") != std::string::npos,
                 changed.format().c_str());

        // Its scene gone: a message naming the session and the scene.
        QFile::remove(scene);
        Diagnostics gone;
        QVERIFY(!openSessionFile(file.toStdString(), &back, gone));
        QVERIFY2(gone.format().find("s.json") != std::string::npos &&
                     gone.format().find("does not exist") != std::string::npos,
                 gone.format().c_str());
    }
};

QTEST_APPLESS_MAIN(TestExploration)
#include "test_exploration.moc"
