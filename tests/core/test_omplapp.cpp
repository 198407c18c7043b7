// OMPL.app problem files (.cfg) and solution paths (.path): our own problems in
// that format (assets/generate_omplapp.py) are placed as OMPL.app places them,
// every malformed key is reported with its file, line and key, and the YAML
// written for an imported problem loads back to the same problem.
#include <QtTest>

#include <fstream>

#include "TestUtil.h"
#include "bench/Benchmark.h"
#include "bundle/FiberBundle.h"
#include "collision/CollisionChecker.h"
#include "collision/CollisionGeometry.h"
#include "io/SceneWriter.h"
#include "scene/IniFile.h"
#include "scene/OmplAppPath.h"
#include "scene/OmplAppProblem.h"
#include "spaces/LevelContext.h"

using namespace mex;

namespace {

const std::string kPlanar = "scenes/omplapp/pillars_planar.cfg";
const std::string kSpatial = "scenes/omplapp/windows.cfg";

Eigen::AlignedBox3d bounds(const TriangleMesh& m, const Eigen::Isometry3d& T) {
    Eigen::AlignedBox3d b;
    for (const Eigen::Vector3d& v : m.vertices)
        b.extend(T * v);
    return b;
}

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-6) {
    return (a - b).norm() < tol;
}

/// Whether configuration \p x of \p scene's full problem is free of collisions.
bool free(const Scene& scene, const std::vector<double>& x) {
    Diagnostics d;
    const auto fb = FiberBundle::build(scene, scene.fullBundle(), d);
    CollisionChecker checker(scene, fb->levels().back());
    return checker.firstCollision(x.data()).empty();
}

std::vector<double> se3(double x, double y, double z, const Eigen::Quaterniond& q) {
    return {x, y, z, q.x(), q.y(), q.z(), q.w()};
}

/// A copy of the planar problem with \p from replaced by \p to, loaded from
/// the folder of the original so that its mesh paths resolve.
Scene planarWith(const std::string& from, const std::string& to, Diagnostics& d) {
    std::string text;
    {
        std::ifstream in(test::sourcePath(kPlanar));
        std::stringstream ss;
        ss << in.rdbuf();
        text = ss.str();
    }
    if (!from.empty()) {
        const auto at = text.find(from);
        if (at == std::string::npos)
            throw std::runtime_error("test text not found: " + from);
        text.replace(at, from.size(), to);
    }
    return loadOmplAppProblemFromString(text, "broken.cfg", test::sourcePath("scenes/omplapp"), d);
}

}  // namespace

class TestOmplApp : public QObject {
    Q_OBJECT
  private slots:
    void iniReadsAsConfigparser();
    void planarPlacedAsOmplApp();
    void spatialPlacedAsOmplApp();
    void pathsLoadAndAreFree();
    void pathErrorsNameTheLine_data();
    void pathErrorsNameTheLine();
    void malformed_data();
    void malformed();
    void unknownKeysAndSectionsWarn();
    void largeWorldHasOneTreeAndAgreesWithFcl();
    void writtenYamlLoadsBackTheSameProblem_data();
    void writtenYamlLoadsBackTheSameProblem();
};

void TestOmplApp::iniReadsAsConfigparser() {
    Diagnostics d;
    const IniFile ini = readIni(
        "# comment\n[Problem]\nName: My problem\n  continued\n; another\nRobot = a.dae\n"
        "\n[planner]\nrrt=\n",
        "x.cfg", d);
    QVERIFY2(!d.hasErrors(), d.format().c_str());
    QVERIFY(ini.section("problem"));
    QCOMPARE(ini.section("problem")->line, 2);
    const IniEntry* name = ini.find("problem", "name");
    QVERIFY(name);
    QCOMPARE(name->value, std::string("My problem continued"));
    QCOMPARE(name->line, 3);
    QCOMPARE(ini.find("problem", "robot")->value, std::string("a.dae"));
    QCOMPARE(ini.find("planner", "rrt")->value, std::string());
}

void TestOmplApp::planarPlacedAsOmplApp() {
    Diagnostics d;
    const Scene s = loadScene(test::sourcePath(kPlanar), d);
    QVERIFY2(d.all().empty(), d.format().c_str());
    QCOMPARE(s.name, std::string("Pillars (OMPL.app format)"));
    QCOMPARE(s.robots.size(), size_t(1));
    QCOMPARE(s.robots[0].space.kind, SpaceKind::SE2);
    QCOMPARE(s.robots[0].start, (std::vector<double>{-7, 0, 0}));
    QCOMPARE(s.robots[0].goal, (std::vector<double>{7, 0, 0}));
    QCOMPARE(s.bundles.size(), size_t(1));
    // The world lies in the plane, its pillars rising 2 up +z: the file's Z_UP
    // turned to Y_UP (file x-z plane to x-y) and its node's scale of 100 applied.
    QCOMPARE(s.obstacles.size(), size_t(1));
    const Eigen::AlignedBox3d world =
        bounds(*s.obstacles[0].shape.mesh, s.obstacles[0].shape.origin);
    QVERIFY(near(world.min(), {-1.5, -4.5, 0.0}));
    QVERIFY(near(world.max(), {1.5, 4.5, 2.0}));
    // The robot (authored about (5, 5, 0.5)) is moved by the mean of its
    // vertices in the plane; its height stays: its frame is the mean, lifted
    // back by its base, so that the frame's origin is inside it.
    const Shape& body = s.robots[0].model->links()[0].collisions.front();
    QCOMPARE(body.type, ShapeType::Mesh);
    QVERIFY(near(body.origin.translation(), {-5.0, -5.0, -0.5}));
    QVERIFY(near(s.robots[0].base.translation(), {0, 0, 0.5}));
    const Eigen::AlignedBox3d car = bounds(*body.mesh, s.robots[0].base * body.origin);
    QVERIFY(near(car.min(), {-0.8, -0.4, 0.0}));
    QVERIFY(near(car.max(), {0.8, 0.4, 1.0}));
    QVERIFY(near(s.workspace.min(), {-10, -10, 0}));
    QVERIFY(near(s.workspace.max(), {10, 10, 2}));
    // Collisions where the placement puts them: the gap between the pillars
    // is |y| < 1.5, the car is 0.4 half wide and 0.8 half long.
    QVERIFY(free(s, {0, 0, 0}));
    QVERIFY(free(s, {0, 1.0, 0}));
    QVERIFY(!free(s, {0, 1.2, 0}));
    QVERIFY(!free(s, {0, 1.0, M_PI / 2}));
    QVERIFY(!free(s, {0, 3.0, 0}));
    QVERIFY(free(s, {0, 5.0, 0}));
    QVERIFY(free(s, {2.5, 3.0, 0}));
}

void TestOmplApp::spatialPlacedAsOmplApp() {
    Diagnostics d;
    const Scene s = loadScene(test::sourcePath(kSpatial), d);
    QVERIFY2(d.all().empty(), d.format().c_str());
    QCOMPARE(s.robots[0].space.kind, SpaceKind::SE3);
    QVERIFY(near(s.workspace.min(), {-3, -3, -3}));
    QVERIFY(near(s.workspace.max(), {3, 3, 3}));
    // Centimetres read as metres (<unit meter="0.01">), Y_UP left as it is.
    const Eigen::AlignedBox3d world =
        bounds(*s.obstacles[0].shape.mesh, s.obstacles[0].shape.origin);
    QVERIFY(near(world.min(), {-0.1, -2, -2}));
    QVERIFY(near(world.max(), {0.1, 2, 2}));
    const Shape& body = s.robots[0].model->links()[0].collisions.front();
    QVERIFY(near(body.origin.translation(), {0, 0, -2.5}));  // the full centre, height too
    // Axis-angle start and goal: identity, and a quarter turn about y.
    const Eigen::Quaterniond quarter(Eigen::AngleAxisd(1.5707963, Eigen::Vector3d::UnitY()));
    const auto& g = s.robots[0].goal;
    QCOMPARE(g.size(), size_t(7));
    QVERIFY(Eigen::Quaterniond(g[6], g[3], g[4], g[5]).angularDistance(quarter) < 1e-6);
    QVERIFY(near({g[0], g[1], g[2]}, {2, 0, 0}));
    const auto I = Eigen::Quaterniond::Identity();
    QVERIFY(free(s, se3(0, 1, 0, I)));     // through a window
    QVERIFY(!free(s, se3(0, 0, 0, I)));    // in the wall between them
    QVERIFY(!free(s, se3(0, 1.3, 0, I)));  // against a window's edge
    QVERIFY(free(
        s,
        se3(0, 1, 0, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())))));
}

void TestOmplApp::pathsLoadAndAreFree() {
    for (const std::string& problem : {kPlanar, kSpatial}) {
        Diagnostics d;
        const Scene s = loadScene(test::sourcePath(problem), d);
        const auto fb = FiberBundle::build(s, s.fullBundle(), d);
        QVERIFY(fb);
        const Level& level = fb->levels().back();
        const std::string file = problem.substr(0, problem.size() - 4) + ".path";
        Path path = loadOmplAppPath(test::sourcePath(file), level.reals());
        QCOMPARE(path.size(), size_t(problem == kPlanar ? 8 : 4));
        QCOMPARE(path.front(), s.robots[0].start);
        const LevelContext ctx(s, level, s.params.resolution);
        for (auto& x : path)  // six digits: quaternions normalised again
            ctx.sampler().normalize(x.data());
        QVERIFY2(ctx.pathValid(path, ctx.fineSi()), file.c_str());
        // The same path moved into the wall is not.
        Path blocked = path;
        for (auto& x : blocked)
            x[1] = problem == kPlanar ? 3.0 : 0.0;
        QVERIFY(!ctx.pathValid(blocked, ctx.si()));
    }
}

void TestOmplApp::pathErrorsNameTheLine_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("message");
    QTest::newRow("short state") << "1 2 3\n4 5\n" << 2 << "has 2 numbers";
    QTest::newRow("not a number") << "1 2 3\n\n4 x 6\n" << 3 << "'x' is not a number";
    QTest::newRow("unclosed") << "Compound state [\nRealVectorState [1 2]\nSO2State [0]\n"
                              << 1 << "not closed";
    QTest::newRow("stray word") << "Compound state [\nRealVectorState [1 2]\nfoo [0]\n]\n"
                                << 3 << "'foo' is neither";
    QTest::newRow("empty") << "\n\n" << 1 << "no state";
}

void TestOmplApp::pathErrorsNameTheLine() {
    QFETCH(QString, text);
    QFETCH(int, line);
    QFETCH(QString, message);
    try {
        readOmplAppPath(text.toStdString(), "p.path", 3);
        QFAIL("no error");
    } catch (const LoadError& e) {
        const auto& all = e.diagnostics().all();
        QCOMPARE(all.size(), size_t(1));
        QCOMPARE(all[0].where.file, std::string("p.path"));
        QCOMPARE(all[0].where.line, line);
        QVERIFY2(QString::fromStdString(all[0].message).contains(message), all[0].message.c_str());
    }
}

void TestOmplApp::malformed_data() {
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("message");
    // Lines of scenes/omplapp/pillars_planar.cfg: [problem] 3, robot 5,
    // world 6, start.x 7, start.theta 9, volume.min.x 13, volume.max.x 15.
    QTest::newRow("no [problem]") << "[problem]"
                                  << "[problems]" << 1 << "needs a [problem]";
    QTest::newRow("missing robot") << "robot = ../../assets/omplapp/pillars_planar_robot.dae\n"
                                   << "" << 3 << "needs the key 'robot'";
    QTest::newRow("missing key") << "start.theta = 0.0\n"
                                 << "" << 3 << "needs the key 'start.theta'";
    QTest::newRow("bad number") << "start.x = -7.0"
                                << "start.x = minus seven" << 7
                                << "key 'start.x': 'minus seven' is not a number";
    QTest::newRow("empty number") << "start.x = -7.0"
                                  << "start.x =" << 7 << "is not a number";
    QTest::newRow("missing mesh") << "pillars_planar_env.dae"
                                  << "no_such_env.dae" << 6 << "key 'world': mesh file not found";
    QTest::newRow("not a mesh") << "../../assets/omplapp/pillars_planar_env.dae"
                                << "pillars_planar.cfg" << 6 << "key 'world': cannot read mesh";
    QTest::newRow("partial volume") << "volume.max.x = 10.0\n"
                                    << "" << 3 << "needs the key 'volume.max.x'";
    QTest::newRow("empty volume") << "volume.max.x = 10.0"
                                  << "volume.max.x = -10.0" << 15
                                  << "'volume.max.x' must exceed 'volume.min.x'";
    QTest::newRow("start outside") << "start.x = -7.0"
                                   << "start.x = -17.0" << 7 << "'start.x' lies outside the volume";
    QTest::newRow("duplicate key")
        << "start.x = -7.0"
        << "start.x = -7.0\nstart.x = -6.0" << 8 << "key 'start.x' is given twice";
    QTest::newRow("not key = value") << "start.x = -7.0"
                                     << "start.x -7.0" << 7 << "expected 'key = value'";
    QTest::newRow("bad header") << "[benchmark]"
                                << "[benchmark" << 18 << "must read [name]";
    QTest::newRow("before any section") << "[problem]\n"
                                        << "" << 3 << "comes before any [section]";
    QTest::newRow("zero axis") << "start.theta = 0.0"
                               << "start.theta = 1.0\nstart.z = 0\nstart.axis.x = 0\n"
                                  "start.axis.y = 0\nstart.axis.z = 0\ngoal.z = 0\n"
                                  "goal.axis.x = 0\ngoal.axis.y = 0\ngoal.axis.z = 1"
                               << 11 << "'start.axis' is the zero vector";
}

void TestOmplApp::malformed() {
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(int, line);
    QFETCH(QString, message);
    Diagnostics d;
    try {
        planarWith(from.toStdString(), to.toStdString(), d);
        QFAIL("loaded");
    } catch (const LoadError& e) {
        const std::string all = e.diagnostics().format();
        bool found = false;
        for (const Diagnostic& m : e.diagnostics().all())
            found = found || (m.where.file == "broken.cfg" && m.where.line == line &&
                              QString::fromStdString(m.message).contains(message));
        QVERIFY2(found, all.c_str());
    }
}

void TestOmplApp::unknownKeysAndSectionsWarn() {
    Diagnostics d;
    const Scene s =
        planarWith("[benchmark]", "colour = red\n\n[display]\nzoom = 2\n[benchmark]", d);
    QCOMPARE(s.robots.size(), size_t(1));
    QCOMPARE(d.all().size(), size_t(2));
    QCOMPARE(d.all()[0].severity, Diagnostic::Severity::Warning);
    QVERIFY(d.all()[0].message.find("section [display]") != std::string::npos);
    QCOMPARE(d.all()[0].where.line, 20);
    QVERIFY(d.all()[1].message.find("key 'colour'") != std::string::npos);
    QCOMPARE(d.all()[1].where.line, 18);
}

// A world of 20 000 triangles (OBJ, as assets/generate_omplapp.py --terrain
// writes them): its bounding-volume tree is built once and shared by every
// checker, and our checker answers as raw FCL does.
void TestOmplApp::largeWorldHasOneTreeAndAgreesWithFcl() {
    QTemporaryDir dir;
    const int cells = 100, n = cells + 1;
    {
        std::ofstream obj(dir.filePath("terrain.obj").toStdString());
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const double x = -3.0 + 6.0 * i / cells, y = -3.0 + 6.0 * j / cells;
                obj << "v " << x << " " << y << " "
                    << -1.0 + 0.4 * std::sin(2.1 * x) * std::cos(1.7 * y) << "\n";
            }
        for (int j = 0; j < cells; ++j)
            for (int i = 0; i < cells; ++i) {
                const int a = j * n + i + 1;
                obj << "f " << a << " " << a + 1 << " " << a + n + 1 << "\nf " << a << " "
                    << a + n + 1 << " " << a + n << "\n";
            }
    }
    const std::string cfg =
        "[problem]\nrobot = " + test::sourcePath("assets/omplapp/windows_robot.dae") +
        "\nworld = terrain.obj\nstart.x = -2.5\nstart.y = -2.5\nstart.z = 0\nstart.axis.x = 0\n"
        "start.axis.y = 0\nstart.axis.z = 1\nstart.theta = 0\ngoal.x = 2.5\ngoal.y = 2.5\n"
        "goal.z = 0\ngoal.axis.x = 0\ngoal.axis.y = 0\ngoal.axis.z = 1\ngoal.theta = 0\n"
        "volume.min.x = -3\nvolume.min.y = -3\nvolume.min.z = -1.6\nvolume.max.x = 3\n"
        "volume.max.y = 3\nvolume.max.z = 1\n";
    Diagnostics d;
    const Scene s = loadOmplAppProblemFromString(cfg, "terrain.cfg", dir.path().toStdString(), d);
    QCOMPARE(s.obstacles[0].shape.mesh->faces.size(), size_t(2 * cells * cells));
    const auto a = CollisionGeometry::make(s.obstacles[0].shape);
    const auto b = CollisionGeometry::make(s.obstacles[0].shape);
    QVERIFY(a->fcl && a->fcl.get() == b->fcl.get());
    const CollisionThroughput t = measureCollision(s, 400, 7);
    QCOMPARE(t.checks, 400L);
    QVERIFY(t.agree);
    QVERIFY(!free(s, se3(0, 0, -1.0, Eigen::Quaterniond::Identity())));  // in the ground
    QVERIFY(free(s, se3(0, 0, 0.5, Eigen::Quaterniond::Identity())));    // above it
}

void TestOmplApp::writtenYamlLoadsBackTheSameProblem_data() {
    QTest::addColumn<QString>("problem");
    QTest::newRow("planar") << QString::fromStdString(kPlanar);
    QTest::newRow("spatial") << QString::fromStdString(kSpatial);
}

void TestOmplApp::writtenYamlLoadsBackTheSameProblem() {
    QFETCH(QString, problem);
    Diagnostics d;
    const Scene a = loadScene(test::sourcePath(problem.toStdString()), d);
    QTemporaryDir dir;
    const std::string file = dir.filePath("sub/imported.yaml").toStdString();
    QVERIFY(QDir(dir.path()).mkpath("sub"));
    const std::string text = sceneToYaml(a, dir.filePath("sub").toStdString());
    // Mesh paths are relative to the new file, read as OMPL.app reads them.
    QVERIFY2(text.find("mesh: ../") != std::string::npos, text.c_str());
    QVERIFY(text.find("mesh_axes: assimp") != std::string::npos);
    QVERIFY(text.find(dir.path().toStdString()) == std::string::npos);
    {
        std::ofstream out(file);
        out << text;
    }
    const Scene b = loadScene(file, d);
    QVERIFY(b.workspace.isApprox(a.workspace));
    QCOMPARE(b.robots[0].space, a.robots[0].space);
    for (std::size_t i = 0; i < a.robots[0].start.size(); ++i) {
        QVERIFY(std::abs(b.robots[0].start[i] - a.robots[0].start[i]) < 1e-9);
        QVERIFY(std::abs(b.robots[0].goal[i] - a.robots[0].goal[i]) < 1e-9);
    }
    const Shape& ba = a.robots[0].model->links()[0].collisions.front();
    const Shape& bb = b.robots[0].model->links()[0].collisions.front();
    QVERIFY(ba.origin.isApprox(bb.origin));
    QVERIFY(bounds(*ba.mesh, ba.origin).isApprox(bounds(*bb.mesh, bb.origin)));
    const Shape& wa = a.obstacles[0].shape;
    const Shape& wb = b.obstacles[0].shape;
    QVERIFY(bounds(*wa.mesh, wa.origin).isApprox(bounds(*wb.mesh, wb.origin)));
    QCOMPARE(wb.mesh->vertices.size(), wa.mesh->vertices.size());
}

QTEST_GUILESS_MAIN(TestOmplApp)
#include "test_omplapp.moc"
