// Scene files: good scenes load with every field, malformed ones report
// file:line:column and the field at fault.
#include <QtTest>

#include "TestUtil.h"
#include "bundle/FiberBundle.h"
#include "io/SceneWriter.h"

using namespace mex;

namespace {
/// One disk robot: the smallest scene that the malformed cases build on.
const char* const kOneRobot =
    "robots:\n  - name: a\n    shape: {type: disk, radius: 0.1}\n    space: R2\n"
    "    start: [0, 0]\n    goal: [0.5, 0]\n";

/// The three columns every table of broken scenes has.
void brokenSceneColumns() {
    QTest::addColumn<QString>("yaml");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("message");
}
}  // namespace

class TestSceneLoader : public QObject {
    Q_OBJECT
  private slots:
    void crossingDisksLoads();
    void fullSceneFields();
    void roundTrip_data();
    void roundTrip();
    void malformed_data();
    void malformed();
    void inadmissibleBundleLoadsAndValidateBundleReportsIt_data();
    void inadmissibleBundleLoadsAndValidateBundleReportsIt();
    void missingFileNamesIt();
    void missingVisualMeshWarns();
};

void TestSceneLoader::crossingDisksLoads() {
    Diagnostics d;
    const Scene s = loadScene(test::sourcePath("scenes/crossing_disks.yaml"), d);
    QCOMPARE(s.robots.size(), size_t(2));
    QCOMPARE(s.robots[0].space.kind, SpaceKind::Line);
    QCOMPARE(s.robots[0].lineFrom.x(), -0.8);
    QCOMPARE(s.robots[1].lineTo.y(), 0.8);
    QCOMPARE(s.bundles.size(), size_t(1));
    QCOMPARE(s.bundles[0].name, std::string("full"));
    // No sample budget: the stopping rule ends its expansions.
    QCOMPARE(s.params.budgetSamples, 0);
    QCOMPARE(s.params.saturation, ExplorerParams().saturation);
    QVERIFY(s.params.saturation > 0);
    QVERIFY(d.all().empty());
}

static const char* kFull = R"(
name: Everything
workspace: {min: [-2, -2, -1], max: [2, 2, 2]}
robots:
  - name: car
    shape: {type: box, size: [0.4, 0.2, 0.1]}
    space: SE2
    start: [-1, 0, 0.5]
    goal: [1, 0, -0.5]
  - name: drone
    shape: {type: sphere, radius: 0.1}
    space: SE3
    start: [0, 0, 1, 0, 0, 1.5707963267948966]
    goal: [0, 1, 1, 0, 0, 0]
    color: [0.1, 0.2, 0.3, 0.5]
obstacles:
  - name: pillar
    shape: {type: cylinder, radius: 0.1, length: 1}
    pose: {xyz: [0, -1, 0.5]}
    color: [0.5, 0.5, 0.5]
bundles:
  - name: drone-first
    levels:
      - [{robot: drone, geometry: sphere, space: R3}]
      - [{robot: drone, geometry: sphere, space: R3}, car]
    expected: [2, 3, 1]
    samples: [50, 400, 900]
explorer: {minima: 3, budget: 2.5, samples: 100, seed: 7, visibility: 0.2, bias: 0.1, perturbation: 0.01, resolution: 0.02}
)";

void TestSceneLoader::fullSceneFields() {
    const Scene s = test::sceneFromText(kFull);
    QCOMPARE(s.name, std::string("Everything"));
    QCOMPARE(s.workspace.max().z(), 2.0);
    QCOMPARE(s.robots[1].space.kind, SpaceKind::SE3);
    QCOMPARE(s.robots[1].start.size(), size_t(7));  // roll-pitch-yaw became a quaternion
    QVERIFY(std::abs(s.robots[1].start[5] - std::sin(M_PI / 4)) < 1e-12);
    QVERIFY(std::abs(s.robots[1].start[6] - std::cos(M_PI / 4)) < 1e-12);
    QCOMPARE(s.robots[1].color.a, 0.5f);
    QCOMPARE(s.obstacles.size(), size_t(1));
    QCOMPARE(s.obstacles[0].shape.origin.translation().y(), -1.0);
    QCOMPARE(s.params.minimaPerExpansion, 3);
    QCOMPARE(s.params.seed, 7u);
    QCOMPARE(s.params.resolution, 0.02);
    // The full problem is appended to the listed levels.
    const BundleSpec* b = s.bundle("drone-first");
    QVERIFY(b);
    QCOMPARE(b->levels.size(), size_t(3));
    QCOMPARE(b->expected, (std::vector<int>{2, 3, 1}));
    QCOMPARE(b->samples, (std::vector<int>{50, 400, 900}));
    Diagnostics d;
    auto fb = FiberBundle::build(s, *b, d);
    QVERIFY2(fb, d.format().c_str());
    QCOMPARE(fb->levels()[0].dof(), 3);
    QCOMPARE(fb->levels()[1].dof(), 6);
    QCOMPARE(fb->levels()[2].dof(), 9);
    QCOMPARE(fb->projections(1)[1].type, ComponentProjection::Type::Prefix);  // drone SE3 -> R3
}

void TestSceneLoader::roundTrip_data() {
    QTest::addColumn<QString>("file");
    const QDir scenes(QString(MEX_SOURCE_DIR) + "/scenes");
    for (const QString& f : scenes.entryList({"*.yaml"}, QDir::Files))
        QTest::newRow(qPrintable(f)) << scenes.filePath(f);
    QTest::newRow("inline: every field") << QString();
}

static bool near(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size())
        return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (std::abs(a[i] - b[i]) > 1e-9)
            return false;
    return true;
}

void TestSceneLoader::roundTrip() {
    QFETCH(QString, file);
    Diagnostics d;
    const Scene a = file.isEmpty() ? test::sceneFromText(kFull) : loadScene(file.toStdString(), d);
    const std::string text = sceneToYaml(a);
    const Scene b = loadSceneFromString(text, "written.yaml", MEX_TEST_DATA, d);
    QCOMPARE(b.name, a.name);
    QVERIFY(b.workspace.isApprox(a.workspace));
    QCOMPARE(b.robots.size(), a.robots.size());
    for (size_t i = 0; i < a.robots.size(); ++i) {
        const Robot &ra = a.robots[i], &rb = b.robots[i];
        QCOMPARE(rb.name, ra.name);
        QVERIFY(rb.space == ra.space);
        QVERIFY2(near(rb.start, ra.start), ra.name.c_str());
        QVERIFY(near(rb.goal, ra.goal));
        QVERIFY(rb.base.isApprox(ra.base, 1e-9));
        QCOMPARE(rb.model->dof(), ra.model->dof());
        QCOMPARE(rb.model->links().size(), ra.model->links().size());
        QVERIFY((rb.lineFrom - ra.lineFrom).norm() < 1e-12 &&
                (rb.lineTo - ra.lineTo).norm() < 1e-12);
    }
    QCOMPARE(b.obstacles.size(), a.obstacles.size());
    for (size_t i = 0; i < a.obstacles.size(); ++i) {
        QCOMPARE(b.obstacles[i].name, a.obstacles[i].name);
        QVERIFY(b.obstacles[i].shape.origin.isApprox(a.obstacles[i].shape.origin, 1e-9));
        QCOMPARE(b.obstacles[i].shape.type, a.obstacles[i].shape.type);
        QCOMPARE(b.obstacles[i].shape.color.g, a.obstacles[i].shape.color.g);
    }
    QCOMPARE(b.bundles.size(), a.bundles.size());
    for (size_t i = 0; i < a.bundles.size(); ++i) {
        QCOMPARE(b.bundles[i].name, a.bundles[i].name);
        QCOMPARE(b.bundles[i].levels.size(), a.bundles[i].levels.size());
        QCOMPARE(b.bundles[i].expected, a.bundles[i].expected);
        QCOMPARE(b.bundles[i].samples, a.bundles[i].samples);
        for (size_t l = 0; l < a.bundles[i].levels.size(); ++l) {
            const auto &ca = a.bundles[i].levels[l].components,
                       &cb = b.bundles[i].levels[l].components;
            QCOMPARE(cb.size(), ca.size());
            for (size_t c = 0; c < ca.size(); ++c) {
                QCOMPARE(cb[c].robot, ca[c].robot);
                QCOMPARE(cb[c].geometry.kind, ca[c].geometry.kind);
                QVERIFY(cb[c].space == ca[c].space);
            }
        }
    }
    QCOMPARE(b.params.seed, a.params.seed);
    QCOMPARE(b.params.budgetSamples, a.params.budgetSamples);
    QCOMPARE(b.params.resolution, a.params.resolution);
    QCOMPARE(b.params.visibilityFactor, a.params.visibilityFactor);
    QCOMPARE(sceneToYaml(b), text);  // writing is a fixed point
}

void TestSceneLoader::malformed_data() {
    brokenSceneColumns();
    const QString robot = kOneRobot;
    QTest::newRow("yaml syntax") << "robots: [\n  - name: a" << 2 << "YAML syntax error";
    QTest::newRow("empty file") << "" << 1 << "empty";
    QTest::newRow("unknown top key") << "robts: []\n" << 1 << "unknown key 'robts'";
    QTest::newRow("no robots") << "name: x\n" << 1 << "non-empty list 'robots'";
    QTest::newRow("unknown robot key") << robot + "    radus: 3\n" << 7 << "unknown key 'radus'";
    QTest::newRow("unknown shape type")
        << "robots:\n  - name: a\n    shape: {type: cone, radius: 1}\n"
        << 3 << "unknown shape type 'cone'";
    QTest::newRow("negative radius")
        << "robots:\n  - name: a\n    shape: {type: disk, radius: -1}\n"
        << 3 << "'radius' must be positive";
    QTest::newRow("radius not a number")
        << "robots:\n  - name: a\n    shape: {type: disk, radius: big}\n"
        << 3 << "'radius' must be a number";
    QTest::newRow("unknown space")
        << "robots:\n  - name: a\n    shape: {type: disk, radius: 0.1}\n    space: R9x\n"
        << 4 << "unknown space 'R9x'";
    QTest::newRow("start wrong length")
        << "robots:\n  - name: a\n    shape: {type: disk, radius: 0.1}\n"
           "    space: SE2\n    start: [0, 0]\n    goal: [0, 0, 0]\n"
        << 5 << "'start' must have 3 numbers, got 2";
    QTest::newRow("goal outside workspace")
        << "robots:\n  - name: a\n    shape: {type: disk, radius: 0.1}\n"
           "    space: R2\n    start: [0, 0]\n    goal: [5, 0]\n"
        << 6 << "outside the workspace";
    QTest::newRow("missing goal") << "robots:\n  - name: a\n    shape: {type: disk, radius: 0.1}\n"
                                     "    space: R2\n    start: [0, 0]\n"
                                  << 2 << "needs 'start' and 'goal'";
    QTest::newRow("duplicate robot") << robot + robot.mid(8) << 7 << "duplicate name 'a'";
    QTest::newRow("scale without mesh")
        << "robots:\n  - name: a\n    shape: {type: disk, radius: 0.1}\n    scale: [1, 1, 1]\n"
        << 4 << "'scale' belongs to a 'mesh'";
    QTest::newRow("bad mesh_axes") << "robots:\n  - name: a\n    mesh: m.dae\n    mesh_axes: y_up\n"
                                   << 4 << "'mesh_axes' must be 'file'";
    QTest::newRow("shape and mesh")
        << "robots:\n  - name: a\n    shape: {type: disk, radius: 0.1}\n    mesh: m.dae\n"
        << 4 << "both 'shape' and 'mesh'";
    QTest::newRow("shape and urdf")
        << "robots:\n  - name: a\n    shape: {type: disk, radius: 0.1}\n"
           "    urdf: x.urdf\n"
        << 4 << "both 'shape' and 'urdf'";
    QTest::newRow("missing urdf") << "robots:\n  - name: a\n    urdf: nowhere.urdf\n    space: R7\n"
                                  << 3 << "URDF file not found";
    QTest::newRow("bad urdf") << "robots:\n  - name: a\n    urdf: broken.urdf\n    space: R1\n"
                              << 3 << "cannot parse URDF";
    QTest::newRow("joint limits")
        << "robots:\n  - name: a\n    urdf: two_link.urdf\n    space: R2\n"
           "    start: [0, 3.5]\n    goal: [0, 0]\n"
        << 5 << "joint 'j2' value 3.5 is outside its limits";
    QTest::newRow("joint count") << "robots:\n  - name: a\n    urdf: two_link.urdf\n    space: R5\n"
                                    "    start: [0, 0]\n    goal: [0, 0]\n"
                                 << 4 << "has 5 joints but the robot has 2";
    QTest::newRow("obstacle mesh missing")
        << robot + "obstacles:\n  - name: rock\n    mesh: rock.stl\n"
        << 9 << "mesh file not found";
    QTest::newRow("color range")
        << robot +
               "obstacles:\n  - name: b\n    shape: {type: sphere, radius: 1}\n"
               "    color: [2, 0, 0]\n"
        << 10 << "'color' components must lie in [0, 1]";
    QTest::newRow("pose length")
        << robot +
               "obstacles:\n  - name: b\n    shape: {type: sphere, radius: 1}\n"
               "    pose: {xyz: [1, 2]}\n"
        << 10 << "'xyz' must have 3 numbers";
    QTest::newRow("level unknown robot")
        << robot + "bundles:\n  - name: b\n    levels:\n      - [ghost]\n"
        << 10 << "names robot 'ghost', which does not exist";
    QTest::newRow("level not a list")
        << robot + "bundles:\n  - name: b\n    levels:\n      - ghost\n"
        << 10 << "must be a non-empty list of robots";
    QTest::newRow("bad geometry")
        << robot + "bundles:\n  - name: b\n    levels:\n      - [{robot: a, geometry: blob}]\n"
        << 10 << "unknown geometry 'blob'";
    QTest::newRow("duplicate bundle")
        << robot + "bundles:\n  - name: b\n    levels: []\n  - name: b\n    levels: []\n"
        << 10 << "duplicate bundle name 'b'";
    QTest::newRow("level samples count")
        << robot + "bundles:\n  - name: b\n    levels: []\n    samples: [100, 200]\n"
        << 10 << "'samples' must have 1 numbers, got 2";
    QTest::newRow("level samples zero")
        << robot + "bundles:\n  - name: b\n    levels: []\n    samples: [0]\n"
        << 10 << "'samples' holds whole numbers of samples per level, each at least 1";
    QTest::newRow("explorer minima") << robot + "explorer: {minima: 0}\n"
                                     << 7 << "'minima' must be from 1 to 1000, not 0";
    QTest::newRow("explorer unknown") << robot + "explorer: {budgett: 1}\n"
                                      << 7 << "unknown key 'budgett'";
    QTest::newRow("workspace order") << "workspace: {min: [0, 0, 0], max: [1, -1, 1]}\n" + robot
                                     << 1 << "'max' must exceed 'min'";
}

/// Checks that \p d holds an error containing \p message at bad.yaml:\p line.
static void expectError(const Diagnostics& d, int line, const QString& message) {
    const std::string all = d.format();
    bool found = false;
    for (const auto& m : d.all()) {
        if (m.severity != Diagnostic::Severity::Error)
            continue;
        if (m.message.find(message.toStdString()) == std::string::npos)
            continue;
        found = true;
        QVERIFY2(m.where.file.find("bad.yaml") != std::string::npos, all.c_str());
        QVERIFY2(m.where.line == line, all.c_str());
        QVERIFY2(m.where.column > 0, all.c_str());
        QVERIFY2(m.format().find("bad.yaml:" + std::to_string(line) + ":") == 0, all.c_str());
    }
    QVERIFY2(found, all.c_str());
}

void TestSceneLoader::malformed() {
    QFETCH(QString, yaml);
    QFETCH(int, line);
    QFETCH(QString, message);
    Diagnostics d;
    try {
        loadSceneFromString(yaml.toStdString(), "bad.yaml", MEX_TEST_DATA, d);
        QFAIL("the malformed scene loaded");
    } catch (const LoadError& e) {
        expectError(e.diagnostics(), line, message);
    }
}

/// What the front ends do right after loading: validateBundle on every bundle.
/// Returns every message of both steps; a scene that does not load throws
/// LoadError, which fails the test.
static Diagnostics loadAndValidate(const std::string& yaml) {
    Diagnostics d;
    const Scene scene = loadSceneFromString(yaml, "bad.yaml", MEX_TEST_DATA, d);
    for (const BundleSpec& b : scene.bundles)
        validateBundle(scene, b, d);
    return d;
}

void TestSceneLoader::inadmissibleBundleLoadsAndValidateBundleReportsIt_data() {
    brokenSceneColumns();
    const QString robot = kOneRobot;
    QTest::newRow("proxy not contained") << robot +
                                                "bundles:\n  - name: b\n    levels:\n      - "
                                                "[{robot: a, geometry: {sphere: 0.5}, space: R2}]\n"
                                         << 10 << "not contained in the robot";
    QTest::newRow("not a projection")
        << robot + "bundles:\n  - name: b\n    levels:\n      - [{robot: a, space: SE2}]\n"
        << 10 << "space SE2 is not a projection of the robot's space R2";
    QTest::newRow("rotation dropped")
        << "robots:\n  - name: car\n    shape: {type: box, size: [0.4, 0.2, 0.1]}\n    space: SE2\n"
           "    start: [0, 0, 0]\n    goal: [0.5, 0, 0]\n"
           "bundles:\n  - name: b\n    levels:\n      - [{robot: car, geometry: full, space: R2}]\n"
        << 10 << "drops the rotation";
}

// The loader reads bundles without judging them (scene/ sits below bundle/);
// admissibility is reported by validateBundle, still pinned to the component.
void TestSceneLoader::inadmissibleBundleLoadsAndValidateBundleReportsIt() {
    QFETCH(QString, yaml);
    QFETCH(int, line);
    QFETCH(QString, message);
    const Diagnostics d = loadAndValidate(yaml.toStdString());
    expectError(d, line, message);
}

void TestSceneLoader::missingFileNamesIt() {
    Diagnostics d;
    try {
        loadScene("/nonexistent/scene.yaml", d);
        QFAIL("loaded a missing file");
    } catch (const LoadError& e) {
        QVERIFY(std::string(e.what()).find("/nonexistent/scene.yaml") != std::string::npos);
    }
}

void TestSceneLoader::missingVisualMeshWarns() {
    const std::string yaml =
        "robots:\n  - name: a\n    urdf: missing_visual.urdf\n    space: R1\n"
        "    start: [0]\n    goal: [1]\n";
    Diagnostics d;
    const Scene s = loadSceneFromString(yaml, "w.yaml", MEX_TEST_DATA, d);
    QCOMPARE(s.robots.size(), size_t(1));
    QCOMPARE(d.all().size(), size_t(1));
    QCOMPARE(d.all()[0].severity, Diagnostic::Severity::Warning);
    QVERIFY(d.all()[0].message.find("no_such_visual.stl") != std::string::npos);
    QCOMPARE(s.robots[0].model->links()[1].visuals.size(), size_t(0));
    QCOMPARE(s.robots[0].model->links()[1].collisions.size(), size_t(1));
}

QTEST_APPLESS_MAIN(TestSceneLoader)
#include "test_scene_loader.moc"
