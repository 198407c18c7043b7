#include "SceneView.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>

#include <osg/Viewport>

#include <algorithm>
#include <cmath>

namespace mex {

namespace {

const double kFovY = 35.0;  // degrees

/// OSG's button number for a Qt button: 1 left, 2 middle, 3 right. Shift+left
/// pans, for mice and touchpads without a usable middle button.
int osgButton(Qt::MouseButton button, Qt::KeyboardModifiers modifiers) {
    switch (button) {
        case Qt::LeftButton:
            return (modifiers & Qt::ShiftModifier) ? 2 : 1;
        case Qt::MiddleButton:
            return 2;
        case Qt::RightButton:
            return 3;
        default:
            return 0;
    }
}

/// OSG's key symbol for a Qt key event; 0 if OSG has no use for it.
int osgKey(const QKeyEvent* event) {
    using K = osgGA::GUIEventAdapter::KeySymbol;
    switch (event->key()) {
        case Qt::Key_Space:
            return K::KEY_Space;
        case Qt::Key_Left:
            return K::KEY_Left;
        case Qt::Key_Right:
            return K::KEY_Right;
        case Qt::Key_Up:
            return K::KEY_Up;
        case Qt::Key_Down:
            return K::KEY_Down;
        case Qt::Key_Home:
            return K::KEY_Home;
        case Qt::Key_Shift:
            return K::KEY_Shift_L;
        case Qt::Key_Control:
            return K::KEY_Control_L;
        case Qt::Key_Alt:
            return K::KEY_Alt_L;
        default:
            break;
    }
    const QString text = event->text();
    if (text.size() == 1 && text.at(0).unicode() < 128)
        return text.at(0).toLatin1();
    return 0;
}

}  // namespace

SceneView::SceneView(QWidget* parent) : QOpenGLWidget(parent) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);  // hovering tells what is under the pointer
    manipulator_ = new osgGA::TrackballManipulator;
    // Throwing would need a redraw timer; an explorer view should stay still
    // when the mouse is released.
    manipulator_->setAllowThrow(false);
    // Turntable orbit about z: the scenes have a floor, and rolling the view
    // over it only disorients.
    manipulator_->setVerticalAxisFixed(true);
    createViewer();
}

SceneView::~SceneView() {
    // QOpenGLWidget destroys the context after this body, and its
    // aboutToBeDestroyed() must not reach releaseGL() on a dead SceneView.
    if (context())
        disconnect(context(), nullptr, this, nullptr);
    // The GL objects belong to that context, which is still alive here.
    makeCurrent();
    builder_.root()->releaseGLObjects(window_->getState());
    viewer_ = nullptr;
    window_ = nullptr;
    doneCurrent();
}

void SceneView::createViewer() {
    const double dpr = devicePixelRatioF();
    const int w = std::max(1, static_cast<int>(std::lround(width() * dpr)));
    const int h = std::max(1, static_cast<int>(std::lround(height() * dpr)));
    window_ = new osgViewer::GraphicsWindowEmbedded(0, 0, w, h);
    viewer_ = new osgViewer::Viewer;
    // Qt owns the context and calls us on its GUI thread; any other model
    // would start OSG draw threads.
    viewer_->setThreadingModel(osgViewer::ViewerBase::SingleThreaded);
    viewer_->setKeyEventSetsDone(0);
    viewer_->setQuitEventSetsDone(false);
    viewer_->setLightingMode(osg::View::HEADLIGHT);
    if (osg::Light* head = viewer_->getLight()) {
        // A weak fill light from the eye; the scene's sun does the modelling.
        head->setAmbient(osg::Vec4f(0.05f, 0.05f, 0.05f, 1));
        head->setDiffuse(osg::Vec4f(0.5f, 0.5f, 0.52f, 1));
        head->setSpecular(osg::Vec4f(0.15f, 0.15f, 0.15f, 1));
    }
    osg::Camera* cam = viewer_->getCamera();
    cam->setGraphicsContext(window_);
    cam->setViewport(new osg::Viewport(0, 0, w, h));
    cam->setProjectionMatrixAsPerspective(kFovY, static_cast<double>(w) / h, 0.01, 100.0);
    cam->setClearColor(osg::Vec4f(0.94f, 0.95f, 0.97f, 1.0f));
    viewer_->setCameraManipulator(manipulator_, false);
    viewer_->setSceneData(builder_.root());
    events()->getCurrentEventState()->setMouseYOrientation(
        osgGA::GUIEventAdapter::Y_INCREASING_DOWNWARDS);
    events()->windowResize(0, 0, w, h);
}

void SceneView::releaseGL() {
    // Qt drops the context when the widget moves to another window; the next
    // initializeGL() gets a fresh one, and OSG's per-context state with it.
    makeCurrent();
    builder_.root()->releaseGLObjects(window_->getState());
    createViewer();
    doneCurrent();
}

osgGA::EventQueue* SceneView::events() const {
    return window_->getEventQueue();
}

bool SceneView::setScene(const Scene& scene, std::string* error) {
    const bool ok = builder_.build(scene, error);
    fitCamera();
    update();
    return ok;
}

void SceneView::fitCamera() {
    viewFrom(ViewPreset::Default);
}

void SceneView::viewFrom(ViewPreset preset) {
    const osg::BoundingBox& frame = builder_.frameBounds();
    Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
    if (frame.valid())
        box = Eigen::AlignedBox3d(Eigen::Vector3d(frame.xMin(), frame.yMin(), frame.zMin()),
                                  Eigen::Vector3d(frame.xMax(), frame.yMax(), frame.zMax()));
    // By default from the front and a little to the right, 45 degrees above
    // the floor: depth is readable and no robot hides straight behind
    // another. The presets look along the axes, as CAD tools and RViz do.
    Eigen::Vector3d back = Eigen::Vector3d(0.35, -1.0, 1.05).normalized();
    Eigen::Vector3d upHint = Eigen::Vector3d::UnitZ();
    switch (preset) {
        case ViewPreset::Default:
            break;
        case ViewPreset::Top:
            back = Eigen::Vector3d::UnitZ();
            upHint = Eigen::Vector3d::UnitY();
            break;
        case ViewPreset::Front:
            back = -Eigen::Vector3d::UnitY();
            break;
        case ViewPreset::Side:
            back = Eigen::Vector3d::UnitX();
            break;
    }
    const Eigen::Vector3d right = upHint.cross(back).normalized();
    const Eigen::Vector3d up = back.cross(right);
    const double aspect = height() > 0 ? static_cast<double>(width()) / height() : 4.0 / 3.0;
    const double tanY = std::tan(osg::DegreesToRadians(kFovY) / 2.0);
    const double tanX = tanY * aspect;

    // Perspective draws the near half of the box larger than the far half,
    // so aiming at the box's centre leaves the picture lopsided. Instead,
    // move the target and the distance until the box's projection is
    // centred and fills most of the view (a few fixed-point steps suffice).
    Eigen::Vector3d target = box.center();
    double dist = 2.0 * std::max(box.sizes().norm(), 1e-3) / tanY;
    const double fill = 0.9;
    for (int step = 0; step < 12; ++step) {
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        bool behind = false;
        for (int i = 0; i < 8; ++i) {
            const Eigen::Vector3d r =
                box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)) - target;
            const double depth = dist - r.dot(back);
            if (depth <= 1e-9) {
                behind = true;
                break;
            }
            const double x = r.dot(right) / (depth * tanX), y = r.dot(up) / (depth * tanY);
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
        if (behind) {
            dist *= 2.0;
            continue;
        }
        target += right * (0.5 * (x0 + x1) * dist * tanX) + up * (0.5 * (y0 + y1) * dist * tanY);
        dist *= std::max(0.5 * (x1 - x0), 0.5 * (y1 - y0)) / fill;
    }
    const Eigen::Vector3d eye = target + dist * back;
    manipulator_->setHomePosition(toOsg(eye), toOsg(target), toOsg(up));
    manipulator_->home(0.0);
    update();
}

osg::Matrixd SceneView::worldToWindow() const {
    const osg::Camera* cam = viewer_->getCamera();
    return manipulator_->getInverseMatrix() * cam->getProjectionMatrix() *
           cam->getViewport()->computeWindowMatrix();
}

QPointF SceneView::projectToFramebuffer(const osg::Vec3d& p) const {
    const osg::Vec3d w = p * worldToWindow();
    return QPointF(w.x(), viewer_->getCamera()->getViewport()->height() - w.y());
}

QImage SceneView::screenshot() {
    return grabFramebuffer();
}

void SceneView::initializeGL() {
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &SceneView::releaseGL,
            Qt::UniqueConnection);
    resizeViewport();
    viewer_->realize();
}

void SceneView::resizeGL(int, int) {
    resizeViewport();
}

void SceneView::resizeViewport() {
    // Qt gives sizes in logical pixels; GL and OSG work in physical ones.
    const double dpr = devicePixelRatioF();
    const int w = std::max(1, static_cast<int>(std::lround(width() * dpr)));
    const int h = std::max(1, static_cast<int>(std::lround(height() * dpr)));
    const osg::Viewport* vp = viewer_->getCamera()->getViewport();
    if (vp && static_cast<int>(vp->width()) == w && static_cast<int>(vp->height()) == h)
        return;
    window_->resized(0, 0, w, h);
    events()->windowResize(0, 0, w, h);
    osg::Camera* cam = viewer_->getCamera();
    cam->setViewport(0, 0, w, h);
    updateProjection();
}

void SceneView::setOrthographic(bool on) {
    orthographic_ = on;
    updateProjection();
    update();
}

void SceneView::updateProjection() {
    osg::Camera* cam = viewer_->getCamera();
    const osg::Viewport* vp = cam->getViewport();
    const double aspect = vp && vp->height() > 0 ? vp->width() / vp->height() : 4.0 / 3.0;
    if (!orthographic_) {
        cam->setProjectionMatrixAsPerspective(kFovY, aspect, 0.01, 100.0);
        return;
    }
    // The parallel view shows what the perspective shows at the orbit
    // centre's distance, so toggling keeps the picture's scale there.
    const double half = manipulator_->getDistance() * std::tan(osg::DegreesToRadians(kFovY) / 2.0);
    cam->setProjectionMatrixAsOrtho(-half * aspect, half * aspect, -half, half, -100.0, 100.0);
}

void SceneView::paintGL() {
    resizeViewport();
    if (orthographic_)
        updateProjection();  // the orbit distance changes with every zoom
    // Qt draws into its own framebuffer object, not into framebuffer 0.
    window_->setDefaultFboId(defaultFramebufferObject());
    viewer_->frame();
    ++frames_;
    emit frameDrawn();
}

void SceneView::setMouseModifiers(Qt::KeyboardModifiers modifiers) {
    unsigned mask = 0;
    if (modifiers & Qt::ShiftModifier)
        mask |= osgGA::GUIEventAdapter::MODKEY_SHIFT;
    if (modifiers & Qt::ControlModifier)
        mask |= osgGA::GUIEventAdapter::MODKEY_CTRL;
    if (modifiers & Qt::AltModifier)
        mask |= osgGA::GUIEventAdapter::MODKEY_ALT;
    events()->getCurrentEventState()->setModKeyMask(mask);
}

void SceneView::mousePressEvent(QMouseEvent* event) {
    const int button = osgButton(event->button(), event->modifiers());
    if (!button)
        return QOpenGLWidget::mousePressEvent(event);
    if (event->button() == Qt::LeftButton) {
        leftAs_ = button;
        pressedAt_ = event->localPos();
        dragged_ = false;
    }
    setMouseModifiers(event->modifiers());
    const QPointF p = event->localPos() * devicePixelRatioF();
    events()->mouseButtonPress(static_cast<float>(p.x()), static_cast<float>(p.y()), button);
    update();
}

void SceneView::mouseReleaseEvent(QMouseEvent* event) {
    // Release what the press became: Shift may have been let go mid-drag.
    const int button = event->button() == Qt::LeftButton
                           ? leftAs_
                           : osgButton(event->button(), event->modifiers());
    if (!button)
        return QOpenGLWidget::mouseReleaseEvent(event);
    setMouseModifiers(event->modifiers());
    const QPointF p = event->localPos() * devicePixelRatioF();
    events()->mouseButtonRelease(static_cast<float>(p.x()), static_cast<float>(p.y()), button);
    update();
    if (event->button() == Qt::LeftButton && !dragged_)
        emit clicked(p, event->modifiers());
}

void SceneView::mouseMoveEvent(QMouseEvent* event) {
    const QPointF p = event->localPos() * devicePixelRatioF();
    if (event->buttons() == Qt::NoButton) {
        emit hovered(p);
        return;  // nothing for the manipulator: no redraw either
    }
    if ((event->buttons() & Qt::LeftButton) &&
        (event->localPos() - pressedAt_).manhattanLength() > kClickSlop)
        dragged_ = true;
    events()->mouseMotion(static_cast<float>(p.x()), static_cast<float>(p.y()));
    update();
}

void SceneView::leaveEvent(QEvent* event) {
    emit pointerLeft();
    QOpenGLWidget::leaveEvent(event);
}

void SceneView::mouseDoubleClickEvent(QMouseEvent* event) {
    const int button = osgButton(event->button(), event->modifiers());
    if (!button)
        return QOpenGLWidget::mouseDoubleClickEvent(event);
    const QPointF p = event->localPos() * devicePixelRatioF();
    events()->mouseDoubleButtonPress(static_cast<float>(p.x()), static_cast<float>(p.y()), button);
    update();
}

void SceneView::wheelEvent(QWheelEvent* event) {
    const int dy = event->angleDelta().y();
    if (dy == 0)
        return QOpenGLWidget::wheelEvent(event);
    // OSG's orbit manipulator backs away on SCROLL_UP; RViz, OMPL.app and
    // most 3D tools come closer when the wheel turns away from the user.
    events()->mouseScroll(dy > 0 ? osgGA::GUIEventAdapter::SCROLL_DOWN
                                 : osgGA::GUIEventAdapter::SCROLL_UP);
    event->accept();
    update();
}

void SceneView::keyPressEvent(QKeyEvent* event) {
    const int key = osgKey(event);
    if (!key)
        return QOpenGLWidget::keyPressEvent(event);
    setMouseModifiers(event->modifiers());
    events()->keyPress(key);
    update();
}

void SceneView::keyReleaseEvent(QKeyEvent* event) {
    const int key = osgKey(event);
    if (!key)
        return QOpenGLWidget::keyReleaseEvent(event);
    setMouseModifiers(event->modifiers());
    events()->keyRelease(key);
    update();
}

}  // namespace mex
