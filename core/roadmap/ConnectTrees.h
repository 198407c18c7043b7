#pragma once
/// \file ConnectTrees.h
/// A bidirectional tree search between two configurations of one level
/// (RRT-Connect, Kuffner & LaValle 2000) that draws its targets from the
/// caller's sampler and keeps its trees between calls. A roadmap crosses a
/// narrow passage only once samples land in it (the Solovey tee's full
/// level joined start and goal after 3449 to 13513 samples with seeds 1 to
/// 5), where two trees grow into it from either side; the explorer grows
/// them while its roadmap has not joined start and goal
/// (Explorer::connectByTrees).

#include <ompl/base/PlannerTerminationCondition.h>

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "spaces/LevelContext.h"

namespace mex {

/// Draws a target configuration into its argument (valid or not); false
/// when it drew none.
using TargetSampler = std::function<bool(std::vector<double>&)>;

/// Two trees, one grown from a start and one from a goal configuration.
class ConnectTrees {
  public:
    /// Trees on \p context's level rooted at \p start and \p goal (both
    /// valid), grown by steps of at most \p range.
    ConnectTrees(const LevelContext& context, const std::vector<double>& start,
                 const std::vector<double>& goal, double range);
    ~ConnectTrees();
    ConnectTrees(const ConnectTrees&) = delete;
    ConnectTrees& operator=(const ConnectTrees&) = delete;

    /// Grows the trees toward \p targets more targets drawn by \p sample
    /// (fewer when \p ptc stops it, between targets). Returns the path from
    /// start to goal once the trees meet, straightened: valid waypoints,
    /// each motion at most the range long and passed by
    /// context.checkMotion(); empty until then. Depends on the sampler's
    /// draws only: the same draws give the same path, in one call or in
    /// many.
    Path grow(const TargetSampler& sample, long targets,
              const ompl::base::PlannerTerminationCondition& ptc);
    /// Adds \p chain (valid waypoints joined by valid motions, its first
    /// waypoint following the root) to the tree from start, or from goal.
    void addChain(bool fromStart, const Path& chain);
    /// Targets drawn so far, over all calls.
    long targets() const { return targets_; }
    /// Vertices of the tree from start and of the tree from goal.
    std::array<int, 2> vertices() const;

  private:
    struct Tree;
    enum class Grown { Trapped, Advanced, Reached };
    /// One step of at most the range from \p tree's vertex nearest to
    /// \p target toward it; \p at gets the vertex that the step ends on.
    Grown extend(Tree& tree, const std::vector<double>& target, int& at);
    /// Whether the straight motion \p a -> \p b, cut into the fewest steps
    /// of at most the range, has valid cut points and steps; \p out gets
    /// the steps' ends (b last), \p a valid.
    bool steps(const std::vector<double>& a, const std::vector<double>& b, Path& out) const;
    /// \p path with stretches replaced by straight motions in valid steps
    /// (steps()). The trees' branches wander wherever their uniform targets
    /// pulled them, and joined to the roadmap as they are, their detours
    /// became its routes.
    Path straightened(const Path& path) const;

    const LevelContext& context_;
    double range_;
    std::unique_ptr<Tree> fromStart_, fromGoal_;
    bool startGrows_ = true;  ///< Which tree the next target is for.
    long targets_ = 0;
};

}  // namespace mex
