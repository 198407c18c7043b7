// Sessions in the application: save and open in a fresh window, a scene file
// changed since (keep: invalid minima marked; fresh: empty tree), broken
// session files (message, no crash, old tree kept) and the recovery file of a
// run killed with SIGKILL. The windows are never shown: nothing is rendered.
#include <QtTest>

#include <QAction>
#include <QDoubleSpinBox>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QProcess>
#include <QPushButton>
#include <QSpinBox>
#include <QTemporaryDir>

#include <csignal>
#include <map>

#include "ConvergenceChart.h"
#include "ExplorerWorker.h"
#include "FiberBundleEditor.h"
#include "IsolatedSettings.h"
#include "MainWindow.h"
#include "MinimaTreeModel.h"
#include "TestUtil.h"
#include "TimeScale.h"
#include "io/Session.h"

using namespace mex;

class TestGuiSession : public QObject {
    Q_OBJECT
  private:
    QTemporaryDir dir_;

    /// A copy of crossing_disks.yaml in the temporary folder (so it can be edited).
    QString sceneCopy(const QString& name) {
        return test::sceneCopy(dir_, "crossing_disks.yaml", name);
    }

    /// Opens \p scene in \p w and expands the root until it is done.
    bool explore(MainWindow& w, const QString& scene) {
        if (!w.openScene(scene))
            return false;
        QSignalSpy finished(w.worker(), &ExplorerWorker::finished);
        if (!w.expandNode(0))
            return false;
        return finished.wait(30000) && w.minimaModel()->nodeCount() >= 3;
    }

    static void write(const QString& path, const QByteArray& bytes) {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(bytes);
    }

    static QByteArray read(const QString& path) {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }

  private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        test::isolateSettings(dir_, "test_gui_session");
        test::isolateRecovery(dir_);
    }

    void saveThenOpenRestoresTreeSelectionAndCamera() {
        const QString scene = sceneCopy("save.yaml");
        const QString file = dir_.filePath("save.session.json");
        std::vector<double> camera;
        std::vector<MinimumRecord> saved;
        {
            MainWindow w;
            QVERIFY(explore(w, scene));
            w.selectMinimum(2);
            QCOMPARE(w.selectedMinimum(), 2);
            w.setCamera({0.5, -3.0, 2.0, 0.1, 0.2, 0.0, 0.0, 0.0, 1.0});
            camera = w.camera();
            for (int id = 0; id < w.minimaModel()->nodeCount(); ++id)
                saved.push_back(w.minimaModel()->record(id));
            QString error;
            QVERIFY2(w.writeSession(file, &error), qPrintable(error));
        }
        MainWindow w;
        QVERIFY(w.openSession(file));
        QCOMPARE(w.scenePath(), QFileInfo(scene).absoluteFilePath());
        const MinimaTreeModel* m = w.minimaModel();
        QCOMPARE(m->nodeCount(), static_cast<int>(saved.size()));
        for (int id = 1; id < m->nodeCount(); ++id) {
            QCOMPARE(m->record(id).parent, saved[id].parent);
            QCOMPARE(m->record(id).level, saved[id].level);
            QCOMPARE(m->record(id).cost, saved[id].cost);
            QVERIFY(m->record(id).path == saved[id].path);
            QVERIFY(!m->record(id).invalid);
        }
        QCOMPARE(w.selectedMinimum(), 2);
        // The convergence chart draws the saved expansions again: a curve
        // per expanded node, a step per minimum it found.
        auto* chart = w.findChild<ConvergenceChart*>("convergenceChart");
        QVERIFY(chart);
        std::map<int, int> found;  // parent -> children
        for (size_t id = 1; id < saved.size(); ++id)
            ++found[saved[id].parent];
        QCOMPARE(chart->curves().size(), found.size());
        int steps = 0;
        for (const ConvergenceCurve& c : chart->curves())
            steps += c.minima.back().second;
        QCOMPARE(steps, static_cast<int>(saved.size()) - 1);
        const std::vector<double> restored = w.camera();
        QCOMPARE(restored.size(), size_t(9));
        for (size_t i = 0; i < 9; ++i)
            QVERIFY2(
                std::abs(restored[i] - camera[i]) < 1e-9,
                qPrintable(QString("camera[%1]: %2 vs %3").arg(i).arg(restored[i]).arg(camera[i])));
        // The restored tree is the explorer's: it expands on from there.
        QSignalSpy finished(w.worker(), &ExplorerWorker::finished);
        QVERIFY(w.expandNode(1));
        QVERIFY(finished.wait(30000));
    }

    void changedSceneKeepMarksInvalidMinimaFreshStartsOver() {
        const QString scene = sceneCopy("changed.yaml");
        const QString file = dir_.filePath("changed.session.json");
        int nodes = 0;
        {
            MainWindow w;
            QVERIFY(explore(w, scene));
            nodes = w.minimaModel()->nodeCount();
            QVERIFY(w.writeSession(file));
        }
        // A box on disk 1's line: every path of disk 1 from start to goal crosses it.
        QByteArray yaml = read(scene);
        yaml +=
            "obstacles:\n  - name: block\n    shape: {type: box, size: [0.1, 0.1, 0.2]}\n"
            "    pose: {xyz: [0.5, 0.0, 0.0]}\n";
        write(scene, yaml);

        {
            MainWindow w;
            w.setSceneChangedChoice(MainWindow::SceneChangedChoice::Keep);
            QVERIFY(w.openSession(file));
            const MinimaTreeModel* m = w.minimaModel();
            QCOMPARE(m->nodeCount(), nodes);
            QCOMPARE(m->invalidCount(), nodes - 1);
            const QModelIndex p0 = m->indexOf(1);
            QVERIFY(m->data(p0).toString().endsWith("(invalid)"));
            QCOMPARE(m->data(p0, Qt::ForegroundRole).value<QColor>(), QColor(Qt::gray));
            QCOMPARE(w.scene().obstacles.size(), size_t(1));
            const QString log = w.logView()->toPlainText();
            QVERIFY2(log.contains(QFileInfo(scene).absoluteFilePath() + " changed since"),
                     qPrintable(log));
            QVERIFY2(log.contains(QString("%1 of the minima collide").arg(nodes - 1)),
                     qPrintable(log));
        }
        {
            MainWindow w;
            w.setSceneChangedChoice(MainWindow::SceneChangedChoice::Fresh);
            QVERIFY(w.openSession(file));
            QCOMPARE(w.minimaModel()->nodeCount(), 1);
            QCOMPARE(w.scene().obstacles.size(), size_t(1));
            QCOMPARE(w.selectedMinimum(), 0);
        }
        {
            MainWindow w;
            w.setSceneChangedChoice(MainWindow::SceneChangedChoice::Cancel);
            QVERIFY(!w.openSession(file));
            QVERIFY(w.scenePath().isEmpty());
        }
    }

    void brokenSessionFilesAreReportedAndTheTreeStays_data() {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("message");
        QTest::newRow("truncated") << "truncated"
                                   << "JSON syntax error; truncated?";
        QTest::newRow("newer") << "newer"
                               << "version 99 is newer";
        QTest::newRow("nonsense") << "nonsense"
                                  << "not a valid session file";
        QTest::newRow("not a session") << "other"
                                       << "not a Motion Explorer session";
        QTest::newRow("bad tree") << "tree"
                                  << "field 'parent' must name an earlier node";
        QTest::newRow("missing") << "missing"
                                 << "cannot open session file";
    }

    void brokenSessionFilesAreReportedAndTheTreeStays() {
        QFETCH(QString, kind);
        QFETCH(QString, message);
        const QString scene = sceneCopy("broken.yaml");
        MainWindow w;
        QVERIFY(explore(w, scene));
        const int nodes = w.minimaModel()->nodeCount();
        const double cost = w.minimaModel()->record(1).cost;
        const QString good = dir_.filePath("good.session.json");
        QVERIFY(w.writeSession(good));
        QByteArray text = read(good);
        const QString bad = dir_.filePath("bad-" + kind + ".session.json");
        if (kind == "truncated")
            text = text.left(text.size() / 2);
        else if (kind == "newer")
            text.replace("\"version\": 1", "\"version\": 99");
        else if (kind == "nonsense")
            text = "\x01\x02 this is not JSON {{{";
        else if (kind == "other")
            text = "{\"format\": \"something-else\", \"version\": 1}";
        else if (kind == "tree")
            text.replace("\"parent\": 0", "\"parent\": 7");
        if (kind != "missing")
            write(bad, text);

        QVERIFY(!w.openSession(bad));
        auto* box = w.findChild<QMessageBox*>("sessionErrorBox");
        QVERIFY(box);
        QVERIFY(box->text().contains("could not be opened"));
        QVERIFY2(box->informativeText().contains(message), qPrintable(box->informativeText()));
        QVERIFY(box->informativeText().contains(bad));
        const QString log = w.logView()->toPlainText();
        QVERIFY2(log.contains("Could not open session " + bad) && log.contains(message),
                 qPrintable(log));
        // Nothing changed.
        QCOMPARE(w.scenePath(), QFileInfo(scene).absoluteFilePath());
        QCOMPARE(w.minimaModel()->nodeCount(), nodes);
        QCOMPARE(w.minimaModel()->record(1).cost, cost);
        QString why;
        QVERIFY(!w.worker()->treeJson(&why).empty());
        QSignalSpy finished(w.worker(), &ExplorerWorker::finished);
        QVERIFY(w.expandNode(1));
        QVERIFY(finished.wait(30000));
    }

    void killedRunLeavesARecoveryFileThatIsRestored() {
        const QString recovery = dir_.filePath("killed");
        QDir().mkpath(recovery);
        const QString file = recovery + "/recovery.session.json";
        QProcess app;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        env.insert("MEX_RECOVERY_DIR", recovery);
        env.insert("MEX_RECOVERY_ANSWER", "no");
        env.insert("XDG_CONFIG_HOME", dir_.filePath("child-config"));
        app.setProcessEnvironment(env);
        app.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        app.start(MEX_GUI_EXE, {"--expand-root", sceneCopy("killed.yaml")});
        QVERIFY(app.waitForStarted(10000));

        // Both minima of the crossing disks, written by the running program.
        Session s;
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < 30000) {
            QTest::qWait(50);
            if (!QFileInfo::exists(file))
                continue;
            s = loadSession(QFile::encodeName(file).toStdString());  // never half-written
            if (s.nodes.size() >= 3)
                break;
        }
        QVERIFY2(s.nodes.size() >= 3, "no recovery file with the minima within 30 s");
        QCOMPARE(app.state(), QProcess::Running);
        QCOMPARE(::kill(static_cast<pid_t>(app.processId()), SIGKILL), 0);
        QVERIFY(app.waitForFinished(mex::test::hangGuardMs(10000)));
        QCOMPARE(app.exitStatus(), QProcess::CrashExit);

        const Session left = loadSession(QFile::encodeName(file).toStdString());
        QVERIFY(left.nodes.size() >= 3);
        for (size_t i = 1; i < left.nodes.size(); ++i)
            QVERIFY(left.nodes[i].path.size() >= 2);

        qputenv("MEX_RECOVERY_DIR", recovery.toLocal8Bit());
        qputenv("MEX_RECOVERY_ANSWER", "yes");
        {
            MainWindow w;
            QVERIFY(w.offerRecovery());
            QCOMPARE(w.minimaModel()->nodeCount(), static_cast<int>(left.nodes.size()));
            for (size_t i = 1; i < left.nodes.size(); ++i)
                QCOMPARE(w.minimaModel()->record(static_cast<int>(i)).cost, left.nodes[i].cost);
            QVERIFY(w.logView()->toPlainText().contains("Restoring the last exploration"));
            w.close();  // a clean quit
        }
        QVERIFY(!QFileInfo::exists(file));

        // Declined: the file goes and nothing is opened.
        write(file, read(dir_.filePath("save.session.json")));
        qputenv("MEX_RECOVERY_ANSWER", "no");
        {
            MainWindow w;
            QVERIFY(!w.offerRecovery());
            QVERIFY(w.scenePath().isEmpty());
        }
        QVERIFY(!QFileInfo::exists(file));
        qputenv("MEX_RECOVERY_DIR", dir_.filePath("recovery").toLocal8Bit());
        qunsetenv("MEX_RECOVERY_ANSWER");
    }

    void autosaveFollowsNewMinima() {
        const QString file = MainWindow::recoveryPath();
        QFile::remove(file);
        MainWindow w;
        QVERIFY(explore(w, sceneCopy("autosave.yaml")));
        QVERIFY(QFileInfo::exists(file));
        const Session s = loadSession(QFile::encodeName(file).toStdString());
        QCOMPARE(static_cast<int>(s.nodes.size()), w.minimaModel()->nodeCount());
        QCOMPARE(s.bundle, w.bundle()->name());
    }

    void autosaveTimerWritesDuringALongExpansion() {
        // A sample budget no test waits for. First searches list the
        // crossing disks' two minima as the roadmap grows; the problem has
        // no third class, so after both none is reported until the budget
        // is spent, and every recovery write seen then is the timer's.
        const QString file = MainWindow::recoveryPath();
        QFile::remove(file);
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        w.setAutosaveInterval(50);
        QVERIFY(w.openScene(sceneCopy("timer.yaml")));
        auto* samples = w.findChild<QDoubleSpinBox*>("budgetSamplesBox");
        QVERIFY(samples);
        samples->setValue(1000000000);
        QSignalSpy progress(w.worker(), &ExplorerWorker::progress);
        QVERIFY(w.expandNode(0));
        // Sampling again with both minima listed: their first searches are
        // over (signals arrive in the order sent, minima after the search's
        // start).
        QTRY_VERIFY_WITH_TIMEOUT(
            w.minimaModel()->nodeCount() == 3 && !progress.isEmpty() &&
                progress.last().at(0).value<ExplorerProgress>().phase == "sampling",
            10000);
        const int listed = w.minimaModel()->nodeCount();
        QFile::remove(file);
        for (int round = 0; round < 3; ++round) {
            QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(file), 10000);
            QVERIFY(w.worker()->isBusy());
            QCOMPARE(w.minimaModel()->nodeCount(), listed);
            const Session s = loadSession(QFile::encodeName(file).toStdString());
            QCOMPARE(s.bundle, w.bundle()->name());
            QVERIFY(QFile::remove(file));
        }
        QSignalSpy finished(w.worker(), &ExplorerWorker::finished);
        w.worker()->cancel();
        QVERIFY(finished.wait(5000));
    }

    void sessionSavedDuringAnExpansionKeepsEveryField() {
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        QVERIFY(w.openScene(sceneCopy("busy.yaml")));
        QSignalSpy finished(w.worker(), &ExplorerWorker::finished);
        QVERIFY(w.expandNode(0));  // the scene's own sample budget
        QVERIFY(finished.wait(60000));
        QVERIFY(w.minimaModel()->nodeCount() > 1);
        // An expansion of the root again, one that no test waits for: the
        // window writes the session from its own copy of the tree.
        auto* samples = w.findChild<QDoubleSpinBox*>("budgetSamplesBox");
        QVERIFY(samples);
        samples->setValue(1000000000);
        QSignalSpy progress(w.worker(), &ExplorerWorker::progress);
        QVERIFY(w.expandNode(0));
        QVERIFY(progress.wait(10000));
        QVERIFY(w.worker()->isBusy());
        const QString file = dir_.filePath("busy.json");
        QString error;
        QVERIFY2(w.writeSession(file, &error), qPrintable(error));
        w.worker()->cancel();
        QVERIFY(finished.wait(5000));
        const Session busy = loadSession(QFile::encodeName(file).toStdString());
        // The same session written idle, from the explorer's own tree.
        const QString idleFile = dir_.filePath("idle.json");
        QVERIFY2(w.writeSession(idleFile, &error), qPrintable(error));
        const Session idle = loadSession(QFile::encodeName(idleFile).toStdString());
        QCOMPARE(busy.nodes.size(), idle.nodes.size());
        for (size_t i = 0; i < idle.nodes.size(); ++i) {
            QCOMPARE(busy.nodes[i].parent, idle.nodes[i].parent);
            QCOMPARE(busy.nodes[i].cost, idle.nodes[i].cost);
            QCOMPARE(busy.nodes[i].timeFound, idle.nodes[i].timeFound);
            QCOMPARE(busy.nodes[i].samplesWhenFound, idle.nodes[i].samplesWhenFound);
            QCOMPARE(busy.nodes[i].expansions, idle.nodes[i].expansions);
            QCOMPARE(busy.nodes[i].path, idle.nodes[i].path);
        }
        QCOMPARE(idle.nodes[0].expansions, 2);
        QVERIFY(idle.nodes[1].samplesWhenFound > 0);
    }

    void unsavedWorkIsNeverLostWithoutAQuestion() {
        // Opening another scene or quitting with minima that no session holds
        // asks first; Cancel keeps everything, Discard goes ahead, and a
        // written session needs no question.
        const QString scene = sceneCopy("unsaved.yaml");
        const QString other = sceneCopy("other.yaml");
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        QStringList asked;
        MainWindow::UnsavedChoice answer = MainWindow::UnsavedChoice::Cancel;
        w.setUnsavedWorkQuestion([&](const QString& text) {
            asked << text;
            return answer;
        });
        QVERIFY(!w.hasUnsavedWork());
        QVERIFY(explore(w, scene));
        const int nodes = w.minimaModel()->nodeCount();
        QVERIFY(w.hasUnsavedWork());
        QVERIFY(w.isWindowModified());
        QVERIFY(w.windowTitle().contains("[*]"));

        QVERIFY(!w.openSceneAsked(other));  // Cancel
        QCOMPARE(asked.size(), 1);
        QVERIFY2(asked.front().contains(QString("%1 minima").arg(nodes - 1)),
                 qPrintable(asked.front()));
        QCOMPARE(w.minimaModel()->nodeCount(), nodes);
        QCOMPARE(QFileInfo(w.scenePath()).fileName(), QString("unsaved.yaml"));

        w.show();
        QVERIFY(!w.close());  // Cancel: the window stays, with its tree
        QCOMPARE(asked.size(), 2);
        QVERIFY(w.isVisible());
        QCOMPARE(w.minimaModel()->nodeCount(), nodes);

        // Saved in a session: nothing to lose, no question.
        QVERIFY(w.writeSession(dir_.filePath("unsaved.session.json")));
        QVERIFY(!w.hasUnsavedWork());
        QVERIFY(!w.isWindowModified());
        QVERIFY(w.openSceneAsked(other));
        QCOMPARE(asked.size(), 2);
        QCOMPARE(QFileInfo(w.scenePath()).fileName(), QString("other.yaml"));

        // New minima again; Discard opens the other scene and quits.
        QVERIFY(explore(w, scene) || w.minimaModel()->nodeCount() > 1);
        answer = MainWindow::UnsavedChoice::Discard;
        QVERIFY(w.openSceneAsked(other));
        QCOMPARE(asked.size(), 3);
        QCOMPARE(w.minimaModel()->nodeCount(), 1);
        QVERIFY(w.close());
        QVERIFY(!w.isVisible());

        // Bundle edits not saved to the scene file count as unsaved work too.
        MainWindow e;
        e.setErrorDialogsEnabled(false);
        asked.clear();
        answer = MainWindow::UnsavedChoice::Cancel;
        e.setUnsavedWorkQuestion([&](const QString& text) {
            asked << text;
            return answer;
        });
        QVERIFY(e.openScene(scene));
        auto* add = e.bundleEditor()->findChild<QPushButton*>("addLevelButton");
        QVERIFY(add);
        add->click();
        QVERIFY(e.hasUnsavedWork());
        QVERIFY(e.isWindowModified());
        QVERIFY(!e.openSceneAsked(other));
        QCOMPARE(asked.size(), 1);
        QVERIFY2(asked.front().contains("bundle editor"), qPrintable(asked.front()));
    }

    void expandIsOffOnMinimaOfTheFullProblem() {
        // Crossing disks' bundle has one level: its minima solve the full
        // problem and there is nothing above them to expand onto.
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        w.setUnsavedWorkQuestion([](const QString&) { return MainWindow::UnsavedChoice::Discard; });
        QVERIFY(explore(w, sceneCopy("expand.yaml")));
        auto* expand = w.findChild<QAction*>("expandAction");
        QVERIFY(expand);
        w.selectMinimum(0);
        QVERIFY(expand->isEnabled());
        w.selectMinimum(1);
        QVERIFY(!expand->isEnabled());
        QVERIFY(expand->toolTip().contains("full problem"));
    }

    void editedBundleNotSavedInTheSceneComesBack() {
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        const QString scene = sceneCopy("edited.yaml");
        QVERIFY(w.openScene(scene));
        // Apply, without saving into the scene file, a bundle with disk 1 alone first.
        auto* editor = w.findChild<FiberBundleEditor*>("bundleEditor");
        QVERIFY(editor);
        BundleSpec spec = w.scene().fullBundle();
        spec.name = "disk1-first";
        LevelSpec base = spec.levels.front();
        base.components.pop_back();
        spec.levels.insert(spec.levels.begin(), base);
        emit editor->applyRequested(spec);
        QCOMPARE(w.bundle()->name(), std::string("disk1-first"));
        QCOMPARE(w.bundle()->size(), 2);
        QSignalSpy finished(w.worker(), &ExplorerWorker::finished);
        QVERIFY(w.expandNode(0));
        QVERIFY(finished.wait(30000));
        QVERIFY(w.minimaModel()->nodeCount() >= 2);
        const QString session = dir_.filePath("edited.session.json");
        QVERIFY(w.writeSession(session));
        QVERIFY(!read(scene).contains("disk1-first"));  // the scene file never had it

        MainWindow back;
        back.setErrorDialogsEnabled(false);
        QVERIFY(back.openSession(session));
        QCOMPARE(back.bundle()->name(), std::string("disk1-first"));
        QCOMPARE(back.bundle()->size(), 2);
        QCOMPARE(back.minimaModel()->nodeCount(), w.minimaModel()->nodeCount());
        auto* backEditor = back.findChild<FiberBundleEditor*>("bundleEditor");
        QCOMPARE(backEditor->currentBundle().name, std::string("disk1-first"));
        QCOMPARE(backEditor->currentBundle().levels.size(), size_t(2));
        QVERIFY(back.logView()->toPlainText().contains("comes from the session"));
    }
};

QTEST_MAIN(TestGuiSession)
#include "test_gui_session.moc"
