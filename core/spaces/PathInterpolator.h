#pragma once
/// \file PathInterpolator.h
/// A path parametrised by arc length: the configuration a given fraction of
/// the way along it, interpolated as the level's space interpolates (angles
/// wrap, rotations slerp), so an animation moves at constant speed.

#include <ompl/base/StateSpace.h>

#include <vector>

#include "bundle/Level.h"
#include "scene/Scene.h"
#include "spaces/Path.h"

namespace mex {

/// Arc-length parametrisation of one path on one level: what playback, the
/// view's traces and the screenshot mode all move along.
class PathInterpolator {
  public:
    /// An empty interpolator (at() returns an empty vector).
    PathInterpolator() = default;
    /// Parametrises \p path (configurations of \p level of \p scene); an
    /// empty or malformed path gives an empty interpolator.
    PathInterpolator(const Scene& scene, const Level& level, const Path& path);
    ~PathInterpolator();
    PathInterpolator(PathInterpolator&&) noexcept;
    PathInterpolator& operator=(PathInterpolator&&) noexcept;

    /// Whether there is a path.
    bool empty() const { return path_.empty(); }
    /// Length of the path in the level's metric.
    double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
    /// The path.
    const Path& path() const { return path_; }
    /// Arc-length fraction of every waypoint (0 first, 1 last).
    std::vector<double> waypointFractions() const;
    /// Seconds a playback at 1x should take: a quarter of the space's
    /// largest extent per second, 2 to 12 s.
    double durationHint() const;
    /// The configuration at fraction \p s of the arc length (clamped to [0, 1]).
    std::vector<double> at(double s) const;
    /// The path with configurations interpolated between its waypoints, at
    /// most \p stepFraction of the space's largest extent apart and at most
    /// \p maxSteps per segment: the motion the robots really make.
    Path densified(double stepFraction, int maxSteps) const;

  private:
    ompl::base::StateSpacePtr space_;
    Path path_;
    std::vector<double> cumulative_;  ///< Arc length at each waypoint.
};

}  // namespace mex
