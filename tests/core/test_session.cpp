// Sessions: a saved exploration comes back whole; broken, truncated, newer
// or nonsensical session files give a clear message and never a crash; a
// session survives kill -9 of the process writing it.
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <random>

#include "TestUtil.h"
#include "TimeScale.h"
#include "explorer/Explorer.h"
#include "io/Session.h"
#include "scene/SceneLoader.h"

using namespace mex;

namespace {

std::unique_ptr<Explorer> makeExplorer(const std::string& sceneFile,
                                       const std::string& extraYaml = "") {
    Diagnostics d;
    auto scene = std::make_shared<Scene>();
    if (extraYaml.empty()) {
        *scene = loadScene(sceneFile, d);
    } else {
        QFile f(QString::fromStdString(sceneFile));
        f.open(QIODevice::ReadOnly);
        *scene = loadSceneFromString(f.readAll().toStdString() + extraYaml, sceneFile,
                                     MEX_SOURCE_DIR "/scenes", d);
    }
    auto fb = FiberBundle::build(*scene, *scene->bundle(""), d);
    return std::make_unique<Explorer>(scene, fb, scene->params);
}

std::string errorOf(const std::string& text) {
    try {
        sessionFromJson(text, "s.json");
    } catch (const LoadError& e) {
        return e.what();
    }
    return {};
}

}  // namespace

class TestSession : public QObject {
    Q_OBJECT
  private slots:
    void roundTrip();
    void restoredTreeKnowsItsMinima();
    void brokenFiles_data();
    void brokenFiles();
    void randomBytesNeverCrash();
    void parameterOutOfRangeOpensClampedWithAWarning();
    void sceneChangedMarksInvalid();
    void bundleComesBackAsExplored();
    void hashIsOfTheTextExplored();
    void survivesKill9();
};

void TestSession::roundTrip() {
    auto ex = makeExplorer(test::sourcePath("scenes/three_spheres.yaml"));
    ex->expand(0);
    ex->expand(1);
    const Session s = sessionOf(*ex, 2, {1, 2, 3, 0, 0, 0, 0, 0, 1});
    const Session back = sessionFromJson(sessionToJson(s), "s.json");
    QCOMPARE(back.version, Session::kVersion);
    QCOMPARE(back.scenePath, ex->scene().path);
    QCOMPARE(back.sceneHash, fileHash(ex->scene().path));
    QCOMPARE(back.sceneHash.size(), size_t(16));
    QCOMPARE(back.bundle, std::string("remove-sphere3"));
    QCOMPARE(back.params.seed, ex->params().seed);
    QCOMPARE(back.params.budgetSamples, ex->params().budgetSamples);
    QCOMPARE(back.params.levelSamples, true);
    QCOMPARE(back.nodes.size(), ex->tree().nodes().size());
    // The per-level switch is kept; files written before it existed read as on.
    Session off = s;
    off.params.levelSamples = false;
    QCOMPARE(sessionFromJson(sessionToJson(off), "s.json").params.levelSamples, false);
    std::string old = sessionToJson(s);
    const size_t at = old.find("\"level_samples\"");
    QVERIFY(at != std::string::npos);
    old.erase(at, old.find(',', at) + 1 - at);
    QCOMPARE(sessionFromJson(old, "s.json").params.levelSamples, true);
    for (size_t i = 0; i < back.nodes.size(); ++i) {
        const auto &a = ex->tree().nodes()[i], &b = back.nodes[i];
        QCOMPARE(b.parent, a.parent);
        QCOMPARE(b.level, a.level);
        QCOMPARE(b.children, a.children);
        QCOMPARE(b.path, a.path);  // every waypoint, bit for bit
        QCOMPARE(b.cost, a.cost);
    }
    QCOMPARE(back.selected, 2);
    QCOMPARE(back.camera.size(), size_t(9));
    QCOMPARE(sessionToJson(back), sessionToJson(s));
}

void TestSession::restoredTreeKnowsItsMinima() {
    auto ex = makeExplorer(test::sourcePath("scenes/crossing_disks.yaml"));
    ex->expand(0);
    const Session s = sessionOf(*ex);
    auto fresh = makeExplorer(test::sourcePath("scenes/crossing_disks.yaml"));
    std::string error;
    int invalid = -1;
    QVERIFY2(fresh->restoreTree(s.nodes, &error, &invalid), error.c_str());
    QCOMPARE(invalid, 0);
    QCOMPARE(fresh->tree().node(0).children.size(), size_t(2));
    // Both minima are known: expanding again finds nothing new.
    QCOMPARE(fresh->expand(0).status, ExpansionResult::Status::NoneNew);
    // A tree from another scene does not fit.
    auto other = makeExplorer(test::sourcePath("scenes/three_spheres.yaml"));
    other->expand(0);
    other->expand(1);
    QVERIFY(!fresh->restoreTree(sessionOf(*other).nodes, &error));
    QVERIFY2(QString::fromStdString(error).contains("node 3"), error.c_str());
}

void TestSession::brokenFiles_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("message");
    auto ex = makeExplorer(test::sourcePath("scenes/crossing_disks.yaml"));
    ex->expand(0);
    const QString good = QString::fromStdString(sessionToJson(sessionOf(*ex)));
    QTest::newRow("empty") << ""
                           << "JSON syntax error";
    QTest::newRow("truncated") << good.left(good.size() / 2) << "truncated";
    QTest::newRow("not a session") << R"({"format": "something else"})"
                                   << "not a Motion Explorer session";
    QTest::newRow("newer version")
        << QString(good).replace("\"version\": 1", "\"version\": 7") << "version 7 is newer";
    QTest::newRow("wrong type") << QString(good).replace("\"bundle\": \"full\"", "\"bundle\": 5")
                                << "wrong type";
    QTest::newRow("missing field")
        << QString(good).replace("\"parameters\"", "\"parametres\"") << "parameters";
    QTest::newRow("bad parent") << QString(good).replace("\"parent\": 0", "\"parent\": 9")
                                << "must name an earlier node";
    QTest::newRow("bad joined") << QString(good).replace("\"level\": 0,",
                                                         "\"joined\": 7, \"level\": 0,")
                                << "'joined' must name a listed sibling";
    {
        // A minimum taken out with a child below it: the tree would hold a
        // subtree no row shows.
        auto deep = makeExplorer(test::sourcePath("scenes/three_spheres.yaml"));
        deep->expand(0);
        deep->expand(deep->tree().node(0).children.front());
        Session s = sessionOf(*deep);
        const int parent = s.nodes[0].children.front(), sibling = s.nodes[0].children.back();
        s.nodes[parent].joined = sibling;
        QTest::newRow("joined with children")
            << QString::fromStdString(sessionToJson(s)) << "taken out has no children";
    }
    QTest::newRow("bad selection")
        << QString(good).replace("\"selected\": -1", "\"selected\": 99") << "'selected'";
    QTest::newRow("bad camera") << QString(good).replace("\"camera\": []", "\"camera\": [1, 2]")
                                << "'camera'";
    QTest::newRow("array") << "[1, 2, 3]"
                           << "not a Motion Explorer session";
}

void TestSession::brokenFiles() {
    QFETCH(QString, text);
    QFETCH(QString, message);
    const QString error = QString::fromStdString(errorOf(text.toStdString()));
    QVERIFY2(!error.isEmpty(), "a broken session loaded");
    QVERIFY2(error.contains("s.json"), qPrintable(error));
    QVERIFY2(error.contains(message), qPrintable(error));
}

void TestSession::parameterOutOfRangeOpensClampedWithAWarning() {
    // Older panels let bias and perturbation reach 0; such a session must
    // still open with its tree (the value clamped into the table's range).
    auto ex = makeExplorer(test::sourcePath("scenes/crossing_disks.yaml"));
    ex->expand(0);
    QString text = QString::fromStdString(sessionToJson(sessionOf(*ex)));
    text.replace(QRegularExpression("\"bias\": [0-9.e-]+"), "\"bias\": 0");
    text.replace(QRegularExpression("\"resolution\": [0-9.e-]+"), "\"resolution\": 3");
    const Session s = sessionFromJson(text.toStdString(), "s.json");
    QCOMPARE(s.nodes.size(), ex->tree().nodes().size());
    QCOMPARE(s.params.biasFactor, 1e-9);
    QCOMPARE(s.params.resolution, 0.5);
    const QString warnings = QString::fromStdString(s.warnings.format());
    QVERIFY2(warnings.contains("s.json") && warnings.contains("parameters.bias") &&
                 warnings.contains("parameters.resolution"),
             qPrintable(warnings));
    QVERIFY(!s.warnings.hasErrors());
}

void TestSession::randomBytesNeverCrash() {
    auto ex = makeExplorer(test::sourcePath("scenes/crossing_disks.yaml"));
    ex->expand(0);
    const std::string good = sessionToJson(sessionOf(*ex));
    std::mt19937 rng(1);
    for (int trial = 0; trial < 300; ++trial) {
        std::string t = good;
        const int edits = 1 + trial % 8;
        for (int e = 0; e < edits; ++e)
            t[rng() % t.size()] = static_cast<char>(rng() % 256);
        const std::string err = errorOf(t);  // must return (loaded or a message), never crash
        if (!err.empty())
            QVERIFY(err.find("s.json") != std::string::npos);
    }
}

void TestSession::bundleComesBackAsExplored() {
    // A bundle edited in the application and never saved into the scene file:
    // sphere 1 removed first instead of sphere 3.
    const std::string file = test::sourcePath("scenes/three_spheres.yaml");
    Diagnostics d;
    auto scene = std::make_shared<Scene>(loadScene(file, d));
    BundleSpec edited = scene->fullBundle();
    edited.name = "remove-sphere1";
    LevelSpec base = edited.levels.front();
    base.components.erase(base.components.begin());
    edited.levels.insert(edited.levels.begin(), base);
    auto fb = FiberBundle::build(*scene, edited, d);
    QVERIFY2(fb, d.format().c_str());
    Explorer ex(scene, fb, scene->params);
    ex.expand(0);
    QVERIFY(ex.tree().node(0).children.size() >= 1);
    const Session back = sessionFromJson(sessionToJson(sessionOf(ex)), "s.json");
    QCOMPARE(back.bundle, std::string("remove-sphere1"));
    QVERIFY(back.bundleYaml.find("sphere2, sphere3") != std::string::npos);

    BundleSpec spec;
    SessionBundleSource source = SessionBundleSource::Scene;
    Diagnostics sd;
    QVERIFY2(sessionBundle(back, *scene, "s.json", &spec, sd, &source), sd.format().c_str());
    QVERIFY(source == SessionBundleSource::Session);
    QCOMPARE(spec.name, edited.name);
    QCOMPARE(spec.levels.size(), size_t(2));
    QCOMPARE(spec.levels[0].components.size(), size_t(2));
    QCOMPARE(spec.levels[0].components[0].robot, 1);
    QCOMPARE(spec.levels[0].components[1].robot, 2);
    // The restored explorer takes the saved tree on that bundle.
    Explorer again(scene, FiberBundle::build(*scene, spec, sd), scene->params);
    std::string error;
    QVERIFY2(again.restoreTree(back.nodes, &error), error.c_str());

    // A bundle the scene holds as saved resolves to the scene's own.
    const Session own = sessionOf(*makeExplorer(file));
    QVERIFY(sessionBundle(own, *scene, "s.json", &spec, sd, &source));
    QVERIFY(source == SessionBundleSource::Scene);
    QCOMPARE(spec.name, std::string("remove-sphere3"));

    // An older file without the levels: by name, or a message naming it.
    Session old = back;
    old.bundleYaml.clear();
    Diagnostics od;
    QVERIFY(!sessionBundle(old, *scene, "old.json", &spec, od));
    QVERIFY(od.format().find("old.json") != std::string::npos);
    QVERIFY(od.format().find("no bundle 'remove-sphere1'") != std::string::npos);

    // Levels naming a robot the scene no longer has: the loader's message.
    Session gone = back;
    const std::string::size_type at = gone.bundleYaml.find("sphere3");
    gone.bundleYaml.replace(at, 7, "sphere9");
    Diagnostics gd;
    QVERIFY(!sessionBundle(gone, *scene, "gone.json", &spec, gd));
    QVERIFY2(gd.format().find("sphere9") != std::string::npos, gd.format().c_str());
    QVERIFY(gd.format().find("gone.json") != std::string::npos);
}

void TestSession::hashIsOfTheTextExplored() {
    // The file is edited while the explorer runs: the session keeps the hash
    // of what was explored, so opening it later reports the change.
    QTemporaryDir dir;
    const QString path = test::sceneCopy(dir, "crossing_disks.yaml", "disks.yaml");
    QVERIFY(!path.isEmpty());
    auto ex = makeExplorer(path.toStdString());
    const std::string before = fileHash(path.toStdString());
    QFile f(path);
    QVERIFY(f.open(QIODevice::Append));
    f.write("# edited\n");
    f.close();
    const Session s = sessionOf(*ex);
    QCOMPARE(s.sceneHash, before);
    QVERIFY(s.sceneHash != fileHash(path.toStdString()));
}

void TestSession::sceneChangedMarksInvalid() {
    auto ex = makeExplorer(test::sourcePath("scenes/crossing_disks.yaml"));
    ex->expand(0);
    const Session s = sessionOf(*ex);
    // The same scene with a pillar where disk 1 crosses after disk 2's side.
    auto changed =
        makeExplorer(test::sourcePath("scenes/crossing_disks.yaml"),
                     "obstacles:\n  - {name: pillar, shape: {type: box, size: [0.05, 0.05, 0.5]}, "
                     "pose: {xyz: [0.45, 0.0, 0.0]}}\n");
    std::string error;
    int invalid = 0;
    QVERIFY2(changed->restoreTree(s.nodes, &error, &invalid), error.c_str());
    QCOMPARE(invalid, 2);  // disk 1 drives through the pillar on both minima
    QVERIFY(changed->tree().node(1).invalid && changed->tree().node(2).invalid);
}

void TestSession::survivesKill9() {
    QTemporaryDir dir;
    const QString session = dir.filePath("s.json");
    const QString scene = QString(MEX_SOURCE_DIR) + "/scenes/three_spheres.yaml";
    QProcess first;
    first.start(MEX_CLI, {"explore", scene, "--session", session, "--quiet"});
    QVERIFY(first.waitForFinished(mex::test::hangGuardMs(120000)));
    QCOMPARE(first.exitCode(), 0);
    const Session before = loadSession(session.toStdString());
    QCOMPARE(before.nodes.size(), size_t(3));
    // Expand node 1 with a budget that would take minutes, and kill -9 it.
    QProcess child;
    child.start(MEX_CLI, {"explore", "--session", session, "--select", "1", "--samples", "50000000",
                          "--quiet"});
    QVERIFY(child.waitForStarted());
    QTest::qWait(1500);
    QCOMPARE(child.state(), QProcess::Running);
    child.kill();  // SIGKILL
    QVERIFY(child.waitForFinished(mex::test::hangGuardMs(10000)));
    const Session after = loadSession(session.toStdString());  // loads: never a broken file
    QVERIFY(after.nodes.size() >= before.nodes.size());
    // And the exploration continues from it.
    QProcess resume;
    resume.start(MEX_CLI, {"explore", "--session", session, "--select", "1", "--samples", "1000"});
    QVERIFY(resume.waitForFinished(mex::test::hangGuardMs(120000)));
    QVERIFY2(resume.exitCode() == 0, resume.readAllStandardError().constData());
    QVERIFY(loadSession(session.toStdString()).nodes.size() > before.nodes.size());
}

QTEST_GUILESS_MAIN(TestSession)
#include "test_session.moc"
