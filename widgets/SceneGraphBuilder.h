#pragma once
/// \file SceneGraphBuilder.h
/// The OpenSceneGraph picture of a scene: obstacles, the robots of one level at
/// one configuration, start and goal ghosts, a ground grid and path ribbons.
/// No Qt here, so that the graph can be built and inspected without a window.

#include <osg/BoundingBox>
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/Vec3d>
#include <osg/Vec4f>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ShapeNode.h"
#include "bundle/FiberBundle.h"
#include "bundle/Level.h"
#include "scene/Scene.h"

namespace mex {

/// Builds and updates the scene graph of one scene. The root node stays the
/// same object for the builder's whole life, so a viewer can keep it as its
/// scene data while scenes are replaced.
class SceneGraphBuilder {
  public:
    /// Ghosts are drawn in their robot's own colour, so that no colour means
    /// both a robot and a role: the start ghost as a translucent body of this
    /// opacity...
    static constexpr float kStartAlpha = 0.45f;
    /// ...and the goal ghost hatched (diagonal stripes of this opacity).
    static constexpr float kGoalAlpha = 0.7f;
    /// Opacity of a snapshot's bodies (addSnapshot).
    static constexpr float kSnapshotAlpha = 0.35f;
    /// Default colour of the selected minimum's ribbon.
    static const osg::Vec4f kRibbonColor;

    /// An empty graph (no scene).
    SceneGraphBuilder();
    ~SceneGraphBuilder();
    SceneGraphBuilder(const SceneGraphBuilder&) = delete;
    SceneGraphBuilder& operator=(const SceneGraphBuilder&) = delete;

    /// Replaces the graph with \p scene: obstacles, ghosts and grid, and the
    /// robots of the full problem at their start. On failure (the full level
    /// cannot be built) the graph is left empty, \p error says why and false is
    /// returned.
    bool build(const Scene& scene, std::string* error = nullptr);
    /// Removes everything; root() stays valid and empty.
    void clear();
    /// Whether a scene is loaded.
    bool hasScene() const { return static_cast<bool>(full_); }

    /// The root of the graph (never null).
    osg::Group* root() const { return root_.get(); }
    /// The scene last built (empty scene if none).
    const Scene& scene() const { return scene_; }
    /// The level holding every robot with its full geometry (requires hasScene()).
    const Level& fullLevel() const;
    /// The level whose robots are drawn (requires hasScene()).
    const Level& level() const { return level_; }
    /// The configuration the robots are drawn at (flat layout of level()).
    const std::vector<double>& configuration() const { return config_; }

    /// Draws the robots of \p level (a level of any bundle of this scene) at
    /// \p x; rebuilds the robot nodes only. False if \p x has the wrong size.
    bool setLevel(const Level& level, const std::vector<double>& x);
    /// Moves the robots of level() to \p x by setting transforms, without
    /// rebuilding anything. False (nothing changed) if \p x has the wrong size.
    bool setConfiguration(const std::vector<double>& x);

    /// The transform holding robot \p robot's root link pose, or nullptr if the
    /// robot is not on level().
    osg::MatrixTransform* robotNode(int robot) const;
    /// The transform of link \p link of robot \p robot relative to its root
    /// link, or nullptr if there is no such node.
    osg::MatrixTransform* linkNode(int robot, int link) const;

    /// World point that robot \p component of \p level traces: its root link
    /// origin, or for a fixed-base chain its tip link origin; with \p tip,
    /// the tip link origin whatever the base.
    static osg::Vec3d tracePoint(const Scene& scene, const LevelComponent& component,
                                 const double* x, bool tip = false);
    /// Whether \p component has a second trace, its tip's: a chain on a
    /// moving base (a mobile manipulator), whose base trace says nothing of
    /// where its hand goes.
    static bool hasTipTrace(const LevelComponent& component);
    /// Trace of one component along \p path (configurations of \p level),
    /// with every straight segment of the path subdivided as the level's space
    /// interpolates it, so that a chain's tip follows its real arc; \p tip
    /// traces the tip link (see tracePoint()).
    static std::vector<osg::Vec3d> trace(const Scene& scene, const Level& level,
                                         const LevelComponent& component,
                                         const std::vector<std::vector<double>>& path,
                                         bool tip = false);

    /// Adds a ribbon for \p path (configurations of \p level, a level of this
    /// scene): one thick line strip per robot in \p color, \p width pixels wide,
    /// and for a mobile manipulator a dashed one more where its tip goes.
    /// Returns the ribbon's node, or nullptr if the path is empty or a
    /// configuration has the wrong size.
    osg::Node* addRibbon(const Level& level, const std::vector<std::vector<double>>& path,
                         const osg::Vec4f& color = kRibbonColor, float width = 5.0f);
    /// How much a robot's ribbon darkens its colour (addRobotRibbons).
    static constexpr float kRobotRibbonShade = 0.75f;
    /// As addRibbon, each robot's strip in its own colour, darkened a little
    /// so that it stands out on the robot's ghosts: who goes where.
    osg::Node* addRobotRibbons(const Level& level, const std::vector<std::vector<double>>& path,
                               float width);
    /// Adds, with the ribbons, faint bodies of \p level's robots at \p x (a
    /// moment of a path worth seeing, e.g. when two robots come closest);
    /// removed by clearRibbons(). Nullptr if \p x does not fit the level.
    osg::Node* addSnapshot(const Level& level, const std::vector<double>& x);
    /// Adds, with the ribbons, bodies of \p level's robots at \p x all in
    /// \p tint (its alpha too): a compared minimum's robots at the playback's
    /// moment. Nullptr if \p x does not fit the level.
    osg::Node* addTintedBodies(const Level& level, const std::vector<double>& x,
                               const osg::Vec4f& tint);
    /// Adds, with the ribbons, a name tag \p text in \p color at world point
    /// \p at (a ribbon's middle): it keeps its size on the screen and is
    /// drawn over everything, as the robots' tags are. Removed by clearRibbons().
    osg::Node* addRibbonTag(const osg::Vec3d& at, const std::string& text, const osg::Vec4f& color);
    /// Removes \p node, one that an add function above returned, alone.
    void removeRibbonNode(osg::Node* node);
    /// Adds, with the ribbons, a dot on each robot's trace of \p path at
    /// every tenth of its playback: where a robot waits its dots bunch up,
    /// so robots on one segment show their order. Nullptr if none fit.
    osg::Node* addTimeTicks(const Level& level, const std::vector<std::vector<double>>& path,
                            const osg::Vec4f& color);
    /// Removes every ribbon.
    void clearRibbons();
    /// Number of ribbons shown.
    int ribbonCount() const;

    /// Shows or hides the start and goal ghosts.
    void setGhostsVisible(bool visible);
    /// Shows or hides the robots' labels: numbers on disks and ghost disks,
    /// screen-facing tags above every other robot and its ghosts.
    void setLabelsVisible(bool visible);
    /// Whether the labels are shown (on by default).
    bool labelsVisible() const { return labelsVisible_; }
    /// Shows or hides the ground grid and workspace outline.
    void setGridVisible(bool visible);
    /// Height of the ground grid in world coordinates.
    double groundHeight() const { return groundZ_; }
    /// What a camera should frame: the workspace's floor and every body at
    /// its start and goal (invalid without a scene). The workspace's full
    /// height is left out, since it is mostly empty air above the robots.
    const osg::BoundingBox& frameBounds() const { return frame_; }

  private:
    struct RobotNodes;

    void buildRobots();
    osg::ref_ptr<osg::Node> buildObstacles();
    /// Which end of the problem a ghost shows.
    enum class GhostRole { Start, Goal, Snapshot };
    /// Bodies of \p level's robots at \p x, drawn as \p role's ghosts, or
    /// all in \p tint when one is given.
    osg::ref_ptr<osg::Node> buildGhosts(const Level& level, const std::vector<double>& x,
                                        GhostRole role, const osg::Vec4f* tint = nullptr);
    /// Adds robot \p index's label to \p link, the first link of its drawing
    /// (a robot's or a ghost's) with its shapes already added: the number on
    /// a disk's top face, or a tag with its name above other bodies.
    void addLabel(osg::Group& link, const RobotModel& model, int index, const osg::Vec4f& color);
    osg::ref_ptr<osg::Node> buildGrid();
    /// addRibbon and addRobotRibbons: strip of component c in colorOf(c).
    osg::Node* ribbon(const Level& level, const std::vector<std::vector<double>>& path,
                      const std::function<osg::Vec4f(const LevelComponent&)>& colorOf, float width);
    double lowestGeometry() const;

    osg::ref_ptr<osg::Group> root_;
    osg::ref_ptr<osg::Group> obstacles_, robots_, ghosts_, grid_, ribbons_;
    Scene scene_;
    std::shared_ptr<const FiberBundle> full_;
    Level level_;
    std::vector<double> config_;
    std::vector<RobotNodes> robotNodes_;  ///< One per component of level_.
    ShapeNodeFactory factory_;
    double groundZ_ = 0.0;
    osg::BoundingBox frame_;
    bool labelsVisible_ = true;
};

}  // namespace mex
