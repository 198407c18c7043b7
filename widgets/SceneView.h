#pragma once
/// \file SceneView.h
/// The 3D view: an OpenSceneGraph viewer drawn into a QOpenGLWidget, with
/// orbit, pan and zoom, showing the graph a SceneGraphBuilder makes.

#include <QImage>
#include <QOpenGLWidget>
#include <QPointF>

#include <osg/Camera>
#include <osg/ref_ptr>
#include <osgGA/TrackballManipulator>
#include <osgViewer/GraphicsWindow>
#include <osgViewer/Viewer>

#include "SceneGraphBuilder.h"
#include "scene/Scene.h"

namespace mex {

/// OSG in a QOpenGLWidget. The viewer is single-threaded and draws through an
/// embedded graphics window into the widget's framebuffer object, in the
/// compatibility context Qt creates by default. Left drag orbits about the
/// z axis, middle drag (or Shift+left) pans, right drag and the wheel zoom,
/// Space returns to the fitted view. It tells where the pointer hovers and
/// where the left button clicked without dragging; what is there is for
/// others to find (ExplorationOverlay::ribbonAt).
class SceneView : public QOpenGLWidget {
    Q_OBJECT
  public:
    /// An empty view.
    explicit SceneView(QWidget* parent = nullptr);
    ~SceneView() override;

    /// Shows \p scene (robots of its full problem at their start) and fits
    /// the camera to its workspace. False if the scene cannot be drawn;
    /// \p error then says why and the view is empty.
    bool setScene(const Scene& scene, std::string* error = nullptr);
    /// The builder of the shown graph: move robots, change level, add ribbons
    /// through it, then call update() to redraw.
    SceneGraphBuilder& builder() { return builder_; }
    /// The builder of the shown graph.
    const SceneGraphBuilder& builder() const { return builder_; }

    /// Directions the camera can look from (View menu presets).
    enum class ViewPreset {
        Default,  ///< From the front right, 45 degrees above the floor.
        Top,      ///< Straight down, +y up on the screen (a plan view).
        Front,    ///< From -y towards +y, level with the floor.
        Side,     ///< From +x towards -x, level with the floor.
    };
    /// Puts the camera back to the view fitted to the workspace.
    void fitCamera();
    /// Looks from \p preset's direction with the workspace fitted to the
    /// view; it becomes the view that fitCamera()'s home is until the next.
    void viewFrom(ViewPreset preset);
    /// Parallel projection instead of perspective: sizes along a view preset
    /// can be compared. Its extent follows the orbit distance, so zooming
    /// works as in perspective.
    void setOrthographic(bool on);
    /// Whether the projection is parallel.
    bool orthographic() const { return orthographic_; }
    /// The OSG camera (view, projection and viewport of the last frame).
    osg::Camera* camera() const { return viewer_->getCamera(); }
    /// The camera manipulator.
    osgGA::TrackballManipulator* manipulator() const { return manipulator_.get(); }
    /// Number of frames drawn so far.
    int framesDrawn() const { return frames_; }

    /// Where world point \p p appears in the framebuffer, in physical pixels
    /// with the origin at the top left (the coordinates of screenshot()).
    QPointF projectToFramebuffer(const osg::Vec3d& p) const;
    /// The matrix taking world points to window coordinates of the last
    /// frame (origin at the bottom left): one product for many points, e.g.
    /// a ribbon's.
    osg::Matrixd worldToWindow() const;
    /// Renders a frame and returns it, in physical pixels (width() times
    /// devicePixelRatioF() wide).
    QImage screenshot();

    /// How far (logical pixels) a press may move and still be a click.
    static constexpr double kClickSlop = 4.0;

    /// A reasonable default size for a central view.
    QSize sizeHint() const override { return QSize(800, 600); }

  signals:
    /// Emitted after each frame the viewer drew.
    void frameDrawn();
    /// The pointer moved to \p at (framebuffer pixels, as projectToFramebuffer())
    /// with no button held.
    void hovered(QPointF at);
    /// The pointer left the view.
    void pointerLeft();
    /// The left button clicked at \p at (framebuffer pixels) without dragging
    /// (released within kClickSlop pixels of where it was pressed).
    void clicked(QPointF at, Qt::KeyboardModifiers modifiers);

  protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;

  private:
    void createViewer();
    void releaseGL();
    void resizeViewport();
    /// Sets the camera's projection for the viewport and the orbit distance.
    void updateProjection();
    void setMouseModifiers(Qt::KeyboardModifiers modifiers);
    osgGA::EventQueue* events() const;

    SceneGraphBuilder builder_;
    osg::ref_ptr<osgViewer::Viewer> viewer_;
    osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> window_;
    osg::ref_ptr<osgGA::TrackballManipulator> manipulator_;
    int frames_ = 0;
    bool orthographic_ = false;
    int leftAs_ = 1;        ///< OSG button the left button was pressed as.
    QPointF pressedAt_;     ///< Where the left button went down (logical pixels).
    bool dragged_ = false;  ///< The left button moved past kClickSlop since.
};

}  // namespace mex
