// motion-explorer-cli as a user runs it: check and explore on every shipped
// scene and on scenes using the shared third-party robots; bad input gives
// file:line:column messages and a non-zero exit.
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "PixelProbe.h"
#include "TimeScale.h"

class TestCli : public QObject {
    Q_OBJECT
  private slots:
    void checkEveryScene_data();
    void checkEveryScene();
    void checkSharedRobots_data();
    void checkSharedRobots();
    void checkReportsErrors();
    void checkOmplAppProblemAndPath();
    void exploreAutoEveryScene_data();
    void exploreAutoEveryScene();
    void exploreSelect();
    void badOptions();
    void benchBookkeeping();
    void benchShardsMerge();
    void benchWatchdog();
    void benchFidelityOneCase();

  private:
    struct Result {
        int code = -1;
        QString out, err;
    };
    static Result run(const QStringList& args, int timeoutMs = mex::test::hangGuardMs(300000)) {
        QProcess p;
        p.start(MEX_CLI, args);
        Result r;
        if (!p.waitForFinished(timeoutMs)) {
            p.kill();
            r.err = "timed out";
            return r;
        }
        r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
        r.out = QString::fromUtf8(p.readAllStandardOutput());
        r.err = QString::fromUtf8(p.readAllStandardError());
        return r;
    }
    static void scenes() {
        QTest::addColumn<QString>("file");
        const QDir dir(QString(MEX_SOURCE_DIR) + "/scenes");
        for (const QString& f : dir.entryList({"*.yaml"}, QDir::Files))
            QTest::newRow(qPrintable(f)) << dir.filePath(f);
    }
};

void TestCli::checkEveryScene_data() {
    scenes();
}

void TestCli::checkEveryScene() {
    QFETCH(QString, file);
    const Result r = run({"check", file});
    QVERIFY2(r.code == 0, qPrintable(r.out + r.err));
    QVERIFY(r.out.contains("robots:"));
    QVERIFY(r.out.contains("level 1: dof"));
    QVERIFY(r.out.trimmed().endsWith("ok"));
    QVERIFY(!r.out.contains("IN COLLISION"));
}

void TestCli::checkSharedRobots_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("expect");
    QTest::newRow("kuka iiwa") << "shared_kuka.yaml"
                               << "iiwa           R7         dof 7";
    QTest::newRow("baxter") << "shared_baxter.yaml"
                            << "baxter         R14        dof 14";
}

void TestCli::checkSharedRobots() {
    if (!QFileInfo::exists(QString(MEX_SHARED_DIR) + "/robots"))
        QSKIP("../shared is absent: no third-party robots");
    QFETCH(QString, file);
    QFETCH(QString, expect);
    const Result r = run({"check", QString(MEX_TEST_DATA) + "/" + file});
    QVERIFY2(r.code == 0, qPrintable(r.out + r.err));
    QVERIFY2(r.out.contains(expect), qPrintable(r.out));
    if (file.contains("baxter")) {
        QVERIFY(r.err.contains("meshes/base/PEDESTAL.DAE"));
        QVERIFY(r.err.contains("meshes/torso/base_link.DAE"));
        // The real 14-dof robot (meshes for collision) also explores.
        const Result e = run({"explore", QString(MEX_TEST_DATA) + "/" + file, "--samples", "200"});
        QVERIFY2(e.code == 0, qPrintable(e.out + e.err));
        QVERIFY2(e.out.contains("p0  level 1"), qPrintable(e.out));
    }
}

void TestCli::checkReportsErrors() {
    QTemporaryDir dir;
    const QString path = dir.filePath("bad.yaml");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(
        "robots:\n  - name: a\n    shape: {type: disk, radius: 0.1}\n    space: R2\n    start: [0, "
        "0]\n"
        "    goal: [0.5, 0]\n    colour: [1, 0, 0]\n");
    f.close();
    const Result r = run({"check", path});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(path + ":7:5: error: unknown key 'colour'"), qPrintable(r.err));
    // Start in collision with an obstacle: loads, but check fails naming the pair.
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(
        "robots:\n  - name: a\n    shape: {type: disk, radius: 0.1}\n    space: R2\n    start: [0, "
        "0]\n"
        "    goal: [0.5, 0]\nobstacles:\n  - {name: rock, shape: {type: sphere, radius: 0.2}}\n");
    f.close();
    const Result c = run({"check", path});
    QCOMPARE(c.code, 1);
    QVERIFY2(c.err.contains("start in collision: a / rock"), qPrintable(c.err));
}

// OMPL.app problems and their solution paths: `check --path` accepts the
// shipped paths and names the first state in collision of a path that is not free.
void TestCli::checkOmplAppProblemAndPath() {
    const QString dir = QStringLiteral(MEX_SOURCE_DIR "/scenes/omplapp/");
    for (const QString name : {"pillars_planar", "windows"}) {
        const Result r = run({"check", dir + name + ".cfg", "--path", dir + name + ".path"});
        QVERIFY2(r.code == 0, qPrintable(r.out + r.err));
        QVERIFY(r.out.contains("path collision-free"));
        QVERIFY(r.out.trimmed().endsWith("ok"));
    }
    QTemporaryDir tmp;
    const QString bad = tmp.filePath("through_pillar.path");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("-7 0 0\n0 3 0\n7 0 0\n");
    f.close();
    const Result c = run({"check", dir + "pillars_planar.cfg", "--path", bad});
    QCOMPARE(c.code, 1);
    QVERIFY2(c.err.contains("state 2 of 3 is in collision (robot / world)"), qPrintable(c.err));
    QVERIFY(c.out.contains("NOT FREE"));
    // A path of another problem's size is an error naming the file and line.
    const Result w = run({"check", dir + "windows.cfg", "--path", dir + "pillars_planar.path"});
    QCOMPARE(w.code, 1);
    QVERIFY2(w.err.contains("pillars_planar.path:1:1: error: a state of the path has 3 numbers"),
             qPrintable(w.err));
    QCOMPARE(run({"check", dir + "windows.cfg", "--path"}).code, 2);
}

void TestCli::exploreAutoEveryScene_data() {
    scenes();
}

void TestCli::exploreAutoEveryScene() {
    QFETCH(QString, file);
    QTemporaryDir dir;
    const QString json = dir.filePath("tree.json");
    const Result r = run({"explore", file, "--auto", "--json", json});
    QVERIFY2(r.code == 0, qPrintable(r.out + r.err));
    QVERIFY(r.out.contains("root ("));
    QFile f(json);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject doc = QJsonDocument::fromJson(f.readAll()).object();
    QCOMPARE(doc["format"].toString(), QString("motion-explorer-tree"));
    const QJsonArray nodes = doc["nodes"].toArray();
    QVERIFY2(nodes.size() >= 2, "no minimum found");
    const int levels = doc["bundle"].toObject()["levels"].toArray().size();
    int top = 0;
    for (const auto& v : nodes) {
        const QJsonObject n = v.toObject();
        if (n["parent"].toInt() < 0)
            continue;
        QVERIFY(n["waypoints"].toArray().size() >= 2);
        QVERIFY(n["cost"].toDouble() > 0);
        if (n["level"].toInt() == levels - 1)
            ++top;
    }
    QVERIFY2(top >= 1, "--auto reached no minimum of the full problem");
}

void TestCli::exploreSelect() {
    const QString file = QString(MEX_SOURCE_DIR) + "/scenes/three_spheres.yaml";
    const Result r = run({"explore", file, "--select", "1", "--samples", "600"});
    QVERIFY2(r.code == 0, qPrintable(r.out + r.err));
    QVERIFY2(r.out.contains("p1.0  level 2"), qPrintable(r.out));
    const Result bad = run({"explore", file, "--select", "7"});
    QCOMPARE(bad.code, 1);
    QVERIFY(bad.err.contains("names no node"));
}

void TestCli::badOptions() {
    const QString file = QString(MEX_SOURCE_DIR) + "/scenes/crossing_disks.yaml";
    QCOMPARE(run({"explore", file, "--budget", "soon"}).code, 2);
    QCOMPARE(run({"explore", file, "--frobnicate"}).code, 2);
    QCOMPARE(run({"nonsense"}).code, 2);
    const Result v = run({"--version"});
    QCOMPARE(v.code, 0);
    QVERIFY(v.out.startsWith("motion-explorer-cli "));
}

void TestCli::benchBookkeeping() {
    QTemporaryDir dir;
    const QString json = dir.filePath("bench.json"), md = dir.filePath("bench.md");
    QStringList args = {"bench",      QString(MEX_SOURCE_DIR) + "/scenes/crossing_disks.yaml",
                        "--seeds",    "2",
                        "--json",     json,
                        "--markdown", md,
                        "--csv",      dir.filePath("csv")};
#ifdef MEX_HAVE_PLOT
    args << "--plot" << dir.filePath("plot");
#endif
    const Result r = run(args);
    QVERIFY2(r.code == 0, qPrintable(r.out + r.err));
    QVERIFY(r.out.startsWith("CPU: "));
    QFile f(json);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject doc = QJsonDocument::fromJson(f.readAll()).object();
    QCOMPARE(doc["seeds"].toInt(), 2);
    const QJsonObject scene = doc["scenes"].toArray().at(0).toObject();
    QCOMPARE(scene["scene"].toString(), QString("Crossing disks"));
    const QJsonObject level = scene["levels"].toArray().at(0).toObject();
    QCOMPARE(level["expected"].toInt(), 2);
    // The stopping rule makes the explorer's counts exact on any machine.
    QCOMPARE(level["minima"].toArray(), QJsonArray({2, 2}));
    // The fidelity oracle names both classes: the disks are planar.
    QCOMPARE(level["classes"].toArray(), QJsonArray({2, 2}));
    // Nor does the explorer's own test join its two minima afterwards.
    QCOMPARE(level["own_joined"].toArray(), QJsonArray({0, 0}));
    // Baseline A runs for the explorer's time, so how much it finds depends
    // on the machine: only that its classes are counted is checked.
    QVERIFY(level.contains("baseline_a_classes"));
    QCOMPARE(level["samples"].toArray().size(), 2);
    for (const auto& n : level["samples"].toArray())
        QVERIFY(n.toInt() > 0);
    for (const auto& t : level["time_to_expected"].toArray())
        QVERIFY(t.toDouble() > 0);
    QCOMPARE(scene["baseline_a"].toArray().size(), 2);
    QCOMPARE(scene["baseline_b"].toArray().size(), 2);
    // A's time to the classes our level listed: never before it has as
    // many classes as were expected (it needs those among its own).
    for (const auto& b : scene["baseline_a"].toArray()) {
        const QJsonObject run = b.toObject();
        QVERIFY(run.contains("time_to_our_classes"));
        const double toOurs = run["time_to_our_classes"].toVariant().value<double>();
        const double toExpected = run["time_to_expected"].toVariant().value<double>();
        if (toOurs >= 0)
            QVERIFY(toExpected >= 0 && toExpected <= toOurs);
    }
    // Baseline B's classes are counted too (it runs for a time as well).
    for (const auto& b : scene["baseline_b"].toArray()) {
        const QJsonObject run = b.toObject();
        QVERIFY(run["classes"].toInt() >= 0);
        QVERIFY(run["classes"].toInt() <= run["minima"].toInt());
    }
    QFile m(md);
    QVERIFY(m.open(QIODevice::ReadOnly));
    const QByteArray table = m.readAll();
    QVERIFY(table.contains("| Crossing disks | full | 1 (2) | 2.0 | 2 |"));
    QVERIFY(table.contains("| oracle classes | joined by own test |"));
    QVERIFY(table.contains("| A: time to expected | A: time to our classes |"));
    QVERIFY(QFileInfo::exists(dir.filePath("csv/crossing_disks.csv")));
#ifdef MEX_HAVE_PLOT
    // The convergence chart: the explorer's level in the first colour, the
    // OMPL baseline in the next.
    const QImage png(dir.filePath("plot/crossing_disks.png"));
    QCOMPARE(png.size(), QSize(960, 540));
    QVERIFY(mex::test::countAll(png, mex::test::closeTo(QColor(0, 114, 178))) > 50);
    QVERIFY(mex::test::countAll(png, mex::test::closeTo(QColor(213, 94, 0))) > 50);
#endif
    const Result c =
        run({"bench", "--collision", QString(MEX_SOURCE_DIR) + "/scenes/crossing_disks.yaml",
             "--configs", "20000"});
    QVERIFY2(c.code == 0, qPrintable(c.out + c.err));
    QVERIFY(c.out.contains("ratio ours/FCL"));
}

void TestCli::benchWatchdog() {
    QTemporaryDir dir;
    const QString scene = QString(MEX_SOURCE_DIR) + "/scenes/crossing_disks.yaml";
    auto hangsIn = [&](const QStringList& extra, int* runHung) {
        const QString json = dir.filePath("w.json"), md = dir.filePath("w.md");
        const Result r = run(
            QStringList{"bench", scene, "--seeds", "1", "--json", json, "--markdown", md} + extra);
        if (r.code != 0)
            return QString("exit %1: %2").arg(r.code).arg(r.out + r.err);
        QFile f(json), m(md);
        if (!f.open(QIODevice::ReadOnly) || !m.open(QIODevice::ReadOnly))
            return QString("no tables written");
        const QJsonObject doc = QJsonDocument::fromJson(f.readAll()).object();
        *runHung = doc["records"].toArray().at(0).toObject()["explorer"].toObject()["hung"].toBool()
                       ? 1
                       : 0;
        const int hangs = doc["hangs"].toInt(-1);
        if (doc["scenes"].toArray().at(0).toObject()["hangs"].toInt(-1) != hangs)
            return QString("the scene's count differs from the run's");
        if (!m.readAll().contains(
                QString("Runs the watchdog stopped (hangs): %1 of 1.").arg(hangs).toUtf8()))
            return QString("the table does not count %1 hangs").arg(hangs);
        return QString::number(hangs);
    };
    // The default watchdog (600 s) lets the crossing disks end by the rule.
    int hung = -1;
    QCOMPARE(hangsIn({}, &hung), QString("0"));
    QCOMPARE(hung, 0);
    // A microsecond's watchdog stops the first expansion on any machine:
    // its thousands of checks cannot end within it.
    QCOMPARE(hangsIn({"--watchdog", "0.000001"}, &hung), QString("1"));
    QCOMPARE(hung, 1);
    QCOMPARE(run({"bench", scene, "--watchdog", "0"}).code, 2);
}

void TestCli::benchShardsMerge() {
    QTemporaryDir dir;
    const QString scene = QString(MEX_SOURCE_DIR) + "/scenes/crossing_disks.yaml";
    const QString a = dir.filePath("a.json"), b = dir.filePath("b.json");
    const QString merged = dir.filePath("m.json"), md = dir.filePath("m.md");
    // Two slices of the (scene, seed) runs, one seed each.
    for (const auto& [shard, file] : {std::pair{"1/2", a}, std::pair{"2/2", b}}) {
        const Result r = run({"bench", scene, "--seeds", "2", "--shard", shard, "--json", file});
        QVERIFY2(r.code == 0, qPrintable(r.out + r.err));
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject doc = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(doc["records"].toArray().size(), 1);
        QCOMPARE(doc["shard"].toString(), QString(shard));
    }
    const Result m = run({"bench", "--merge", a, b, "--json", merged, "--markdown", md});
    QVERIFY2(m.code == 0, qPrintable(m.out + m.err));
    QVERIFY(m.out.startsWith("2 runs from 2 files"));
    QFile f(merged);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject doc = QJsonDocument::fromJson(f.readAll()).object();
    QCOMPARE(doc["seeds"].toInt(), 2);
    const QJsonObject s = doc["scenes"].toArray().at(0).toObject();
    QCOMPARE(s["seeds"].toArray(), QJsonArray({1, 2}));
    const QJsonObject level = s["levels"].toArray().at(0).toObject();
    QCOMPARE(level["minima"].toArray(), QJsonArray({2, 2}));
    // Every ratio the table shows is in the JSON too (its value depends on
    // what baseline A finds in the explorer's time, so on the machine).
    QVERIFY(level.contains("ratio_minima_ours_to_a"));
    QVERIFY(level.contains("ratio_time_to_expected_a_to_ours"));
    // The summary is made from the records: the median of two seeds is
    // their mean, and CPU/wall is each record's CPU time over its wall time.
    const QJsonArray first = level["time_to_first"].toArray();
    QCOMPARE(first.size(), 2);
    QCOMPARE(level["median"].toObject()["time_to_first"].toObject()["median"].toDouble(),
             0.5 * (first[0].toDouble() + first[1].toDouble()));
    const QJsonArray records = doc["records"].toArray();
    QCOMPARE(records.size(), 2);
    const QJsonArray load = level["cpu_per_wall"].toArray();
    QCOMPARE(load.size(), 2);
    for (int k = 0; k < 2; ++k) {
        const QJsonObject l0 =
            records[k].toObject()["explorer"].toObject()["levels"].toArray().at(0).toObject();
        QCOMPARE(load[k].toDouble(), l0["cpu_seconds"].toDouble() / l0["seconds"].toDouble());
        // Sampling is a part of the expansion, and its CPU time a part of
        // the expansion's.
        const double sampling = l0["sampling_seconds"].toDouble();
        QVERIFY(sampling > 0 && sampling <= l0["seconds"].toDouble());
        QVERIFY(l0["sampling_cpu_seconds"].toDouble() <= l0["cpu_seconds"].toDouble());
        QCOMPARE(level["sampling_cpu_per_wall"].toArray()[k].toDouble(),
                 l0["sampling_cpu_seconds"].toDouble() / sampling);
    }
    QFile mf(md);
    QVERIFY(mf.open(QIODevice::ReadOnly));
    const QByteArray table = mf.readAll();
    QVERIFY(table.contains("| Crossing disks | full | 1 (2) | 2.0 | 2 |"));
    // The paper's time for the level is a column, and its ratio to ours is
    // in the JSON.
    QVERIFY(table.contains("| 0.47 s | "));
    QCOMPARE(level["paper_seconds"].toDouble(), 0.47);
    const double ours = level["median"].toObject()["time_to_first"].toObject()["median"].toDouble();
    QCOMPARE(level["ratio_first_paper_to_ours"].toDouble(), 0.47 / ours);
    // Samples drawn when the first minimum came: some, and no more than all.
    const QJsonArray toFirst = level["samples_to_first"].toArray(),
                     drawn = level["samples"].toArray();
    QCOMPARE(toFirst.size(), 2);
    for (int k = 0; k < 2; ++k)
        QVERIFY(toFirst[k].toDouble() > 0 && toFirst[k].toDouble() <= drawn[k].toDouble());
    // The side-by-side against the paper and its code on this machine.
    const QString peerJson = dir.filePath("peer.json");
    const Result p = run({"bench", "--peer-table", a, b, "--json", peerJson});
    QVERIFY2(p.code == 0, qPrintable(p.out + p.err));
    QVERIFY(p.out.contains("| Crossing disks | full | 1 (2) | "));
    QVERIFY(p.out.contains("| 0.47 s | "));
    QVERIFY(p.out.contains("| 0.51 s | "));
    QVERIFY(p.out.contains(" of 1 levels with a reference"));
    QFile pf(peerJson);
    QVERIFY(pf.open(QIODevice::ReadOnly));
    const QJsonObject peerLevel = QJsonDocument::fromJson(pf.readAll())
                                      .object()["scenes"]
                                      .toArray()
                                      .at(0)
                                      .toObject()["levels"]
                                      .toArray()
                                      .at(0)
                                      .toObject();
    QCOMPARE(peerLevel["peer_seconds"].toDouble(), 0.51);
    QCOMPARE(peerLevel["ratio_first_peer_to_ours"].toDouble(), 0.51 / ours);
    QCOMPARE(run({"bench", "--peer-table"}).code, 2);
    // Bad input: a slice that does not exist, a shard without a file, a
    // file that is not a bench record.
    QCOMPARE(run({"bench", scene, "--shard", "3/2", "--json", a}).code, 2);
    QCOMPARE(run({"bench", scene, "--shard", "1/2"}).code, 2);
    const Result bad = run({"bench", "--merge", a, dir.filePath("missing.json")});
    QCOMPARE(bad.code, 1);
    QVERIFY(bad.err.contains("missing.json"));
}

void TestCli::benchFidelityOneCase() {
    // --case picks cases by name; the JSON names the case, its 12 classes
    // and, per run, the class of every listed minimum; the table has the
    // beyond-truth column.
    QTemporaryDir dir;
    const QString json = dir.filePath("fidelity.json");
    const Result r =
        run({"bench", "--fidelity", "--case", "three crossing", "--seeds", "1", "--json", json});
    QCOMPARE(r.code, 0);
    QFile f(json);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonArray cases = QJsonDocument::fromJson(f.readAll()).object()["cases"].toArray();
    QCOMPARE(cases.size(), 1);
    QCOMPARE(cases[0].toObject()["name"].toString(), QString("three crossing disks"));
    QCOMPARE(cases[0].toObject()["classes"].toArray().size(), 12);
    const QJsonObject run1 = cases[0].toObject()["runs"].toArray()[0].toObject();
    QCOMPARE(run1["classes"].toArray().size(), run1["listed"].toInt());
    QVERIFY(run1["classes"].toArray()[0].toString().startsWith("disk"));
    QVERIFY(r.out.contains("| three crossing disks | 12 |"));
    QVERIFY(r.out.contains("| beyond truth |"));
    // No such case: usage error, and the cases are listed.
    const Result none = run({"bench", "--fidelity", "--case", "no such case"});
    QCOMPARE(none.code, 2);
    QVERIFY(none.err.contains("corridor, two pockets"));
}

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
