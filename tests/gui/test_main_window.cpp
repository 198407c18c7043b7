// MainWindow: opening, reloading, and a bad scene that must leave the open
// one in place and show every message.
#include <QtTest>

#include <functional>

#include <osgText/Text>

#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QToolBar>
#include <QUndoStack>

#include "ComparePanel.h"
#include "ConvergenceChart.h"
#include "ConvergencePlot.h"
#include "ExplorationOverlay.h"
#include "ExplorerWorker.h"
#include "FiberBundleEditor.h"
#include "IsolatedSettings.h"
#include "MainWindow.h"
#include "MinimaTreeModel.h"
#include "MinimaTreeView.h"
#include "PixelProbe.h"
#include "PlaybackBar.h"
#include "SceneView.h"
#include "SuggestionDialog.h"
#include "VideoFrames.h"
#include "ViewLegend.h"

using namespace mex;
using mex::test::closeTo;
using mex::test::countAll;
using mex::test::countNear;

namespace {
/// Shows \p w at \p size, opens scenes/\p scene and expands the root;
/// false if any step failed or the expansion did not end within a minute.
bool showAndExpandRoot(MainWindow& w, const char* scene, QSize size) {
    w.setErrorDialogsEnabled(false);
    w.resize(size);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w) ||
        !w.openScene(QStringLiteral(MEX_SOURCE_DIR "/scenes/") + scene))
        return false;
    QSignalSpy finished(w.worker(), &ExplorerWorker::finished);
    return w.expandNode(0) && finished.wait(60000);
}
}  // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
  private:
    QTemporaryDir dir_;

    QString statusText(MainWindow& w) {
        QString s;
        for (QLabel* l : w.statusBar()->findChildren<QLabel*>())
            s += l->text() + "|";
        return s;
    }

    /// Drags \p file onto \p w and drops it, as a file manager would; false
    /// if the window refuses the drag.
    static bool dropFile(MainWindow& w, const QString& file) {
        QMimeData data;
        data.setUrls({QUrl::fromLocalFile(file)});
        const QPoint at = w.rect().center();
        QDragEnterEvent enter(at, Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&w, &enter);
        if (!enter.isAccepted())
            return false;
        QDropEvent drop(at, Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&w, &drop);
        return true;
    }

  private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        test::isolateSettings(dir_, "test_main_window");
    }

    void opensASceneAndShowsItsName() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.scenePath().isEmpty());
        QVERIFY(w.openScene(MEX_SOURCE_DIR "/scenes/crossing_disks.yaml"));
        QVERIFY(w.windowTitle().contains("Crossing disks"));
        QVERIFY2(statusText(w).contains("2 robots, 2 dof"), qPrintable(statusText(w)));
        QVERIFY(w.sceneView()->builder().robotNode(1) != nullptr);
        QVERIFY(w.logView()->toPlainText().contains("Opened 'Crossing disks'"));
        QTRY_VERIFY(w.sceneView()->framesDrawn() > 0);
    }

    void badSceneKeepsTheOpenOneAndReportsEveryMessage() {
        MainWindow w;
        w.show();
        QVERIFY(w.openScene(MEX_SOURCE_DIR "/scenes/crossing_disks.yaml"));
        const QString good = w.scenePath();

        const QString bad = dir_.filePath("bad.yaml");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(
            "name: Bad\nrobots:\n  - name: r\n    shape: {type: blob, radius: 0.1}\n    space: R2\n"
            "    start: [0, 0]\n    goal: [0.5, 0]\n  - name: s\n    shape: {type: sphere, radius: "
            "0.1}\n"
            "    space: R9-line\n    start: [0, 0]\n    goal: [0, 0]\n");
        f.close();
        QVERIFY(!w.openScene(bad));
        QCOMPARE(w.scenePath(), good);
        QVERIFY(w.windowTitle().contains("Crossing disks"));
        QVERIFY(w.sceneView()->builder().robotNode(0) != nullptr);
        QCOMPARE(w.scene().robots.size(), size_t(2));

        const QString log = w.logView()->toPlainText();
        const QRegularExpression line4("bad\\.yaml:4:\\d+: error: "),
            line10("bad\\.yaml:10:\\d+: error: ");
        QVERIFY2(line4.match(log).hasMatch() && line10.match(log).hasMatch(), qPrintable(log));

        auto* box = w.findChild<QMessageBox*>("loadErrorBox");
        QVERIFY(box);
        QTRY_VERIFY(box->isVisible());
        QVERIFY(line4.match(box->informativeText()).hasMatch());
        QVERIFY(line10.match(box->informativeText()).hasMatch());
        box->accept();
    }

    void reloadPicksUpChanges() {
        const QString path = dir_.filePath("edit.yaml");
        QFile src(MEX_SOURCE_DIR "/scenes/crossing_disks.yaml");
        QVERIFY(src.open(QIODevice::ReadOnly));
        const QByteArray text = src.readAll();
        auto write = [&](const QByteArray& t) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write(t);
        };
        write(text);
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        QVERIFY(!w.reload());  // nothing open yet
        QVERIFY(w.openScene(path));
        QByteArray renamed = text;
        renamed.replace("name: Crossing disks", "name: Edited disks");
        write(renamed);
        QVERIFY(w.reload());
        QVERIFY(w.windowTitle().contains("Edited disks"));
        write("name: [unterminated\n");
        QVERIFY(!w.reload());
        QVERIFY(w.windowTitle().contains("Edited disks"));
        QVERIFY(w.findChild<QMessageBox*>("loadErrorBox") == nullptr);
    }

    void droppedSceneFileIsOpened() {
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.acceptDrops());
        QVERIFY(dropFile(w, MEX_SOURCE_DIR "/scenes/crossing_disks.yaml"));
        QVERIFY(w.scenePath().endsWith("crossing_disks.yaml"));
        QVERIFY(w.windowTitle().contains("Crossing disks"));
    }

    // An OMPL.app problem opens by drag and drop like a scene, draws its
    // meshes, and becomes a scene file through File > Save As Scene; its
    // sequences cannot be saved into the .cfg itself.
    void omplAppProblemOpensAndSavesAsScene() {
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(dropFile(w, MEX_SOURCE_DIR "/scenes/omplapp/pillars_planar.cfg"));
        QVERIFY2(w.scenePath().endsWith("pillars_planar.cfg"),
                 qPrintable(w.logView()->toPlainText()));
        QVERIFY(w.windowTitle().contains("Pillars (OMPL.app format)"));
        QCOMPARE(w.scene().robots[0].space.kind, SpaceKind::SE2);
        QVERIFY(w.sceneView()->builder().robotNode(0) != nullptr);
        QTRY_VERIFY(w.sceneView()->framesDrawn() > 0);

        auto* save = w.bundleEditor()->findChild<QPushButton*>("saveButton");
        QVERIFY(save);
        save->click();
        auto* status = w.bundleEditor()->findChild<QLabel*>("statusLabel");
        QVERIFY(status && status->text().contains("Save As Scene"));

        const QString yaml = dir_.filePath("converted/pillars.yaml");
        QVERIFY(QDir(dir_.path()).mkpath("converted"));
        QString error;
        QVERIFY2(w.saveSceneAs(yaml, &error), qPrintable(error));
        QFile f(yaml);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(f.readAll());
        QVERIFY2(text.contains("mesh: ../"), qPrintable(text));
        QVERIFY(w.openScene(yaml));
        QCOMPARE(w.scene().robots.size(), size_t(1));
        QCOMPARE(w.scene().obstacles.size(), size_t(1));
        QCOMPARE(w.scene().robots[0].start, (std::vector<double>{-7, 0, 0}));
    }

    // Suggest in the bundle editor: the ranking arrives from its thread, "Use"
    // adds the chosen sequence to the editor as one undoable step.
    void suggestAddsAnUndoableSequence() {
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        QVERIFY(w.openScene(MEX_SOURCE_DIR "/scenes/crossing_disks.yaml"));
        auto* suggest = w.bundleEditor()->findChild<QPushButton*>("suggestButton");
        QVERIFY(suggest);
        suggest->click();
        auto* dialog = w.findChild<SuggestionDialog*>("suggestionDialog");
        QVERIFY(dialog);
        // One proposal (the disks one at a time) and the scene's own sequence.
        QTRY_COMPARE_WITH_TIMEOUT(dialog->trials().size(), size_t(2), 120000);
        auto* table = dialog->findChild<QTableWidget*>("suggestionTable");
        QCOMPARE(table->rowCount(), 2);
        int row = 0;
        while (dialog->trials()[row].sceneOwn)
            ++row;
        const std::string name = dialog->trials()[row].candidate.bundle.name;
        QVERIFY(table->item(row, 0)->text().startsWith(QString::fromStdString(name)));
        auto* combo = w.bundleEditor()->findChild<QComboBox*>("bundleCombo");
        const int before = combo->count();
        table->selectRow(row);
        dialog->findChild<QPushButton*>("useSequenceButton")->click();
        QCOMPARE(combo->count(), before + 1);
        QCOMPARE(w.bundleEditor()->currentBundle().name, name);
        // The tree still explores the scene's sequence, and the editor says so.
        QVERIFY(combo->itemText(0).endsWith("(explored)"));
        QVERIFY(!w.bundleEditor()->showsExplored());
        QVERIFY(!w.bundleEditor()->findChild<QLabel*>("exploredLabel")->isHidden());
        QCOMPARE(w.bundleEditor()->currentBundle().levels.size(), size_t(2));
        QVERIFY(w.bundleEditor()->isAdmissible());
        w.bundleEditor()->undoStack()->undo();
        QCOMPARE(combo->count(), before);
    }

    // The way in: a toolbar with Open, Expand, Cancel, Play and Screenshot, each
    // with a status tip, and Help > Manual listing every shortcut of the menus.
    void toolbarAndManual() {
        MainWindow w;
        w.show();
        auto* bar = w.findChild<QToolBar*>("mainToolBar");
        QVERIFY(bar);
        QCOMPARE(bar->actions().size(), 7);
        QVERIFY(bar->actions().contains(w.findChild<QAction*>("expandFullAction")));
        QVERIFY(bar->actions().contains(w.findChild<QAction*>("recordAction")));
        QVERIFY(bar->actions().contains(w.findChild<QAction*>("expandAction")));
        for (QAction* a : bar->actions())
            QVERIFY2(!a->statusTip().isEmpty(), qPrintable(a->text()));
        auto* manual = w.findChild<QAction*>("manualAction");
        QVERIFY(manual);
        manual->trigger();
        auto* text = w.findChild<QTextBrowser*>("manualText");
        QVERIFY(text);
        const QString shown = text->toPlainText();
        int listed = 0;
        std::function<void(QMenu*)> walk = [&](QMenu* menu) {
            for (QAction* a : menu->actions()) {
                if (a->menu()) {
                    walk(a->menu());
                } else if (!a->shortcut().isEmpty()) {
                    ++listed;
                    QVERIFY2(shown.contains(a->shortcut().toString(QKeySequence::NativeText)),
                             qPrintable(a->text()));
                    QVERIFY2(shown.contains(QString(a->text()).remove('&')), qPrintable(a->text()));
                }
            }
        };
        for (QAction* a : w.menuBar()->actions())
            if (a->menu())
                walk(a->menu());
        QVERIFY(listed >= 15);
    }

    void expandsLevelByLevelToTheFullProblem() {
        // Three spheres: two spheres, then all three. From the root, Expand to
        // Full Problem expands, takes the cheapest minimum, expands it, and
        // stops with a full-level minimum selected.
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        w.show();
        QVERIFY(w.openScene(MEX_SOURCE_DIR "/scenes/three_spheres.yaml"));
        auto* action = w.findChild<QAction*>("expandFullAction");
        QVERIFY(action && action->isEnabled());
        action->trigger();
        QVERIFY(w.isExpandingToFull());
        QTRY_VERIFY_WITH_TIMEOUT(!w.isExpandingToFull() && !w.worker()->isBusy(), 60000);
        const int chosen = w.selectedMinimum();
        QVERIFY(chosen > 0);
        const MinimaTreeModel& m = *w.minimaModel();
        QCOMPARE(m.record(chosen).level, w.bundle()->size() - 1);
        const int parent = m.record(chosen).parent;
        QVERIFY(parent > 0);
        for (int c : m.children(0))  // the parent was the cheapest of level 1
            QVERIFY(m.record(parent).cost <= m.record(c).cost);
        QVERIFY(w.logView()->toPlainText().contains("Reached the full problem"));
        // From a full-level minimum there is nothing left to expand.
        QVERIFY(!action->isEnabled());
        QVERIFY(!w.expandToFull(chosen));
    }

    void recordsTheSelectedMinimum() {
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        w.resize(900, 700);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openScene(MEX_SOURCE_DIR "/scenes/crossing_disks.yaml"));
        auto* record = w.findChild<QAction*>("recordAction");
        QVERIFY(record);
        // A scene with nothing found yet says how to start, over the view.
        auto* hint = w.findChild<QLabel*>("firstRunHint");
        QVERIFY(hint && hint->isVisible());
        QVERIFY(hint->text().contains("Ctrl+Shift+Enter"));
        QCOMPARE(hint->parentWidget(), static_cast<QWidget*>(w.sceneView()));
        // Nothing selected: nothing to record.
        QVERIFY(!record->isEnabled());
        QString error;
        QVERIFY(!w.recordVideo(dir_.filePath("none.mp4"), 10, &error));
        QVERIFY(error.contains("select"));
        QSignalSpy finished(w.worker(), &ExplorerWorker::finished);
        QVERIFY(w.expandNode(0));
        QVERIFY(finished.wait(60000));
        QVERIFY(!hint->isVisible());  // minima found: the hint has done its work
        w.selectMinimum(w.minimaModel()->children(0).front());
        QVERIFY(record->isEnabled());
        w.playbackBar()->setPosition(0.3);
        const QString path = dir_.filePath("minimum.mp4");
        QVERIFY2(w.recordVideo(path, 10, &error), qPrintable(error));
        // Back where the user was, and every frame at the view's size.
        QCOMPARE(w.playbackBar()->position(), 0.3);
        const test::VideoFrames v = test::readVideo(path);
        QVERIFY2(v.error.isEmpty(), qPrintable(v.error));
        QVERIFY(v.frames.size() >= 10);
        const QSize view = w.sceneView()->screenshot().size();
        QCOMPARE(v.frames.front().size(), QSize(view.width() & ~1, view.height() & ~1));
        QVERIFY(v.frames.front() != v.frames.back());
        QVERIFY(w.logView()->toPlainText().contains("Recorded " + path));
        // A format it does not write: told, and no file.
        QVERIFY(!w.recordVideo(dir_.filePath("minimum.avi"), 10, &error));
        QVERIFY(error.contains(".mp4 or .gif"));
        QVERIFY(!QFile::exists(dir_.filePath("minimum.avi")));
    }

    void comparesMinimaCtrlClickedInTheTree() {
        // Crossing disks: both minima. Select one, Ctrl-click the other: it is
        // drawn beside the selected one, its row carries its colour, and the
        // Compare panel lists both costs and which robot moves differently.
        MainWindow w;
        QVERIFY(showAndExpandRoot(w, "crossing_disks.yaml", QSize(1000, 750)));
        const MinimaTreeModel& m = *w.minimaModel();
        QVERIFY(m.children(0).size() >= 2);
        const int a = m.children(0)[0], b = m.children(0)[1];
        MinimaTreeView* tree = w.minimaView();
        auto click = [&](int id, Qt::KeyboardModifiers mods) {
            const QRect r = tree->visualRect(tree->viewIndexOf(id));
            QVERIFY(r.isValid());
            QTest::mouseClick(tree->viewport(), Qt::LeftButton, mods, r.center());
        };
        click(a, Qt::NoModifier);
        QCOMPARE(w.selectedMinimum(), a);
        QCOMPARE(w.overlay().comparedCount(), 0);
        QVERIFY(!m.mark(a).isValid());
        auto* table = w.comparePanel()->table();
        QVERIFY(!table->isVisibleTo(w.comparePanel()));
        click(b, Qt::ControlModifier);
        // The last clicked is the one played; the other is compared with it.
        QCOMPARE(w.selectedMinimum(), b);
        QCOMPARE(tree->selectedIds(), (std::vector<int>{a, b}));
        QCOMPARE(w.overlay().comparedCount(), 1);
        // Its row carries its colour; the played one draws its robots in theirs.
        QCOMPARE(m.mark(a), QColor::fromRgbF(ExplorationOverlay::compareColor(0).r(),
                                             ExplorationOverlay::compareColor(0).g(),
                                             ExplorationOverlay::compareColor(0).b()));
        QVERIFY(!m.mark(b).isValid());
        QVERIFY(table->isVisibleTo(w.comparePanel()));
        QCOMPARE(table->rowCount(), 2);
        QVERIFY(table->item(0, 0)->text().startsWith(m.name(b)));
        QCOMPARE(table->item(1, 0)->text(), m.name(a));
        QCOMPARE(table->item(1, 0)->data(Qt::UserRole).value<QColor>(), m.mark(a));
        QCOMPARE(table->item(0, 1)->text(), QString::number(m.record(b).cost, 'f', 4));
        QCOMPARE(table->item(1, 1)->text(), QString::number(m.record(a).cost, 'f', 4));
        // One disk passes first in one, the other in the other: a disk's
        // motion differs, from some moment on.
        QVERIFY2(table->item(1, 3)->text().startsWith("disk"),
                 qPrintable(table->item(1, 3)->text()));
        QVERIFY(table->item(1, 4)->text().endsWith("%"));
        // The legend over the view ties the colours to the tree's names: the
        // selected one's robots, the compared one in its colour, the level in
        // the chart's colour, which the tree's level column shows too.
        ViewLegend* legend = w.legend();
        QVERIFY(legend && legend->isVisible());
        QStringList texts;
        for (const auto& e : legend->entries())
            texts << e.text;
        QVERIFY2(texts.contains(m.name(b) + ", selected: disk1, disk2"),
                 qPrintable(texts.join(" | ")));
        QVERIFY2(texts.contains(m.name(a) + ", compared"), qPrintable(texts.join(" | ")));
        const QColor levelColor = convergenceColor(m.record(b).level);
        QCOMPARE(
            m.data(m.indexOf(b, MinimaTreeModel::LevelColumn), Qt::DecorationRole).value<QColor>(),
            levelColor);
        QCOMPARE(
            convergenceColor(
                w.findChild<ConvergenceChart*>("convergenceChart")->curves().back().colorIndex),
            levelColor);
        const QImage key = legend->grab().toImage();
        QVERIFY(countAll(key, closeTo(m.mark(a), 30)) > 10);
        QVERIFY(countAll(key, closeTo(levelColor, 30)) > 10);
        const float f = SceneGraphBuilder::kRobotRibbonShade;
        QVERIFY(countAll(key, closeTo(QColor::fromRgbF(0.95 * f, 0.55 * f, 0.1 * f), 30)) > 10);
        // View > Legend hides it.
        QAction* toggle = w.findChild<QAction*>("legendAction");
        QVERIFY(toggle && toggle->isChecked());
        toggle->trigger();
        QVERIFY(!legend->isVisible());
        toggle->trigger();
        QVERIFY(legend->isVisible());
        // A plain click compares nothing again.
        click(a, Qt::NoModifier);
        QCOMPARE(w.overlay().comparedCount(), 0);
        QVERIFY(!m.mark(a).isValid() && !m.mark(b).isValid());
        QVERIFY(!table->isVisibleTo(w.comparePanel()));
    }

    // #16: nothing in the view could be picked. The disk passes below or
    // above the pillar, so the two minima's ribbons part (the Bhattacharya
    // square's base minima do not: once both are taut, disk 1's route in
    // one is disk 2's in the other): hovering the sibling's ribbon gives it a halo and names it,
    // clicking it selects it (its ribbon then takes the robots' colours),
    // Ctrl+click on the other adds that one to the comparison.
    void hoverAndClickARibbonInTheView() {
        MainWindow w;
        QVERIFY(showAndExpandRoot(w, "fidelity/pillar_beside.yaml", QSize(1600, 1000)));
        const MinimaTreeModel& m = *w.minimaModel();
        QVERIFY(m.children(0).size() >= 2);
        const int a = m.children(0)[0], b = m.children(0)[1];
        w.minimaView()->selectId(a);
        QCOMPARE(w.selectedMinimum(), a);
        SceneView* view = w.sceneView();
        // The sibling's ribbon carries its name (the tree's), the selected one none.
        struct Texts : osg::NodeVisitor {
            Texts() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
            QStringList found;
            void apply(osg::Geode& g) override {
                if (g.getName() == "ribbon tag")
                    for (unsigned i = 0; i < g.getNumDrawables(); ++i)
                        if (auto* t = dynamic_cast<osgText::Text*>(g.getDrawable(i)))
                            found << QString::fromStdString(t->getText().createUTF8EncodedString());
            }
        } tags;
        view->builder().root()->accept(tags);
        QCOMPARE(tags.found, QStringList{m.name(b)});
        // A frame drawn: the camera's matrices are set.
        const QImage before = view->screenshot();
        const mex::test::ColorClass teal = closeTo(QColor(26, 166, 153), 60);
        // A point on b's ribbon where it shows (not under a ghost), 12 px or
        // more from a's ribbon.
        QPointF onB(-1, -1);
        std::vector<QPointF> onA;
        for (int y = 0; y < view->height(); y += 4)
            for (int x = 0; x < view->width(); x += 4)
                if (w.minimumAt(QPointF(x, y)) == a)
                    onA.emplace_back(x, y);
        // Of the points where b's ribbon shows, the one half-way in distance
        // from a's: the farthest lie under b's name tag (its teal text hides
        // the halo), the nearest where both ribbons meet.
        // Only where the pointer can go: the window (1600 wide) is wider than
        // the test's screen (1280), and QTest moves the real cursor, which
        // stops at the screen's edge.
        const QRect screen = view->screen()->geometry();
        std::vector<std::pair<double, QPointF>> farFromA;
        for (int y = 20; y < view->height() - 20; y += 2)
            for (int x = 20; x < view->width() - 20; x += 2) {
                if (!screen.contains(view->mapToGlobal(QPoint(x, y))) ||
                    countNear(before, QPointF(x, y), 1, teal) == 0 ||
                    w.minimumAt(QPointF(x, y)) != b)
                    continue;
                double d = 1e9;
                for (const QPointF& q : onA)
                    d = std::min(d, (q - QPointF(x, y)).manhattanLength());
                if (d > 12)
                    farFromA.emplace_back(d, QPointF(x, y));
            }
        if (!farFromA.empty()) {
            std::sort(farFromA.begin(), farFromA.end(),
                      [](const auto& u, const auto& v) { return u.first < v.first; });
            onB = farFromA[farFromA.size() / 2].second;
        }
        QVERIFY2(onB.x() >= 0, "no part of the sibling's ribbon apart from the selected one's");
        const QColor halo = QColor::fromRgbF(ExplorationOverlay::kHighlightColor.r(),
                                             ExplorationOverlay::kHighlightColor.g(),
                                             ExplorationOverlay::kHighlightColor.b());
        QCOMPARE(countNear(before, onB, 7, closeTo(halo, 30)), 0);

        QTest::mouseMove(view, onB.toPoint());
        QTRY_COMPARE(w.hoveredMinimum(), b);
        QVERIFY2(w.statusBar()->currentMessage().startsWith(m.name(b)),
                 qPrintable(w.statusBar()->currentMessage()));
        const QImage lit = view->screenshot();
        QVERIFY2(countNear(lit, onB, 7, closeTo(halo, 30)) > 10,
                 qPrintable(QString::number(countNear(lit, onB, 7, closeTo(halo, 30)))));
        QCOMPARE(w.selectedMinimum(), a);  // hovering selects nothing

        // Away from every ribbon: no halo.
        QTest::mouseMove(view, QPoint(3, 3));
        QTRY_COMPARE(w.hoveredMinimum(), -1);
        QCOMPARE(countNear(view->screenshot(), onB, 7, closeTo(halo, 30)), 0);

        // A click selects b: the tree follows, and its ribbon is the selected one now.
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, onB.toPoint());
        QCOMPARE(w.selectedMinimum(), b);
        QCOMPARE(w.minimaView()->selectedId(), b);
        QTest::mouseMove(view, QPoint(3, 3));
        const QImage chosen = view->screenshot();
        QCOMPARE(countNear(chosen, onB, 1, teal), 0);

        // Ctrl+click on a's ribbon (now a sibling) compares it with b.
        QVERIFY(!onA.empty());
        QPointF aPoint(-1, -1);
        for (const QPointF& q : onA)
            if (w.minimumAt(q) == a && q.x() > 10 && q.y() > 10 &&
                screen.contains(view->mapToGlobal(q.toPoint()))) {
                aPoint = q;
                break;
            }
        QVERIFY(aPoint.x() >= 0);
        QTest::mouseClick(view, Qt::LeftButton, Qt::ControlModifier, aPoint.toPoint());
        QCOMPARE(w.selectedMinimum(), b);
        QCOMPARE(w.minimaView()->selectedIds(), (std::vector<int>{a, b}));
        QCOMPARE(w.overlay().comparedCount(), 1);
    }

    // #16: the README's keys had drifted from the application (Space was
    // said to refit the camera; it plays). The README's key table, between
    // its <!-- keys --> markers, must be exactly the menus' shortcuts.
    void readmeKeyTableIsTheMenusShortcuts() {
        MainWindow w;
        QStringList rows;
        std::function<void(const QMenu*, const QString&)> collect = [&](const QMenu* menu,
                                                                        const QString& path) {
            for (QAction* a : menu->actions()) {
                const QString name = QString(a->text()).remove('&');
                if (a->menu())
                    collect(a->menu(), path + " → " + name);
                else
                    for (const QKeySequence& k : a->shortcuts()) {
                        const QString row =
                            QString("| %1 | %2 → %3 |")
                                .arg(k.toString(QKeySequence::PortableText), path, name);
                        if (!rows.contains(row))  // a standard key may repeat one given
                            rows << row;
                    }
            }
        };
        for (QAction* a : w.menuBar()->actions())
            if (a->menu())
                collect(a->menu(), QString(a->text()).remove('&'));
        QFile readme(MEX_SOURCE_DIR "/README.md");
        QVERIFY(readme.open(QIODevice::ReadOnly | QIODevice::Text));
        const QString text = QString::fromUtf8(readme.readAll());
        const int begin = text.indexOf("<!-- keys -->"), end = text.indexOf("<!-- /keys -->");
        QVERIFY2(begin >= 0 && end > begin, "README.md has no <!-- keys --> table");
        QStringList table;
        for (const QString& line : text.mid(begin, end - begin).split('\n'))
            if (line.startsWith("| ") && !line.startsWith("| Key") && !line.startsWith("|--"))
                table << line.trimmed();
        if (table != rows)
            for (const QString& row : rows)
                qInfo().noquote() << row;  // what the table should read
        QCOMPARE(table, rows);
    }

    void usableAt1024By700() {
        // The smallest screen the window promises to work on: it takes the
        // size, and the tree, the 3D view and the playback bar keep room.
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        QVERIFY(w.openScene(MEX_SOURCE_DIR "/scenes/crossing_disks.yaml"));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY2(w.minimumSizeHint().height() <= 700,
                 qPrintable(QString::number(w.minimumSizeHint().height())));
        w.resize(1024, 700);
        QTRY_COMPARE(w.size(), QSize(1024, 700));
        QVERIFY(w.sceneView()->height() >= 200 && w.sceneView()->width() >= 400);
        QVERIFY(w.minimaView()->height() >= 120);
        QVERIFY(w.playbackBar()->isVisible() && w.playbackBar()->height() > 10);
    }

    void editorColumnsShowAt1600By1000() {
        // The default layout on a common screen: the bundle editor's table
        // shows all its columns (robot, geometry, links, space) unscrolled.
        test::isolateSettings(dir_, "test_main_window_fresh_layout");
        MainWindow w;
        w.setErrorDialogsEnabled(false);
        QVERIFY(w.openScene(MEX_SOURCE_DIR "/scenes/two_arm_torso.yaml"));
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.findChild<QDockWidget*>("bundleEditorDock")->raise();
        auto* table = w.bundleEditor()->findChild<QTableView*>("componentTable");
        QVERIFY(table);
        QTRY_VERIFY(table->isVisible());
        QVERIFY2(table->horizontalHeader()->length() <= table->viewport()->width(),
                 qPrintable(QString("%1 > %2")
                                .arg(table->horizontalHeader()->length())
                                .arg(table->viewport()->width())));
        // Nor is the editor itself cut by its dock's scroll area.
        auto* area =
            qobject_cast<QScrollArea*>(w.findChild<QDockWidget*>("bundleEditorDock")->widget());
        QVERIFY(area);
        QCOMPARE(area->horizontalScrollBar()->maximum(), 0);
    }

    void layoutIsPersisted() {
        {
            MainWindow w;
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            w.close();
        }
        QSettings settings;
        QVERIFY(settings.contains("mainWindow/geometry"));
        QVERIFY(settings.contains("mainWindow/state"));
        MainWindow again;
        QVERIFY(again.restoreState(settings.value("mainWindow/state").toByteArray()));
    }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
