// The editor's component table: for each robot, the spaces its geometry can
// move in, as the table's choices and as the combo box a click opens.
#include <QtTest>

#include <QSpinBox>

#include "BundleEditorTestUtil.h"
#include "TestUtil.h"

using namespace mex;
using namespace mex::test;

namespace {

/// An SE2xR2 mobile manipulator next to a disk, to check the spaces offered.
const char* kMobile = R"(
workspace: {min: [-5, -5, -1], max: [5, 5, 1]}
robots:
  - {name: disk, shape: {type: disk, radius: 0.1}, space: R2, start: [0, 1], goal: [1, 1]}
  - {name: mobile, urdf: two_continuous.urdf, space: SE2xR2, start: [-3, 0, 0, 0, 0], goal: [-3, 1, 0, 1, 1]}
)";

}  // namespace

class TestLevelTable : public QObject {
    Q_OBJECT

  private slots:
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
};

QTEST_MAIN(TestLevelTable)
#include "test_level_table.moc"
