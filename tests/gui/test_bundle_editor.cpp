// The fiber-bundle editor without a display: level edits and currentBundle(),
// exact undo and redo, the core's admissibility message gating Apply, and
// saving into the scene file with everything outside the edited sequence kept
// byte for byte. The text edits themselves: tests/core/test_scene_file_edit.cpp.
#include <QtTest>

#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QUndoStack>

#include "BundleCommands.h"
#include "BundleEditorTestUtil.h"
#include "TestUtil.h"
#include "io/SceneFileEdit.h"

using namespace mex;
using namespace mex::test;

Q_DECLARE_METATYPE(mex::BundleSpec)

class TestBundleEditor : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

    /// A copy of scenes/\p name in the temporary folder.
    QString sceneCopy(const QString& name) { return test::sceneCopy(dir_, name, name); }
    QString threeSpheresCopy() { return sceneCopy(QStringLiteral("three_spheres.yaml")); }
    /// The tee with sample budgets per level, as it shipped until 24 Dec 2026
    /// (tests/data): the per-level lists of a real scene.
    QString teeWithBudgetsCopy() {
        return test::fileCopy(
            dir_, QString::fromStdString(test::dataPath("solovey_tee_level_budgets.yaml")),
            QStringLiteral("solovey_tee.yaml"));
    }

  private slots:
    void initTestCase() {
        qRegisterMetaType<mex::BundleSpec>();
        QVERIFY(dir_.isValid());
    }

    // --- per-level lists under level edits ---

    void perLevelListsFollowLevelEdits() {
        const Scene scene = loadFile(QStringLiteral(MEX_SOURCE_DIR "/scenes/three_spheres.yaml"));
        BundleSpec b = *scene.bundle("remove-sphere3");
        QCOMPARE(b.levels.size(), std::size_t(2));
        b.expected = {2, 3};
        b.samples = {400, 900};
        BundleDocument doc;
        doc.reset({b});
        // Moving a level moves its count and its budget with it.
        doc.moveLevel(0, 1, 0);
        QCOMPARE(doc.bundle(0).expected, (std::vector<int>{3, 2}));
        QCOMPARE(doc.bundle(0).samples, (std::vector<int>{900, 400}));
        doc.moveLevel(0, 1, 0);
        // Removing one takes its count and its budget along; undo restores them.
        QUndoStack stack;
        stack.push(new RemoveLevelCommand(&doc, 0, 0));
        QCOMPARE(doc.bundle(0).levels.size(), std::size_t(1));
        QCOMPARE(doc.bundle(0).expected, std::vector<int>{3});
        QCOMPARE(doc.bundle(0).samples, std::vector<int>{900});
        stack.undo();
        QCOMPARE(doc.bundle(0).levels.size(), std::size_t(2));
        QCOMPARE(doc.bundle(0).samples, (std::vector<int>{400, 900}));
        QCOMPARE(doc.bundle(0).expected, (std::vector<int>{2, 3}));
        // An inserted level has neither, and the loader wants one per level: both go.
        stack.push(new AddLevelCommand(&doc, 0, 0, b.levels[0]));
        QVERIFY(doc.bundle(0).expected.empty() && doc.bundle(0).samples.empty());
        stack.undo();
        QCOMPARE(doc.bundle(0).expected, (std::vector<int>{2, 3}));
    }

    // --- the editor ---

    void showsTheScenesSequences() {
        const QString path = threeSpheresCopy();
        QVERIFY(!path.isEmpty());
        const Scene scene = loadFile(path);
        FiberBundleEditor e;
        Ui ui(e);
        QVERIFY(ui.complete());
        QVERIFY(!e.isAdmissible());
        e.setScene(scene, path);
        QCOMPARE(ui.bundles->count(), 1);
        QCOMPARE(ui.bundles->currentText(), QString("remove-sphere3"));
        QVERIFY(sameBundle(e.currentBundle(), scene.bundles[0]));
        QCOMPARE(ui.levels->count(), 2);
        QVERIFY(e.isAdmissible());
        QCOMPARE(e.admissibilityMessage(), QString("admissible"));
        QCOMPARE(ui.admissibility->text(), QString("admissible"));
        QVERIFY(ui.apply->isEnabled());
        // The full level is read-only.
        ui.levels->setCurrentRow(1);
        QVERIFY(!ui.remove->isEnabled() && !ui.up->isEnabled() && !ui.down->isEnabled());
        QVERIFY(!ui.enabled(0, PresentColumn));
        QVERIFY(!ui.enabled(0, SpaceColumn));
        QTest::ignoreMessage(QtWarningMsg, "edit: editing failed");
        QVERIFY(!ui.editor<QComboBox>(0, SpaceColumn));  // the view opens no editor
        ui.levels->setCurrentRow(0);
        QVERIFY(ui.enabled(0, PresentColumn));
        QVERIFY(ui.present(1));
        QVERIFY(!ui.present(2));
    }

    void addRemoveReorderLevelsWithUndo() {
        const QString path = threeSpheresCopy();
        const Scene scene = loadFile(path);
        FiberBundleEditor e;
        Ui ui(e);
        e.setScene(scene, path);
        QSignalSpy changed(&e, &FiberBundleEditor::changed);
        std::vector<BundleSpec> history{e.currentBundle()};
        using Levels = std::vector<std::vector<int>>;
        QCOMPARE(robotsPerLevel(e.currentBundle()), (Levels{{0, 1}, {0, 1, 2}}));

        // Add: a copy of the selected level, inserted before it.
        ui.levels->setCurrentRow(0);
        ui.click(ui.add);
        QCOMPARE(robotsPerLevel(e.currentBundle()), (Levels{{0, 1}, {0, 1}, {0, 1, 2}}));
        QCOMPARE(ui.levels->currentRow(), 0);
        // A copy simplifies nothing: not admissible until it is changed.
        QVERIFY(!e.isAdmissible());
        QVERIFY2(e.admissibilityMessage().contains("level 2 is the same as level 1"),
                 qPrintable(e.admissibilityMessage()));
        QVERIFY(!changed.isEmpty());
        history.push_back(e.currentBundle());

        // Take sphere2 off the new base level.
        QVERIFY(ui.setPresent(1, false));
        QCOMPARE(robotsPerLevel(e.currentBundle()), (Levels{{0}, {0, 1}, {0, 1, 2}}));
        QVERIFY(e.isAdmissible());
        history.push_back(e.currentBundle());

        // Down: the base level moves to second place, which is not admissible.
        QVERIFY(ui.down->isEnabled());
        QVERIFY(!ui.up->isEnabled());
        ui.click(ui.down);
        QCOMPARE(robotsPerLevel(e.currentBundle()), (Levels{{0, 1}, {0}, {0, 1, 2}}));
        QCOMPARE(ui.levels->currentRow(), 1);
        QVERIFY(!ui.down->isEnabled());  // the full level stays last
        QVERIFY(!e.isAdmissible());
        QVERIFY2(
            e.admissibilityMessage().contains(
                "robot 'sphere2' is on level 1 but not on level 2; a robot, once added, stays"),
            qPrintable(e.admissibilityMessage()));
        history.push_back(e.currentBundle());

        // Up again, then remove the selected level.
        ui.click(ui.up);
        QCOMPARE(robotsPerLevel(e.currentBundle()), (Levels{{0}, {0, 1}, {0, 1, 2}}));
        history.push_back(e.currentBundle());
        ui.levels->setCurrentRow(1);
        ui.click(ui.remove);
        QCOMPARE(robotsPerLevel(e.currentBundle()), (Levels{{0}, {0, 1, 2}}));
        QVERIFY(e.isAdmissible());
        history.push_back(e.currentBundle());
        QCOMPARE(e.undoStack()->count(), 5);

        // Undo restores each previous sequence exactly; redo replays them.
        for (int i = static_cast<int>(history.size()) - 2; i >= 0; --i) {
            e.undoStack()->undo();
            QVERIFY2(sameBundle(e.currentBundle(), history[i]), qPrintable(QString::number(i)));
        }
        QVERIFY(!e.undoStack()->canUndo());
        for (std::size_t i = 1; i < history.size(); ++i) {
            e.undoStack()->redo();
            QVERIFY2(sameBundle(e.currentBundle(), history[i]), qPrintable(QString::number(i)));
        }
        QVERIFY(!e.undoStack()->canRedo());
    }

    void shortcutsUndoAndRedo() {
        const QString path = threeSpheresCopy();
        FiberBundleEditor e;
        Ui ui(e);
        e.setScene(loadFile(path), path);
        e.show();
        e.activateWindow();
        if (!QTest::qWaitForWindowActive(&e))
            QSKIP("no active window on this platform");
        const BundleSpec before = e.currentBundle();
        ui.levels->setCurrentRow(0);
        ui.click(ui.add);
        const BundleSpec after = e.currentBundle();
        QCOMPARE(after.levels.size(), std::size_t(3));
        ui.levels->setFocus();
        QTest::keyClick(ui.levels, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(sameBundle(e.currentBundle(), before));
        QTest::keyClick(ui.levels, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY(sameBundle(e.currentBundle(), after));
    }

    void sphereTooLargeDisablesApply() {
        const QString path = threeSpheresCopy();
        const Scene scene = loadFile(path);
        FiberBundleEditor e;
        Ui ui(e);
        e.setScene(scene, path);
        e.show();
        QSignalSpy apply(&e, &FiberBundleEditor::applyRequested);
        ui.levels->setCurrentRow(0);
        QVERIFY(!ui.enabled(0, RadiusColumn));
        QTest::ignoreMessage(QtWarningMsg, "edit: editing failed");
        QVERIFY(!ui.editor<QDoubleSpinBox>(0, RadiusColumn));
        ui.editor<QComboBox>(0, GeometryColumn)
            ->setCurrentIndex(static_cast<int>(GeometrySpec::Kind::Sphere));
        QVERIFY(ui.enabled(0, RadiusColumn));
        QCOMPARE(e.currentBundle().levels[0].components[0].geometry.kind,
                 GeometrySpec::Kind::Sphere);
        QCOMPARE(e.currentBundle().levels[0].components[0].space.kind, SpaceKind::Line);
        QVERIFY(e.isAdmissible());  // radius 0: the largest that fits

        // Larger than the robot (radius 0.15): the core's message, Apply disabled.
        ui.editor<QDoubleSpinBox>(0, RadiusColumn)->setValue(0.5);
        QCOMPARE(e.currentBundle().levels[0].components[0].geometry.radius, 0.5);
        QVERIFY(!e.isAdmissible());
        QVERIFY2(e.admissibilityMessage().startsWith(
                     "bundle 'remove-sphere3', level 1, robot 'sphere1': sphere of radius"),
                 qPrintable(e.admissibilityMessage()));
        QCOMPARE(ui.admissibility->text(), e.admissibilityMessage());
        QVERIFY(ui.admissibility->styleSheet().contains("#cf222e"));
        QVERIFY(!ui.apply->isEnabled());
        ui.click(ui.apply);
        QCOMPARE(apply.count(), 0);

        // A fitting radius: admissible again, Apply hands the edited sequence on.
        ui.editor<QDoubleSpinBox>(0, RadiusColumn)->setValue(0.1);
        QVERIFY(e.isAdmissible());
        QVERIFY(ui.admissibility->styleSheet().contains("#1a7f37"));
        QVERIFY(ui.apply->isEnabled());
        ui.click(ui.apply);
        QCOMPARE(apply.count(), 1);
        const BundleSpec sent = qvariant_cast<BundleSpec>(apply.at(0).at(0));
        QVERIFY(sameBundle(sent, e.currentBundle()));
        QCOMPARE(sent.levels[0].components[0].geometry.radius, 0.1);
        QVERIFY(sameComponent(sent.levels.back().components[0],
                              scene.fullBundle().levels[0].components[0]));

        // Both radius steps merged into one command; undo goes back to geometry "sphere".
        QCOMPARE(e.undoStack()->count(), 2);
        e.undoStack()->undo();
        QCOMPARE(e.currentBundle().levels[0].components[0].geometry.radius, 0.0);
        e.undoStack()->undo();
        QVERIFY(sameBundle(e.currentBundle(), scene.bundles[0]));
    }

    void newAndRenamedSequences() {
        const QString path = threeSpheresCopy();
        const Scene scene = loadFile(path);
        FiberBundleEditor e;
        Ui ui(e);
        e.setScene(scene, path);
        ui.click(ui.newBundle);
        QCOMPARE(ui.bundles->count(), 2);
        QCOMPARE(e.currentBundle().name, std::string("sequence-1"));
        QCOMPARE(e.currentBundle().levels.size(), std::size_t(1));
        ui.name->setText("only-1");
        emit ui.name->editingFinished();
        QCOMPARE(e.currentBundle().name, std::string("only-1"));
        QCOMPARE(ui.bundles->itemText(1), QString("only-1"));
        // A name in use is refused.
        ui.name->setText("remove-sphere3");
        emit ui.name->editingFinished();
        QCOMPARE(e.currentBundle().name, std::string("only-1"));
        QCOMPARE(ui.name->text(), QString("only-1"));
        // Switching sequences changes currentBundle(); undo switches back to the edited one.
        ui.bundles->setCurrentIndex(0);
        QCOMPARE(e.currentBundle().name, std::string("remove-sphere3"));
        e.undoStack()->undo();
        QCOMPARE(e.currentBundle().name, std::string("sequence-1"));
        e.undoStack()->undo();
        QCOMPARE(ui.bundles->count(), 1);
        QCOMPARE(e.currentBundle().name, std::string("remove-sphere3"));
    }

    void savesKeepingTheRestOfTheFile() {
        const QString path = threeSpheresCopy();
        const std::string before = readText(path);
        const Scene scene = loadFile(path);
        FiberBundleEditor e;
        Ui ui(e);
        e.setScene(scene, path);
        QSignalSpy saved(&e, &FiberBundleEditor::saved);

        // A three-level sequence: sphere1 alone (as a small sphere), then 1 and 2.
        ui.levels->setCurrentRow(0);
        ui.click(ui.add);
        QVERIFY(ui.setPresent(1, false));
        ui.editor<QComboBox>(0, GeometryColumn)->setCurrentIndex(1);
        ui.editor<QDoubleSpinBox>(0, RadiusColumn)->setValue(0.125);
        QVERIFY2(e.isAdmissible(), qPrintable(e.admissibilityMessage()));
        const BundleSpec edited = e.currentBundle();
        QVERIFY(!e.undoStack()->isClean());

        ui.click(ui.save);
        QCOMPARE(saved.count(), 1);
        QCOMPARE(saved.at(0).at(0).toString(), path);
        QVERIFY(e.undoStack()->isClean());
        const std::string after = readText(path);
        QVERIFY(after != before);
        const TextSection sb = findBundlesSection(before), sa = findBundlesSection(after);
        QVERIFY(sb.found() && sa.found());
        QCOMPARE(after.substr(0, sa.begin), before.substr(0, sb.begin));
        QCOMPARE(after.substr(sa.end), before.substr(sb.end));
        QVERIFY(after.rfind("# Three spheres on line segments (paper Fig. 3).", 0) == 0);
        QVERIFY(after.find("      - [{robot: sphere1, geometry: {sphere: 0.125}, space: R1-line}]\n"
                           "      - [sphere1, sphere2]\n") != std::string::npos);

        const Scene back = loadFile(path);
        QCOMPARE(back.bundles.size(), std::size_t(1));
        QVERIFY(sameBundle(back.bundles[0], edited));
        QCOMPARE(back.robots.size(), scene.robots.size());
        QCOMPARE(back.params.budgetSamples, scene.params.budgetSamples);
    }

    void soloveyTeeSavesOnlyTheEditedSequence() {
        // As a user reported it: on a copy of the tee, sequence '321', remove level 2, Save.
        const QString path = teeWithBudgetsCopy();
        const std::string before = readText(path);
        const Scene scene = loadFile(path);
        FiberBundleEditor e;
        Ui ui(e);
        e.setScene(scene, path);
        ui.bundles->setCurrentIndex(ui.bundles->findText("321"));
        QCOMPARE(e.currentBundle().name, std::string("321"));
        ui.levels->setCurrentRow(1);
        ui.click(ui.remove);
        QCOMPARE(robotsPerLevel(e.currentBundle()),
                 (std::vector<std::vector<int>>{{0}, {0, 1, 2}}));
        QCOMPARE(e.currentBundle().expected, (std::vector<int>{1, 2}));
        QCOMPARE(e.currentBundle().samples, (std::vector<int>{5000, 40000}));
        ui.click(ui.save);
        const std::string after = readText(path);

        // Outside '321' the file is as it was, '123' with its comment; '321'
        // lost the level's line and its entries, not its comment.
        const std::size_t begin = before.find("  - name: '321'\n"), end = before.find("explorer:");
        QVERIFY(begin != std::string::npos && end != std::string::npos);
        QCOMPARE(after.substr(0, begin), before.substr(0, begin));
        QVERIFY(after.find("    expected: [1, 1, 1]   # paper: one minimum per level\n") < begin);
        QCOMPARE(after.substr(begin),
                 "  - name: '321'\n    levels:\n      - [disk1]\n"
                 "    expected: [1, 2]   # paper: two on the full problem\n"
                 "    samples: [5000, 40000]\n" +
                     before.substr(end));
        const Scene back = loadFile(path);
        QVERIFY(sameBundle(*back.bundle("321"), e.currentBundle()));
        QVERIFY(sameBundle(*back.bundle("123"), *scene.bundle("123")));

        // Undo and save again: the file is the original, byte for byte.
        e.undoStack()->undo();
        ui.click(ui.save);
        QCOMPARE(readText(path), before);
    }

    // #16: a sequence could not be deleted. Delete takes the shown one out
    // (undoable); Save removes its entry and nothing else; undo and save
    // bring it back.
    void deletesASequenceAndItsEntry() {
        const QString path = teeWithBudgetsCopy();
        const std::string before = readText(path);
        const Scene scene = loadFile(path);
        FiberBundleEditor e;
        Ui ui(e);
        e.setScene(scene, path);
        auto* remove = e.findChild<QPushButton*>("deleteBundleButton");
        QVERIFY(remove);
        QVERIFY(remove->isEnabled());
        QCOMPARE(e.currentBundle().name, std::string("123"));
        ui.click(remove);
        QCOMPARE(ui.bundles->count(), 1);
        QCOMPARE(e.currentBundle().name, std::string("321"));
        QVERIFY(!remove->isEnabled());  // the last one stays
        ui.click(ui.save);
        const std::string after = readText(path);
        const std::size_t head = before.find("bundles:\n"), tail = before.find("  - name: '321'");
        QVERIFY(head != std::string::npos && tail != std::string::npos);
        QCOMPARE(after, before.substr(0, head + 9) + before.substr(tail));
        const Scene back = loadFile(path);
        QCOMPARE(back.bundles.size(), size_t(1));
        QVERIFY(sameBundle(back.bundles[0], *scene.bundle("321")));

        // Undone and saved, it is back (at the end of the list: the file's
        // entry was gone), with its levels and per-level lists.
        e.undoStack()->undo();
        QCOMPARE(ui.bundles->count(), 2);
        QCOMPARE(e.currentBundle().name, std::string("123"));
        ui.click(ui.save);
        const Scene again = loadFile(path);
        QCOMPARE(again.bundles.size(), size_t(2));
        QVERIFY(sameBundle(*again.bundle("123"), *scene.bundle("123")));
        QVERIFY(sameBundle(*again.bundle("321"), *scene.bundle("321")));
        QCOMPARE(again.bundle("123")->expected, (std::vector<int>{1, 1, 1}));

        // Deleting one saved in this session, then saving, removes that entry.
        ui.click(remove);
        ui.click(ui.save);
        QCOMPARE(loadFile(path).bundles.size(), size_t(1));
        QCOMPARE(readText(path), after);
    }

    // #16: choosing another sequence changed nothing until Apply, and nothing
    // said so. The explored sequence is marked in the list, and a line says
    // when the one shown is another or has edits the tree does not use.
    void marksWhenTheShownSequenceIsNotTheExploredOne() {
        const QString path = sceneCopy(QStringLiteral("solovey_tee.yaml"));
        const Scene scene = loadFile(path);
        FiberBundleEditor e;
        Ui ui(e);
        e.setScene(scene, path);
        auto* line = e.findChild<QLabel*>("exploredLabel");
        QVERIFY(line);
        e.show();
        QVERIFY(e.showsExplored());  // nothing explored yet: nothing to say
        QVERIFY(line->isHidden());
        e.setExplored(*scene.bundle("123"));
        QVERIFY(e.showsExplored());
        QVERIFY(line->isHidden());
        QCOMPARE(ui.bundles->itemText(0), QString("123 (explored)"));
        QCOMPARE(ui.bundles->itemText(1), QString("321"));

        ui.bundles->setCurrentIndex(1);
        QVERIFY(!e.showsExplored());
        QVERIFY(line->isVisible());
        QVERIFY2(line->text().contains("'123'") && line->text().contains("Apply explores '321'"),
                 qPrintable(line->text()));

        ui.bundles->setCurrentIndex(0);
        QVERIFY(line->isHidden());
        ui.levels->setCurrentRow(0);
        ui.click(ui.remove);
        QVERIFY(!e.showsExplored());
        QVERIFY2(line->text().contains("without these edits"), qPrintable(line->text()));
        e.undoStack()->undo();
        QVERIFY(e.showsExplored());
        QVERIFY(line->isHidden());
    }

    void refusesToSaveWhatWouldNotLoad() {
        const QString path = threeSpheresCopy();
        const std::string before = readText(path);
        FiberBundleEditor e;
        Ui ui(e);
        e.setScene(loadFile(path), path);
        QSignalSpy saved(&e, &FiberBundleEditor::saved);
        ui.levels->setCurrentRow(0);
        ui.editor<QComboBox>(0, GeometryColumn)->setCurrentIndex(1);
        ui.editor<QDoubleSpinBox>(0, RadiusColumn)->setValue(0.5);
        QVERIFY(!e.isAdmissible());
        ui.click(ui.save);
        QCOMPARE(saved.count(), 0);
        QCOMPARE(readText(path), before);
        auto* status = e.findChild<QLabel*>("statusLabel");
        QVERIFY(status && status->text().contains("not admissible"));
    }

    void savesIntoAFileWithoutBundles() {
        const QString path = dir_.filePath("plain.yaml");
        const std::string text = std::string("name: plain  # no bundles\n") + kRobots +
                                 "explorer: {minima: 2}\n# the end\n";
        QVERIFY(writeText(path, text));
        FiberBundleEditor e;
        Ui ui(e);
        e.setScene(loadFile(path), path);
        QCOMPARE(e.currentBundle().name, std::string("full"));
        ui.levels->setCurrentRow(0);
        ui.click(ui.add);
        QVERIFY(ui.setPresent(1, false));
        QVERIFY(e.isAdmissible());
        ui.click(ui.save);
        const std::string after = readText(path);
        QCOMPARE(after.substr(0, text.size()), text);
        QVERIFY(after.substr(text.size()).rfind("bundles:\n", 0) == 0);
        const Scene back = loadFile(path);
        QVERIFY(sameBundle(back.bundles[0], e.currentBundle()));
    }
};

QTEST_MAIN(TestBundleEditor)
#include "test_bundle_editor.moc"
