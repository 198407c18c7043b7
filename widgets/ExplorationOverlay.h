#pragma once
/// \file ExplorationOverlay.h
/// What the explorer adds to the 3D picture: the selected minimum's robots
/// and ribbon, with a dot every tenth of its playback and faint bodies where
/// two robots come closest (so that minima whose ribbons coincide, robots on
/// shared segments, still differ in the picture), its siblings as thinner
/// ribbons in another colour, minima compared with it (each ribbon in a
/// colour of its own, its robots as tinted bodies at the playback's moment),
/// and the sparse roadmap of its level projected to each robot's trace
/// point. It finds the ribbon under a screen point and draws a halo under
/// one (hover and click in the view). No Qt.

#include <osg/Group>
#include <osg/Vec2d>
#include <osg/Vec4f>

#include <functional>
#include <utility>
#include <vector>

#include "SceneGraphBuilder.h"
#include "explorer/Snapshots.h"
#include "spaces/LevelContext.h"
#include "spaces/PathInterpolator.h"

namespace mex {

/// Draws exploration results into a SceneGraphBuilder's graph.
class ExplorationOverlay {
  public:
    /// Sibling ribbon colour (a muted teal).
    static const osg::Vec4f kSiblingColor;
    /// Roadmap edge colour.
    static const osg::Vec4f kRoadmapColor;
    /// Colour of the selected ribbon's time ticks (a dark purple).
    static const osg::Vec4f kTickColor;
    /// Selected ribbon width in pixels.
    static constexpr float kRibbonWidth = 5.0f;
    /// Sibling ribbon width in pixels.
    static constexpr float kSiblingWidth = 2.0f;
    /// Compared ribbon width in pixels.
    static constexpr float kComparedWidth = 3.5f;
    /// Opacity of a compared minimum's robots.
    static constexpr float kComparedAlpha = 0.5f;
    /// Colour of the halo under the ribbon the pointer is on (a light yellow
    /// that no robot, role or compared minimum uses).
    static const osg::Vec4f kHighlightColor;
    /// Halo width in pixels: wider than any ribbon, so it shows around it.
    static constexpr float kHighlightWidth = 11.0f;
    /// Colour of the \p i-th compared minimum (opaque; it cycles after six):
    /// none is the selected ribbon's purple, the siblings' teal or the
    /// default robot colours.
    static osg::Vec4f compareColor(int i);

    /// Overlay on \p builder's graph (which must outlive it).
    explicit ExplorationOverlay(SceneGraphBuilder& builder);
    ~ExplorationOverlay();

    /// Shows \p path on \p level as the selected minimum, \p siblings thinner,
    /// each tagged at its middle with its entry of \p siblingNames (if
    /// given); the robots of \p level stand at the path's start. False if
    /// the level or path does not fit the scene.
    bool showMinimum(const Level& level, const Path& path, const std::vector<Path>& siblings,
                     const std::vector<std::string>& siblingNames = {});
    /// Overlays \p paths, minima of the selected one's level, as ribbons in
    /// compareColor(0), compareColor(1), ... with their robots at the moment
    /// of setMoment(). Empty stops comparing; showMinimum() and clear() do too.
    void setCompared(const std::vector<Path>& paths);
    /// Puts the compared minima's robots at fraction \p s of their playback
    /// (as the selected minimum's robots are put by whoever plays it).
    void setMoment(double s);
    /// Number of compared minima drawn.
    int comparedCount() const { return static_cast<int>(compared_.size()); }

    /// A ribbon under a screen point: which minimum it draws.
    struct RibbonHit {
        /// What the ribbon shows.
        enum class Kind { None, Selected, Sibling, Compared };
        Kind kind = Kind::None;
        Path path;              ///< The minimum's path (empty for None).
        double distance = 0.0;  ///< Pixels from the point to the ribbon.
    };
    /// Where a world point appears on the screen, in pixels.
    using ScreenProjection = std::function<osg::Vec2d(const osg::Vec3d&)>;
    /// The ribbon drawn nearest to \p at on the screen, within \p radius
    /// pixels (None if there is none). On a tie (robots on shared segments
    /// draw one line for several minima) the selected ribbon wins, then the
    /// compared ones, then the siblings in order.
    RibbonHit ribbonAt(const ScreenProjection& toScreen, const osg::Vec2d& at, double radius) const;
    /// Draws a halo under the ribbon of \p path (a minimum shown: the
    /// selected one, a sibling or a compared one); empty removes it, and so
    /// do showMinimum() and clear().
    void setHighlighted(const Path& path);
    /// The minimum with the halo (empty when none).
    const Path& highlighted() const { return highlighted_; }
    /// Removes ribbons and roadmap and puts the full problem's robots at their start.
    void clear();
    /// Draws \p roadmap (on \p level) as points and lines; an empty one removes it.
    void setRoadmap(const Level& level, const RoadmapSnapshot& roadmap);
    /// Shows or hides the selected ribbon.
    void setRibbonVisible(bool visible);
    /// Shows or hides the sibling ribbons.
    void setSiblingsVisible(bool visible);
    /// Shows or hides the roadmap.
    void setRoadmapVisible(bool visible);
    /// Whether the roadmap is drawn and visible.
    bool roadmapShown() const;
    /// The roadmap node (for tests; empty group when none).
    osg::Group* roadmapNode() const { return roadmap_.get(); }

    /// The configuration of \p path (on \p level) at which two of its robots'
    /// trace points come closest, the first such moment; empty with fewer
    /// than two robots.
    static std::vector<double> closestApproach(const Scene& scene, const Level& level,
                                               const Path& path);

  private:
    void redrawRibbons();
    /// Draws the halo under highlighted_ (none when empty) into halo_.
    void drawHalo();
    /// Puts the compared minima's tinted bodies at moment_.
    void placeComparedBodies();

    SceneGraphBuilder& builder_;
    osg::ref_ptr<osg::Group> roadmap_;
    Level level_;
    Path path_;
    std::vector<Path> siblings_;
    std::vector<std::string> siblingNames_;  ///< Empty, or one per sibling.
    std::vector<PathInterpolator> compared_;
    std::vector<osg::Node*> comparedBodies_;  ///< Owned by the builder's ribbons.
    /// The ribbons drawn, with what each shows, in tie order (see ribbonAt).
    std::vector<std::pair<osg::ref_ptr<osg::Node>, RibbonHit>> pickable_;
    Path highlighted_;
    osg::Node* halo_ = nullptr;  ///< Owned by the builder's ribbons.
    double moment_ = 0.0;
    bool ribbonVisible_ = true, siblingsVisible_ = true, roadmapVisible_ = false;
};

}  // namespace mex
