// SceneView renders what the builder makes where the camera says it is:
// pixels of the grabbed framebuffer are checked at the screen positions of
// world points, projected with the OSG camera's own matrices.
#include <QtTest>

#include <QOpenGLContext>
#include <QVBoxLayout>

#include <osg/Viewport>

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

        QVERIFY2(countNear(img, ps, 6, isGhostGreen) > 60, qPrintable(describe(img, ps)));
        QVERIFY2(countNear(img, pg, 6, isGhostRed) > 60, qPrintable(describe(img, pg)));
        QVERIFY2(countNear(img, pn, 6, isOrange) > 60, qPrintable(describe(img, pn)));
        // And not the other way round: the colours mean what they should.
        QCOMPARE(countNear(img, ps, 6, isGhostRed), 0);
        QCOMPARE(countNear(img, pg, 6, isGhostGreen), 0);
        QCOMPARE(countNear(img, ps, 6, isOrange), 0);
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
        // The "1" in near-black on the orange disk; the goal ghost has none.
        const int ink = countNear(img, top, 8, isInk);
        QVERIFY2(ink > 8, qPrintable(QString("%1 ink pixels ").arg(ink) + describe(img, top)));
        QVERIFY(countNear(img, top, 8, isOrange) > ink);  // on the disk, not instead of it
        QCOMPARE(countNear(img, ghostTop, 8, isInk), 0);
    }

    void survivesMovingToAnotherWindow() {
        // Reparenting into another window makes Qt replace the GL context;
        // the view must rebuild its OSG state and draw the same picture.
        QVERIFY(view_->builder().setConfiguration({0.3, 0.7}));
        const QPointF goal = project(*view_, toOsg(scene_.robots[0].lineTo));
        QVERIFY(countNear(render(), goal, 6, isGhostRed) > 60);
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
        QVERIFY2(countNear(img, goal, 6, isGhostRed) > 60, qPrintable(describe(img, goal)));
        // Back to a window of its own for the remaining tests.
        view_->setParent(nullptr);
        view_->show();
        QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
        img = render();
        QVERIFY(countNear(img, goal, 6, isGhostRed) > 60);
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
};

QTEST_MAIN(TestSceneView)
#include "test_scene_view.moc"
