#pragma once
/// \file PathOptimizer.h
/// The path optimizer Phi of the paper: minimal length by repeated
/// shortcutting (whole and per robot) and string tightening, run until it
/// stops improving, so its result is (nearly) a fixed point. Every change is
/// local — the old stretch sweeps onto the new one through free space — so a
/// path keeps its class: a minimum is the shortest path of the class its
/// candidate came from, not of whichever class a long shortcut jumps into.

#include <ompl/base/PlannerTerminationCondition.h>

#include <random>

#include "spaces/LevelContext.h"

namespace mex {

/// Minimal-length path optimizer. Deterministic for a given seed.
class PathOptimizer {
  public:
    /// Optimizer for paths on \p context's level.
    explicit PathOptimizer(const LevelContext& context);

    /// Optimizes \p path (valid, start to goal) and returns a path of the
    /// same class with the same end points that is valid at ten times the
    /// checker's resolution, or an empty path if neither the input nor any
    /// of its optimization rounds is. Each robot's parts are straightened
    /// first (straightenParts()), then descents run.
    /// \p seed fixes the random choices; \p ptc stops early (the result is
    /// still valid).
    Path optimize(const Path& path, unsigned long seed,
                  const ompl::base::PlannerTerminationCondition& ptc =
                      ompl::base::plannerNonTerminatingCondition()) const;

    /// Runs optimize() again from \p path's result, with fresh random
    /// choices, until a run gains less than kQuiet (at most kPolishRuns
    /// runs): a single run can stall where its random moves found no
    /// shorter neighbour, and a fresh run then still gains a percent. A
    /// listed minimum is polished, so re-optimizing it gains (nearly)
    /// nothing; candidates that turn out to be known classes are not, which
    /// keeps the cost to one run per candidate. Returns \p path if no run
    /// returns a valid path.
    Path polish(const Path& path, unsigned long seed,
                const ompl::base::PlannerTerminationCondition& ptc =
                    ompl::base::plannerNonTerminatingCondition()) const;

    /// Relative length change below which optimization has converged.
    static constexpr double kConverged = 1e-3;
    /// Relative gain of a fresh run below which polish() stops.
    static constexpr double kQuiet = 5e-4;
    /// Most fresh runs polish() makes.
    static constexpr int kPolishRuns = 4;

  private:
    /// optimize() of \p input; \p straighten: whether straightenParts()
    /// runs first (not for polish(), whose paths are taut already).
    Path optimizeFrom(const Path& input, unsigned long seed,
                      const ompl::base::PlannerTerminationCondition& ptc, bool straighten) const;
    /// Straightens each part (position, rotation, joints) of each robot that
    /// has two or more, stretch by stretch: from each waypoint reached, the
    /// longest stretch that replaceStretch() takes, halving from the rest of
    /// the path. A candidate's needless turns go while the route is loose;
    /// tightened first, a drone that pressed against the trunk at a tilt
    /// kept the tilt, and such out-and-back turns of 0.8-2.6 rad were
    /// listed as minima beside the flat one (the drones' full level).
    void straightenParts(Path& path, const ompl::base::SpaceInformationPtr& si) const;
    /// One descent: rounds of shortcuts, partial shortcuts and tightening,
    /// every motion checked in \p si, until a round gains less than
    /// kConverged. \p rounds, when given, gets each round's path (the last
    /// is \p path's result).
    void descend(Path& path, const ompl::base::SpaceInformationPtr& si, std::mt19937_64& rng,
                 int maxRounds, const ompl::base::PlannerTerminationCondition& ptc,
                 std::vector<Path>* rounds) const;
    /// Replaces a random stretch of \p path by a straight line when that is
    /// shorter, valid, and swept onto freely; returns whether it did.
    bool shortcut(Path& path, std::mt19937_64& rng,
                  const ompl::base::SpaceInformationPtr& si) const;
    /// Shortcuts one robot's motion (or one part of it: its position, its
    /// rotation or its joints) between two waypoints, the others keeping
    /// their timing; returns whether the path got shorter.
    bool partialShortcut(Path& path, std::mt19937_64& rng,
                         const ompl::base::SpaceInformationPtr& si) const;
    /// String tightening: subdivides the path, then moves every waypoint
    /// toward the midpoint of its neighbours while that stays valid and
    /// shortens the path; where that is blocked, random moves around the
    /// half-way point slide the waypoint along the contact, as a projected
    /// gradient would, without needing distances from the checker.
    void tighten(Path& path, const ompl::base::SpaceInformationPtr& si,
                 const ompl::base::PlannerTerminationCondition& ptc, int maxPasses,
                 std::mt19937_64& rng) const;
    /// Moves a random stretch of \p path by a smooth random bump when that
    /// shortens it, stays valid and sweeps freely: a coordinated move of many
    /// waypoints (two robots in contact sliding together) that tightening,
    /// one waypoint at a time, makes only in tiny steps.
    bool bend(Path& path, std::mt19937_64& rng, const ompl::base::SpaceInformationPtr& si) const;
    /// Puts \p sub in place of \p path's stretch from waypoint \p i on (as
    /// many waypoints, the same ends) when it is shorter, valid in \p si and
    /// swept onto freely. \p before is that stretch's length when the
    /// caller has it (negative: computed here).
    bool replaceStretch(Path& path, const Path& sub, size_t i,
                        const ompl::base::SpaceInformationPtr& si, double before = -1.0) const;
    /// Removes waypoints whose neighbours are closer than two check steps.
    void dropRedundant(Path& path, const ompl::base::SpaceInformationPtr& si) const;
    /// \p path blended a little toward \p input until the fine check passes
    /// it; empty if no blend up to a third of the way does.
    Path backOff(const Path& input, const Path& path) const;
    /// Rungs for the sweep test of stretch \p sub (one per four check steps).
    int sweepRungs(const Path& sub) const;

    const LevelContext& context_;
    /// Whether a descent's result that the fine check refuses gets detours
    /// around its contacts (FineDetour.h) before an earlier path is descended
    /// again with fine checks: on planar levels only, whose windings certify
    /// that a detour kept the class and where the fidelity suite's oracle
    /// counts the classes of the minima it gives; off the plane nothing
    /// checks either.
    bool detours_;
};

}  // namespace mex
