// The fiber-bundle editor without a display: level edits and currentBundle(),
// exact undo and redo, the core's admissibility message gating Apply, and
// saving into the scene file with everything outside `bundles:` kept byte for
// byte. Also replaceBundles() on its own.
#include <QtTest>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QTemporaryDir>
#include <QUndoStack>

#include "BundleCommands.h"
#include "ChoiceDelegate.h"
#include "FiberBundleEditor.h"
#include "TestUtil.h"
#include "io/SceneFileEdit.h"
#include "scene/SceneLoader.h"

using namespace mex;

Q_DECLARE_METATYPE(mex::BundleSpec)

namespace {

enum Column { PresentColumn = 1, GeometryColumn, RadiusColumn, LinksColumn, SpaceColumn };

bool sameBundle(const BundleSpec& a, const BundleSpec& b) {
    if (a.name != b.name || a.levels.size() != b.levels.size() || a.expected != b.expected ||
        a.samples != b.samples)
        return false;
    for (std::size_t k = 0; k < a.levels.size(); ++k) {
        const auto& ca = a.levels[k].components;
        const auto& cb = b.levels[k].components;
        if (ca.size() != cb.size())
            return false;
        for (std::size_t i = 0; i < ca.size(); ++i)
            if (!sameComponent(ca[i], cb[i]))
                return false;
    }
    return true;
}

/// Robot indices present on each level of \p b.
std::vector<std::vector<int>> robotsPerLevel(const BundleSpec& b) {
    std::vector<std::vector<int>> out;
    for (const LevelSpec& l : b.levels) {
        out.emplace_back();
        for (const ComponentSpec& c : l.components)
            out.back().push_back(c.robot);
    }
    return out;
}

LevelSpec levelOf(std::vector<ComponentSpec> components) {
    LevelSpec l;
    l.components = std::move(components);
    return l;
}

std::string readText(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    const QByteArray bytes = f.readAll();
    return std::string(bytes.constData(), static_cast<std::size_t>(bytes.size()));
}

bool writeText(const QString& path, const std::string& text) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return false;
    return f.write(text.data(), static_cast<qint64>(text.size())) ==
           static_cast<qint64>(text.size());
}

const char* kRobots = R"(robots:
  - {name: a, shape: {type: disk, radius: 0.1}, space: R2, start: [0, 0], goal: [1, 0]}
  - {name: b, shape: {type: disk, radius: 0.1}, space: R2, start: [0, 1], goal: [1, 1]}
)";

/// A scene with comments everywhere, its bundles section in the middle.
const char* kCommented = R"(# A scene with comments everywhere.
name: commented
workspace: {min: [-2, -2, -1], max: [2, 2, 1]}
# the robots
robots:
  - {name: a, shape: {type: disk, radius: 0.1}, space: R2, start: [0, 0], goal: [1, 0]}
  - {name: b, shape: {type: disk, radius: 0.1}, space: R2, start: [0, 1], goal: [1, 1]}
bundles:   # the sequences
  # the first one
  - name: one
# a column-0 comment inside the list
    levels:
      - [a]   # just a

  - name: two
    levels: [[b]]

# explorer settings follow
explorer: {minima: 3}
# trailing comment
)";

/// An SE2xR2 mobile manipulator next to a disk, to check the spaces offered.
const char* kMobile = R"(
workspace: {min: [-5, -5, -1], max: [5, 5, 1]}
robots:
  - {name: disk, shape: {type: disk, radius: 0.1}, space: R2, start: [0, 1], goal: [1, 1]}
  - {name: mobile, urdf: two_continuous.urdf, space: SE2xR2, start: [-3, 0, 0, 0, 0], goal: [-3, 1, 0, 1, 1]}
)";

struct Ui {
    QComboBox* bundles;
    QLineEdit* name;
    QPushButton* newBundle;
    QListWidget* levels;
    QPushButton *add, *remove, *up, *down, *apply, *save;
    QTableView* table;
    QLabel* admissibility;

    explicit Ui(FiberBundleEditor& e)
        : bundles(e.findChild<QComboBox*>("bundleCombo")),
          name(e.findChild<QLineEdit*>("nameEdit")),
          newBundle(e.findChild<QPushButton*>("newBundleButton")),
          levels(e.findChild<QListWidget*>("levelList")),
          add(e.findChild<QPushButton*>("addLevelButton")),
          remove(e.findChild<QPushButton*>("removeLevelButton")),
          up(e.findChild<QPushButton*>("upButton")),
          down(e.findChild<QPushButton*>("downButton")),
          apply(e.findChild<QPushButton*>("applyButton")),
          save(e.findChild<QPushButton*>("saveButton")),
          table(e.findChild<QTableView*>("componentTable")),
          admissibility(e.findChild<QLabel*>("admissibilityLabel")) {}

    bool complete() const {
        return bundles && name && newBundle && levels && add && remove && up && down && apply &&
               save && table && admissibility;
    }
    QModelIndex cell(int robot, int column) const { return table->model()->index(robot, column); }
    bool enabled(int robot, int column) const {
        return table->model()->flags(cell(robot, column)) & Qt::ItemIsEnabled;
    }
    bool present(int robot) const {
        return cell(robot, PresentColumn).data(Qt::CheckStateRole).toInt() == Qt::Checked;
    }
    /// Ticks or clears robot \p robot's Present box, as a click on it does.
    bool setPresent(int robot, bool on) const {
        return table->model()->setData(cell(robot, PresentColumn), on ? Qt::Checked : Qt::Unchecked,
                                       Qt::CheckStateRole);
    }
    /// The texts a cell's combo box offers.
    QStringList choices(int robot, int column) const {
        return cell(robot, column).data(ChoiceDelegate::ChoicesRole).toStringList();
    }
    /// The delegate's editor of a cell, opened as a click on the cell opens it
    /// (closing, and so committing, the one open before); null if the cell
    /// cannot be edited.
    template <typename W>
    W* editor(int robot, int column) const {
        const QModelIndex index = cell(robot, column);
        table->setCurrentIndex(index);
        if (!table->indexWidget(index))
            table->edit(index);
        return qobject_cast<W*>(table->indexWidget(index));
    }
    void click(QPushButton* b) const { QTest::mouseClick(b, Qt::LeftButton); }
};

Scene loadFile(const QString& path) {
    Diagnostics d;
    return loadScene(path.toStdString(), d);
}

}  // namespace

class TestBundleEditor : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

    /// A copy of scenes/three_spheres.yaml in the temporary folder.
    QString threeSpheresCopy() {
        const QString path = dir_.filePath("three_spheres.yaml");
        QFile::remove(path);
        if (!QFile::copy(QStringLiteral(MEX_SOURCE_DIR "/scenes/three_spheres.yaml"), path))
            return {};
        return path;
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
        // Removing one drops both lists (they no longer fit); undo restores them.
        QUndoStack stack;
        stack.push(new RemoveLevelCommand(&doc, 0, 0));
        QCOMPARE(doc.bundle(0).levels.size(), std::size_t(1));
        QVERIFY(doc.bundle(0).expected.empty() && doc.bundle(0).samples.empty());
        stack.undo();
        QCOMPARE(doc.bundle(0).levels.size(), std::size_t(2));
        QCOMPARE(doc.bundle(0).samples, (std::vector<int>{400, 900}));
        QCOMPARE(doc.bundle(0).expected, (std::vector<int>{2, 3}));
    }

    // --- replaceBundles ---

    void replaceAppendsWhenAbsent() {
        const std::string text = std::string("# no bundles here\nname: plain\n") + kRobots +
                                 "explorer: {minima: 2}  # keep me\n";
        const Scene scene = test::sceneFromText(text);
        QVERIFY(!findBundlesSection(text).found());
        BundleSpec b = scene.fullBundle();
        b.name = "only-a";
        b.levels.insert(b.levels.begin(), levelOf({scene.fullBundle().levels[0].components[0]}));
        std::string error;
        const std::string out = replaceBundles(text, {b}, scene, &error);
        QVERIFY2(!out.empty(), error.c_str());
        QCOMPARE(out.substr(0, text.size()), text);
        QCOMPARE(out.substr(text.size()), bundlesToYaml({b}, scene, &error));
        const Scene back = test::sceneFromText(out);
        QCOMPARE(back.bundles.size(), std::size_t(1));
        QVERIFY(sameBundle(back.bundles[0], b));
        // A file without a final line break gets one before the section.
        std::string unterminated = text;
        unterminated.pop_back();
        const std::string out2 = replaceBundles(unterminated, {b}, scene, &error);
        QCOMPARE(out2, out);
        // Nothing to write and nothing there: the text is unchanged.
        QCOMPARE(replaceBundles(text, {}, scene, &error), text);
    }

    void replaceInTheMiddleWithComments() {
        const std::string text = kCommented;
        const Scene scene = test::sceneFromText(text);
        QCOMPARE(scene.bundles.size(), std::size_t(2));
        const TextSection s = findBundlesSection(text);
        QVERIFY(s.found());
        QCOMPARE(s.begin, text.find("bundles:"));
        QCOMPARE(s.end, text.find("\n\n# explorer settings follow") + 1);
        const std::string head = text.substr(0, s.begin);
        const std::string tail = text.substr(s.end);
        QVERIFY(head.find("# the robots\n") != std::string::npos);
        QCOMPARE(tail, std::string("\n# explorer settings follow\nexplorer: {minima: 3}\n"
                                   "# trailing comment\n"));

        // Rewrite: drop "one", add a two-level one with a sphere proxy and expected counts.
        BundleSpec proxy;
        proxy.name = "a proxy";
        ComponentSpec pa = scene.fullBundle().levels[0].components[0];
        pa.geometry.kind = GeometrySpec::Kind::Sphere;
        pa.geometry.radius = 0.04;
        proxy.levels = {levelOf({pa}), scene.fullBundle().levels[0]};
        proxy.expected = {1, 2};
        proxy.samples = {300, 600};
        std::string error;
        const std::string out = replaceBundles(text, {scene.bundles[1], proxy}, scene, &error);
        QVERIFY2(!out.empty(), error.c_str());
        QCOMPARE(out, head + bundlesToYaml({scene.bundles[1], proxy}, scene, &error) + tail);
        QVERIFY(out.find("# the first one") == std::string::npos);  // inside: replaced
        QVERIFY(out.find("expected: [1, 2]") != std::string::npos);
        QVERIFY(out.find("samples: [300, 600]") != std::string::npos);
        QVERIFY(out.find("name: 'a proxy'") != std::string::npos);
        const Scene back = test::sceneFromText(out);
        QCOMPARE(back.bundles.size(), std::size_t(2));
        QVERIFY(sameBundle(back.bundles[0], scene.bundles[1]));
        QVERIFY(sameBundle(back.bundles[1], proxy));

        // Writing the loaded bundles back round-trips them.
        const std::string same = replaceBundles(text, scene.bundles, scene, &error);
        const Scene again = test::sceneFromText(same);
        for (int i = 0; i < 2; ++i)
            QVERIFY(sameBundle(again.bundles[i], scene.bundles[i]));
    }

    void replaceRejectsWhatWouldNotLoad() {
        const std::string text = kCommented;
        const Scene scene = test::sceneFromText(text);
        std::string error;
        BundleSpec b = scene.bundles[0];
        b.expected = {1, 2, 3};
        QVERIFY(replaceBundles(text, {b}, scene, &error).empty());
        QVERIFY2(error.find("'expected' has 3 counts for 2 levels") != std::string::npos,
                 error.c_str());
        b.expected.clear();
        b.samples = {100};
        QVERIFY(replaceBundles(text, {b}, scene, &error).empty());
        QVERIFY2(error.find("'samples' has 1 budgets for 2 levels") != std::string::npos,
                 error.c_str());
        QVERIFY(replaceBundles(text, {scene.bundles[0], scene.bundles[0]}, scene, &error).empty());
        QVERIFY(error.find("duplicate") != std::string::npos);
        b = scene.bundles[0];
        b.levels.insert(b.levels.begin(), LevelSpec{});
        QVERIFY(replaceBundles(text, {b}, scene, &error).empty());
        QVERIFY(error.find("level 1 has no robots") != std::string::npos);
        // An empty list of bundles leaves an empty section, which loads (as "full").
        const std::string none = replaceBundles(text, {}, scene, &error);
        QVERIFY(none.find("bundles: []\n\n# explorer") != std::string::npos);
        QCOMPARE(test::sceneFromText(none).bundles.size(), std::size_t(1));
    }

    void replaceKeepsCrLf() {
        std::string text = kCommented;
        std::string crlf;
        for (char c : text)
            crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
        const Scene scene = test::sceneFromText(text);
        std::string error;
        const std::string out = replaceBundles(crlf, {scene.bundles[1]}, scene, &error);
        QVERIFY2(!out.empty(), error.c_str());
        for (std::size_t i = 0; i < out.size(); ++i)
            if (out[i] == '\n')
                QVERIFY(i > 0 && out[i - 1] == '\r');
        QVERIFY(out.find("# explorer settings follow\r\nexplorer:") != std::string::npos);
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
        QVERIFY(e.isAdmissible());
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

    void offersOnlyProjectionsOfTheRobotsSpace() {
        const Scene scene = test::sceneFromText(kMobile);
        FiberBundleEditor e;
        Ui ui(e);
        e.setScene(scene, QString());
        QCOMPARE(e.currentBundle().levels.size(), std::size_t(1));  // only "full"
        QVERIFY(!ui.save->isEnabled());                             // no file to save into
        QCOMPARE(ui.choices(1, SpaceColumn), (QStringList{"SE2xR2", "SE2xR1", "SE2", "R2"}));
        QCOMPARE(ui.choices(0, SpaceColumn), QStringList{"R2"});

        // First links: the space follows the geometry's joints.
        ui.levels->setCurrentRow(0);
        ui.click(ui.add);
        // The space editor offers exactly those choices.
        QStringList offered;
        auto* space = ui.editor<QComboBox>(1, SpaceColumn);
        QVERIFY(space);
        for (int i = 0; i < space->count(); ++i)
            offered << space->itemText(i);
        QCOMPARE(offered, ui.choices(1, SpaceColumn));
        ui.editor<QComboBox>(1, GeometryColumn)->setCurrentIndex(2);
        ComponentSpec m = e.currentBundle().levels[0].components[1];
        QCOMPARE(m.geometry.kind, GeometrySpec::Kind::Links);
        QCOMPARE(m.geometry.links, 0);
        QCOMPARE(m.space.name(), std::string("SE2"));
        ui.editor<QSpinBox>(1, LinksColumn)->setValue(1);
        m = e.currentBundle().levels[0].components[1];
        QCOMPARE(m.space.name(), std::string("SE2xR1"));
        QVERIFY2(e.isAdmissible(), qPrintable(e.admissibilityMessage()));
        // Picking a space the geometry does not fit: the core says why.
        ui.editor<QComboBox>(1, SpaceColumn)->setCurrentText("SE2xR2");
        QVERIFY(!e.isAdmissible());
        QVERIFY2(e.admissibilityMessage().contains("has 2 joints but the geometry moves 1"),
                 qPrintable(e.admissibilityMessage()));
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
