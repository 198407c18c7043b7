#pragma once
/// \file LiftedRoute.h
/// The selected minimum of level k-1 lifted onto level k: its waypoints with
/// a fiber that runs straight from the start's to the goal's (the drones
/// flat, a robot that the level adds on its straight start-goal line). Most
/// of it is often valid; only where the lower level's simplified robots
/// pass closer than the full ones can (a drone's sphere hugging the trunk)
/// does it collide. An early search (Explorer::treeRoute) keeps the valid
/// ends and lets tree searches repair the stretch between them, toward
/// targets about that stretch: a route that follows the minimum closely and
/// turns no more than the lift does, where tree searches toward targets with
/// uniform fibers wandered (the drones' full level: routes of 7.8-8.8 for a
/// minimum of 3.5, whose optimization took 30-47 ms).

#include <vector>

#include "bundle/FiberBundle.h"
#include "spaces/ConfigurationSampler.h"
#include "spaces/LevelContext.h"

namespace mex {

/// A minimum lifted onto the next level, with its valid ends.
class LiftedRoute {
  public:
    /// Lifts \p minimum (a path on \p base, level \p k-1 of \p bundle) onto
    /// \p top (level \p k), its waypoints at most half \p step apart on the
    /// base level, start and goal those of \p top's level. Checks its
    /// waypoints and motions in \p top's resolution from either end until
    /// the first that fails.
    LiftedRoute(const FiberBundle& bundle, int k, const LevelContext& base, const LevelContext& top,
                const Path& minimum, double step);

    /// Whether every waypoint and motion of the lift is valid.
    bool valid() const { return prefixEnd_ + 1 >= path_.size(); }
    /// The lifted waypoints, start to goal.
    const Path& path() const { return path_; }
    /// The valid stretch from the start, its first waypoint after the
    /// start: a chain for the tree grown from the start.
    Path prefix() const;
    /// The valid stretch to the goal, from the waypoint before the goal
    /// backward: a chain for the tree grown from the goal.
    Path suffix() const;
    /// Draws into \p x a target about the stretch between the valid ends: a
    /// base configuration along the minimum there, spread by a normal of
    /// standard deviation \p spread in all, lifted with the straight fiber
    /// blended toward a uniform one by a share drawn from [0, kFiberSpread].
    /// False when the base configuration collides.
    bool sampleGap(Rng& rng, double spread, std::vector<double>& x) const;

    /// Largest share by which a target's fiber leaves the straight fiber:
    /// enough to turn a drone edge-on or lift an arm clear, little enough
    /// that the route keeps the lift's orientation elsewhere.
    static constexpr double kFiberSpread = 0.25;

  private:
    const FiberBundle& bundle_;
    int k_;
    const LevelContext& base_;
    const LevelContext& top_;
    Path minimum_;            ///< The minimum resampled, one point per lifted waypoint.
    Path path_;               ///< Its lift.
    size_t prefixEnd_ = 0;    ///< Last waypoint of the valid stretch from the start.
    size_t suffixBegin_ = 0;  ///< First waypoint of the valid stretch to the goal.
};

}  // namespace mex
