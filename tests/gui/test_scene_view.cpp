// SceneView renders what the builder makes where the camera says it is:
// pixels of the grabbed framebuffer are checked at the screen positions of
// world points, projected with the OSG camera's own matrices.
#include <QtTest>

#include <QOpenGLContext>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/NodeVisitor>
#include <osg/Viewport>

#include "ExplorationOverlay.h"
#include "PixelProbe.h"
#include "SceneView.h"
#include "scene/SceneLoader.h"

using namespace mex;
using namespace mex::test;

namespace {

/// Framebuffer position of world point \p p, from the camera of the last frame.
QPointF project(const SceneView& view, const osg::Vec3d& p) {
    osg::Camera* cam = view.camera();
    const osg::Matrixd vpw = cam->getViewMatrix() * cam->getProjectionMatrix() *
                             cam->getViewport()->computeWindowMatrix();
    const osg::Vec3d w = p * vpw;
    return QPointF(w.x(), cam->getViewport()->height() - w.y());
}

QString describe(const QImage& img, QPointF p) {
    const QRgb c = img.pixel(p.toPoint());
    return QStringLiteral("at (%1, %2) rgb(%3, %4, %5)")
        .arg(p.x(), 0, 'f', 1)
        .arg(p.y(), 0, 'f', 1)
        .arg(qRed(c))
        .arg(qGreen(c))
        .arg(qBlue(c));
}

}  // namespace

class TestSceneView : public QObject {
    Q_OBJECT
  private:
    Scene scene_;
    std::unique_ptr<SceneView> view_;

    QImage render() {
        const int before = view_->framesDrawn();
        view_->update();
        if (!QTest::qWaitFor([&] { return view_->framesDrawn() > before; }, 5000))
            return QImage();
        return view_->screenshot();
    }

  private slots:
    void initTestCase() {
        Diagnostics d;
        scene_ = loadScene(MEX_SOURCE_DIR "/scenes/crossing_disks.yaml", d);
        view_ = std::make_unique<SceneView>();
        view_->setFixedSize(480, 360);
        std::string error;
        QVERIFY2(view_->setScene(scene_, &error), error.c_str());
        view_->show();
        QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
        QTRY_VERIFY_WITH_TIMEOUT(view_->framesDrawn() > 0, 5000);
        QVERIFY(view_->context() && view_->context()->isValid());
    }

    void cleanupTestCase() { view_.reset(); }

    void framebufferHasWidgetSize() {
        const QImage img = render();
        QVERIFY(!img.isNull());
        QCOMPARE(img.size(), view_->size() * view_->devicePixelRatioF());
        const osg::Viewport* vp = view_->camera()->getViewport();
        QCOMPARE(static_cast<int>(vp->width()), img.width());
        QCOMPARE(static_cast<int>(vp->height()), img.height());
    }

    void ghostsAndRobotAppearWhereProjected() {
        // Move the robots off their start so that the ghosts are not covered.
        QVERIFY(view_->builder().setConfiguration({0.3, 0.7}));
        const QImage img = render();
        QVERIFY(!img.isNull());
        const Robot& disk1 = scene_.robots[0];
        const osg::Vec3d start = toOsg(disk1.lineFrom), goal = toOsg(disk1.lineTo);
        const osg::Vec3d now =
            toOsg(Eigen::Vector3d(disk1.lineFrom + 0.3 * (disk1.lineTo - disk1.lineFrom)));

        const QPointF ps = project(*view_, start), pg = project(*view_, goal),
                      pn = project(*view_, now);
        // Our own projection helper agrees with the camera's matrices.
        QVERIFY((view_->projectToFramebuffer(start) - ps).manhattanLength() < 0.5);
        for (QPointF p : {ps, pg, pn})
            QVERIFY(img.rect().contains(p.toPoint()));

        // Ghosts wear their robot's colour: disk 1's start ghost is a
        // translucent orange body, its goal ghost an orange outline over a
        // fainter one; disk 2's start ghost is blue.
        const int startTint = countNear(img, ps, 6, isOrangeTint);
        const int goalTint = countNear(img, pg, 6, isOrangeTint);
        QVERIFY2(startTint > 60, qPrintable(describe(img, ps)));
        QVERIFY2(goalTint > 3, qPrintable(describe(img, pg)));
        // The goal's hatching lets the floor show through between stripes.
        auto floor = [](QRgb c) { return qGray(c) > 190 && std::abs(qRed(c) - qBlue(c)) < 25; };
        QVERIFY2(goalTint < startTint * 3 / 4,
                 qPrintable(QString("%1 %2").arg(goalTint).arg(startTint)));
        const int floorAtGoal = countNear(img, pg, 6, floor),
                  floorAtStart = countNear(img, ps, 6, floor);
        QVERIFY2(
            floorAtGoal > 10 && floorAtGoal > 3 * floorAtStart,
            qPrintable(QString("%1 %2 ").arg(floorAtGoal).arg(floorAtStart) + describe(img, pg)));
        const QPointF ps2 = project(*view_, toOsg(scene_.robots[1].lineFrom));
        QVERIFY2(countNear(img, ps2, 6, isBlueTint) > 60, qPrintable(describe(img, ps2)));
        QCOMPARE(countNear(img, ps2, 6, isOrangeTint), 0);
        QCOMPARE(countNear(img, ps, 6, isBlueTint), 0);
        QVERIFY2(countNear(img, pn, 6, isOrange) > 60, qPrintable(describe(img, pn)));
        // The robot is opaque and its ghost is not: the ghost is lighter.
        QVERIFY(qGray(img.pixel(ps.toPoint())) > qGray(img.pixel(pn.toPoint())));
        // The top left corner is beyond the workspace: plain background.
        QCOMPARE(countNear(img, QPointF(4, 4), 3, [](QRgb c) { return qGray(c) < 200; }), 0);
    }

    void movingARobotMovesItsPixels() {
        QVERIFY(view_->builder().setConfiguration({0.3, 0.7}));
        const Robot& disk1 = scene_.robots[0];
        auto at = [&](double t) {
            return project(*view_, toOsg(Eigen::Vector3d(disk1.lineFrom +
                                                         t * (disk1.lineTo - disk1.lineFrom))));
        };
        QImage img = render();
        QVERIFY(countNear(img, at(0.3), 6, isOrange) > 60);
        QCOMPARE(countNear(img, at(0.65), 6, isOrange), 0);
        QVERIFY(view_->builder().setConfiguration({0.65, 0.7}));
        img = render();
        QCOMPARE(countNear(img, at(0.3), 6, isOrange), 0);
        QVERIFY2(countNear(img, at(0.65), 6, isOrange) > 60, qPrintable(describe(img, at(0.65))));
    }

    void ribbonIsDrawn() {
        QVERIFY(view_->builder().setConfiguration({0.3, 0.7}));
        // Between disk2's start ghost and disk2 nothing else is drawn.
        const QPointF p = project(*view_, osg::Vec3d(0, -0.4, 0));
        QImage img = render();
        QCOMPARE(countNear(img, p, 4, isPurple), 0);
        const Level& full = view_->builder().fullLevel();
        QVERIFY(view_->builder().addRibbon(full, {{0.0, 0.0}, {1.0, 1.0}}));
        img = render();
        QVERIFY2(countNear(img, p, 4, isPurple) > 5, qPrintable(describe(img, p)));
        view_->builder().clearRibbons();
        img = render();
        QCOMPARE(countNear(img, p, 4, isPurple), 0);
    }

    void siblingsOnSharedSegmentsDifferInThePicture() {
        // The crossing disks' two minima draw the same ribbons: disk 1 passes
        // first, or disk 2 does. Where they come closest the overlay draws
        // both disks faintly: disk 1 on the crossing in one, disk 2 in the
        // other; the playback shows both at their start meanwhile.
        ExplorationOverlay overlay(view_->builder());
        const Level& full = view_->builder().fullLevel();
        const Path oneFirst = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}};
        const Path twoFirst = {{0.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}};
        const std::vector<double> closest =
            ExplorationOverlay::closestApproach(scene_, full, oneFirst);
        QCOMPARE(closest.size(), size_t(2));
        QVERIFY(std::abs(closest[0] - 0.5) < 0.02 && closest[1] == 0.0);
        const QPointF centre = project(*view_, osg::Vec3d(0, 0, 0.05));
        QVERIFY(overlay.showMinimum(full, oneFirst, {twoFirst}));
        const QImage a = render();
        QVERIFY(overlay.showMinimum(full, twoFirst, {oneFirst}));
        const QImage b = render();
        overlay.clear();
        QVERIFY2(countNear(a, centre, 10, isOrangeTint) > 60, qPrintable(describe(a, centre)));
        QCOMPARE(countNear(a, centre, 10, isBlueTint), 0);
        QVERIFY2(countNear(b, centre, 10, isBlueTint) > 60, qPrintable(describe(b, centre)));
        QCOMPARE(countNear(b, centre, 10, isOrangeTint), 0);
        // The time ticks: a dot per robot every tenth of the playback. In
        // the first minimum disk 2 waits at its start for half of it, so six
        // of its eleven dots sit there; disk 1's spread over its segment.
        QVERIFY(overlay.showMinimum(full, oneFirst, {}));
        osg::Geometry* ticks = nullptr;
        struct Find : osg::NodeVisitor {
            osg::Geometry** out;
            explicit Find(osg::Geometry** o) : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN), out(o) {}
            void apply(osg::Geode& g) override {
                if (g.getName() == "time ticks")
                    *out = g.getDrawable(0)->asGeometry();
            }
        } find(&ticks);
        view_->builder().root()->accept(find);
        QVERIFY(ticks);
        const auto* points = static_cast<const osg::Vec3Array*>(ticks->getVertexArray());
        QCOMPARE(points->size(), size_t(22));
        const osg::Vec3d start2 = toOsg(scene_.robots[1].lineFrom);
        int atStart2 = 0, atStart1 = 0;
        for (size_t i = 0; i < 11; ++i) {
            atStart1 += ((*points)[i] - toOsg(scene_.robots[0].lineFrom)).length() < 1e-6;
            atStart2 += ((*points)[11 + i] - start2).length() < 1e-6;
        }
        QCOMPARE(atStart1, 1);
        QCOMPARE(atStart2, 6);
        overlay.clear();
        QCOMPARE(view_->builder().ribbonCount(), 0);
    }

    void comparedMinimaMoveWithThePlaybackInTheirColour() {
        // Compare: the second minimum's robots, tinted in its compare colour,
        // stand where that minimum is at the playback's moment. Disk 2 goes
        // first in it: a quarter in, it is at the crossing; at the end it
        // is at its goal. None of that colour is left when comparing stops.
        ExplorationOverlay overlay(view_->builder());
        const Level& full = view_->builder().fullLevel();
        const Path oneFirst = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}};
        const Path twoFirst = {{0.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}};
        QVERIFY(overlay.showMinimum(full, oneFirst, {}));
        // The selected ribbon draws each robot's line in its colour, darkened.
        auto shaded = [&](int robot) {
            const float k = SceneGraphBuilder::kRobotRibbonShade;
            const Color& c = scene_.robots[robot].color;
            return closeTo(QColor::fromRgbF(k * c.r, k * c.g, k * c.b), 30);
        };
        const QImage ribbons = render();
        const QPointF on1 = project(*view_, osg::Vec3d(-0.4, 0, 0)),
                      on2 = project(*view_, osg::Vec3d(0, -0.4, 0));
        QVERIFY2(countNear(ribbons, on1, 3, shaded(0)) > 3, qPrintable(describe(ribbons, on1)));
        QVERIFY2(countNear(ribbons, on2, 3, shaded(1)) > 3, qPrintable(describe(ribbons, on2)));
        QCOMPARE(countNear(ribbons, on2, 3, shaded(0)), 0);
        overlay.setCompared({twoFirst});
        QCOMPARE(overlay.comparedCount(), 1);
        const osg::Vec4f pink = ExplorationOverlay::compareColor(0);
        QVERIFY(pink.r() > pink.b() && pink.b() > pink.g());
        auto isPinkTint = [](QRgb c) {
            return qRed(c) > qBlue(c) + 15 && qBlue(c) > qGreen(c) + 20 && qRed(c) > qGreen(c) + 50;
        };
        // Beside disk 2's segment, half way to the crossing (away from the ribbons).
        const QPointF early = project(*view_, osg::Vec3d(0.12, -0.4, 0.05));
        overlay.setMoment(0.125);
        const QImage a = render();
        overlay.setMoment(1.0);
        const QImage b = render();
        QVERIFY2(countNear(a, early, 4, isPinkTint) > 20, qPrintable(describe(a, early)));
        QCOMPARE(countNear(b, early, 4, isPinkTint), 0);
        const QPointF goal2 = project(*view_, osg::Vec3d(0.1, 0.8, 0.05));
        QVERIFY2(countNear(b, goal2, 4, isPinkTint) > 10, qPrintable(describe(b, goal2)));
        overlay.setCompared({});
        QCOMPARE(overlay.comparedCount(), 0);
        overlay.setMoment(0.125);
        const QImage c = render();
        QCOMPARE(countNear(c, early, 4, isPinkTint), 0);
        overlay.clear();
    }

    void diskLabelIsDrawnOnItsTopFace() {
        QVERIFY(view_->builder().setConfiguration({0.3, 0.7}));
        const QImage img = render();
        QVERIFY(!img.isNull());
        const Robot& disk1 = scene_.robots[0];
        const Eigen::Vector3d up(0, 0, 0.05);  // the disks are 0.1 high, centred on z = 0
        const QPointF top = project(
            *view_,
            toOsg(Eigen::Vector3d(disk1.lineFrom + 0.3 * (disk1.lineTo - disk1.lineFrom) + up)));
        const QPointF ghostTop = project(*view_, toOsg(Eigen::Vector3d(disk1.lineTo + up)));
        auto isInk = [](QRgb c) { return qGray(c) < 80; };
        // The "1" in near-black on the orange disk, and on its goal ghost too,
        // so that who goes where reads from the picture.
        const int ink = countNear(img, top, 8, isInk);
        QVERIFY2(ink > 8, qPrintable(QString("%1 ink pixels ").arg(ink) + describe(img, top)));
        QVERIFY(countNear(img, top, 8, isOrange) > ink);  // on the disk, not instead of it
        QVERIFY(countNear(img, ghostTop, 8, isInk) > 8);
        // View > Robot Labels off takes every number away; on brings it back.
        view_->builder().setLabelsVisible(false);
        QImage off = render();
        QCOMPARE(countNear(off, top, 8, isInk), 0);
        QCOMPARE(countNear(off, ghostTop, 8, isInk), 0);
        view_->builder().setLabelsVisible(true);
        QCOMPARE(countNear(render(), top, 8, isInk), ink);
    }

    void survivesMovingToAnotherWindow() {
        // Reparenting into another window makes Qt replace the GL context;
        // the view must rebuild its OSG state and draw the same picture.
        QVERIFY(view_->builder().setConfiguration({0.3, 0.7}));
        const QPointF goal = project(*view_, toOsg(scene_.robots[0].lineFrom));  // its start ghost
        QVERIFY(countNear(render(), goal, 6, isOrangeTint) > 60);
        int contextsLost = 0;
        connect(view_->context(), &QOpenGLContext::aboutToBeDestroyed, this,
                [&] { ++contextsLost; });
        QWidget other;
        QVBoxLayout* layout = new QVBoxLayout(&other);
        layout->setContentsMargins(0, 0, 0, 0);
        layout->addWidget(view_.get());
        other.show();
        QVERIFY(QTest::qWaitForWindowExposed(&other));
        QImage img = render();
        QVERIFY(!img.isNull());
        QCOMPARE(contextsLost, 1);
        QVERIFY2(countNear(img, goal, 6, isOrangeTint) > 60, qPrintable(describe(img, goal)));
        // Back to a window of its own for the remaining tests.
        view_->setParent(nullptr);
        view_->show();
        QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
        img = render();
        QVERIFY(countNear(img, goal, 6, isOrangeTint) > 60);
    }

    void orbitingChangesTheView() {
        const osg::Vec3d eye0 = view_->camera()->getInverseViewMatrix().getTrans();
        QTest::mousePress(view_.get(), Qt::LeftButton, {}, QPoint(240, 180));
        QMouseEvent move(QEvent::MouseMove, QPointF(320, 180), Qt::NoButton, Qt::LeftButton, {});
        QApplication::sendEvent(view_.get(), &move);
        QTest::mouseRelease(view_.get(), Qt::LeftButton, {}, QPoint(320, 180));
        QVERIFY(!render().isNull());
        const osg::Vec3d eye1 = view_->camera()->getInverseViewMatrix().getTrans();
        QVERIFY((eye1 - eye0).length() > 0.1);
        // The vertical axis stays fixed: orbiting keeps the eye's height.
        QVERIFY(std::abs(eye1.z() - eye0.z()) < 1e-6);
        QTest::keyClick(view_.get(), Qt::Key_Space);  // back to the fitted view
        QVERIFY(!render().isNull());
        QVERIFY((view_->camera()->getInverseViewMatrix().getTrans() - eye0).length() < 1e-6);
    }

    void wheelForwardZoomsInAsInRViz() {
        // The wheel turned away from the user brings the camera closer to
        // what it looks at, as in RViz and OMPL.app; towards the user, away.
        auto distance = [&] {
            render();  // the manipulator moves the camera when a frame is drawn
            osg::Vec3d eye, centre, up;
            view_->camera()->getViewMatrixAsLookAt(eye, centre, up, 1.0);
            return (eye - view_->builder().frameBounds().center()).length();
        };
        auto wheel = [&](int delta) {
            QWheelEvent e(QPointF(240, 180), view_->mapToGlobal(QPoint(240, 180)), QPoint(),
                          QPoint(0, delta), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(view_.get(), &e);
        };
        view_->fitCamera();
        const double d0 = distance();
        wheel(120);
        const double closer = distance();
        QVERIFY2(closer < d0 - 1e-6, qPrintable(QString("%1 -> %2").arg(d0).arg(closer)));
        wheel(-120);
        wheel(-120);
        QVERIFY(distance() > closer + 1e-6);
        view_->fitCamera();
    }

    void presetsLookAlongTheAxesWithTheWorkspaceInView() {
        using P = SceneView::ViewPreset;
        const std::pair<P, osg::Vec3d> cases[] = {
            {P::Top, {0, 0, 1}}, {P::Front, {0, -1, 0}}, {P::Side, {1, 0, 0}}};
        const osg::BoundingBox& box = view_->builder().frameBounds();
        QVERIFY(box.valid());
        for (const auto& [preset, from] : cases) {
            view_->viewFrom(preset);
            const QImage img = render();
            QVERIFY(!img.isNull());
            osg::Vec3d eye, centre, up;
            view_->camera()->getViewMatrixAsLookAt(eye, centre, up);
            osg::Vec3d dir = eye - centre;
            dir.normalize();
            QVERIFY2(
                (dir - from).length() < 1e-6,
                qPrintable(
                    QString("looks from (%1, %2, %3)").arg(dir.x()).arg(dir.y()).arg(dir.z())));
            // Fitted: every corner of the workspace projects into the picture.
            for (int i = 0; i < 8; ++i) {
                const QPointF p = project(*view_, box.corner(static_cast<unsigned>(i)));
                QVERIFY2(p.x() >= -0.5 && p.y() >= -0.5 && p.x() <= img.width() + 0.5 &&
                             p.y() <= img.height() + 0.5,
                         qPrintable(QString("corner %1 at (%2, %3)").arg(i).arg(p.x()).arg(p.y())));
            }
        }
        // From the top, +y points up on the screen (a plan view).
        view_->viewFrom(P::Top);
        QVERIFY(!render().isNull());
        const QPointF low = project(*view_, osg::Vec3d(0, box.yMin(), 0));
        const QPointF high = project(*view_, osg::Vec3d(0, box.yMax(), 0));
        QVERIFY(high.y() < low.y());
        view_->fitCamera();  // the default view again for the tests after
        QVERIFY(!render().isNull());
    }

    void orthographicKeepsDepthOutOfThePicture() {
        const osg::BoundingBox& box = view_->builder().frameBounds();
        // From the front, two points that differ only in depth (y).
        const osg::Vec3d nearPoint(box.xMax(), box.yMin(), box.zMax());
        const osg::Vec3d farPoint(box.xMax(), box.yMax(), box.zMax());
        view_->viewFrom(SceneView::ViewPreset::Front);
        QVERIFY(!render().isNull());
        QCOMPARE(view_->camera()->getProjectionMatrix()(3, 3), 0.0);  // perspective
        QVERIFY((project(*view_, nearPoint) - project(*view_, farPoint)).manhattanLength() > 2.0);
        view_->setOrthographic(true);
        const QImage img = render();
        QVERIFY(!img.isNull());
        QCOMPARE(view_->camera()->getProjectionMatrix()(3, 3), 1.0);  // parallel
        QVERIFY((project(*view_, nearPoint) - project(*view_, farPoint)).manhattanLength() < 0.5);
        // Still something drawn: not every pixel is the background.
        const QRgb bg = img.pixel(1, 1);
        int other = 0;
        for (int y = 0; y < img.height(); y += 4)
            for (int x = 0; x < img.width(); x += 4)
                other += img.pixel(x, y) != bg;
        QVERIFY(other > 50);
        view_->setOrthographic(false);
        view_->fitCamera();
        QVERIFY(!render().isNull());
        QCOMPARE(view_->camera()->getProjectionMatrix()(3, 3), 0.0);
    }

    void robotsThatAreNotDisksCarryTheirNames() {
        // Last: it shows another scene. Spheres are not disks: each gets a
        // tag with its name above it, outlined in black, on screen whatever
        // stands in front; the toggle hides the tags too.
        Diagnostics d;
        Scene spheres = loadScene(MEX_SOURCE_DIR "/scenes/three_spheres.yaml", d);
        std::string error;
        QVERIFY2(view_->setScene(spheres, &error), error.c_str());
        view_->fitCamera();
        QVERIFY(view_->builder().setConfiguration({0.3, 0.8, 0.8}));
        auto outline = [](QRgb c) { return qGray(c) < 40; };
        const QImage on = render();
        const Robot& sphere1 = spheres.robots[0];
        const Eigen::Vector3d at = sphere1.lineFrom + 0.3 * (sphere1.lineTo - sphere1.lineFrom);
        const QPointF top =
            project(*view_, toOsg(Eigen::Vector3d(at + Eigen::Vector3d(0, 0, 0.15))));
        // The tag sits just above the sphere's top, centred on it.
        const QPointF tag(top.x(), top.y() - 9);
        const int inked = countNear(on, tag, 14, outline);
        QVERIFY2(inked > 10, qPrintable(QString("%1 ").arg(inked) + describe(on, tag)));
        view_->builder().setLabelsVisible(false);
        QCOMPARE(countNear(render(), tag, 14, outline), 0);
        view_->builder().setLabelsVisible(true);
        QCOMPARE(countNear(render(), tag, 14, outline), inked);
    }
};

QTEST_MAIN(TestSceneView)
#include "test_scene_view.moc"
