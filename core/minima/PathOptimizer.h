#pragma once
/// \file PathOptimizer.h
/// The path optimizer Phi of the paper: minimal length by repeated
/// shortcutting (OMPL's PathSimplifier plus per-robot partial shortcuts),
/// run until it stops improving, so its result is (nearly) a fixed point.

#include <ompl/base/PlannerTerminationCondition.h>

#include "spaces/LevelContext.h"

namespace mex {

/// Minimal-length path optimizer. Deterministic for a given seed.
class PathOptimizer {
  public:
    /// Optimizer for paths on \p context's level.
    explicit PathOptimizer(const LevelContext& context);

    /// Optimizes \p path (valid, start to goal) and returns a path with the
    /// same end points that is valid at ten times the checker's resolution,
    /// or an empty path if the input itself is not. \p seed fixes the
    /// random choices; \p ptc stops early (the result is still valid).
    Path optimize(const Path& path, unsigned long seed,
                  const ompl::base::PlannerTerminationCondition& ptc =
                      ompl::base::plannerNonTerminatingCondition()) const;

    /// Relative length change below which optimization has converged.
    static constexpr double kConverged = 1e-3;

  private:
    /// Shortcuts one robot's motion between two waypoints, the others keeping
    /// their timing; returns whether the path got shorter.
    bool partialShortcut(Path& path, std::mt19937_64& rng) const;

    /// String tightening: subdivides the path, then moves every waypoint
    /// toward the midpoint of its neighbours while that stays valid and
    /// shortens the path. Deterministic; converges to a locally shortest path
    /// where random shortcuts stall near the optimum.
    void tighten(Path& path, const ompl::base::SpaceInformationPtr& si,
                 const ompl::base::PlannerTerminationCondition& ptc, int maxPasses = 25) const;
    /// Makes \p path valid at ten times the checker's resolution (backing off
    /// toward \p input where it grazes an obstacle); empty if that fails.
    Path certify(const Path& input, Path path,
                 const ompl::base::PlannerTerminationCondition& ptc) const;

    const LevelContext& context_;
};

}  // namespace mex
