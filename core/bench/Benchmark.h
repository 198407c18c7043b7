#pragma once
/// \file Benchmark.h
/// Runs of the explorer and of the baselines it is compared against, with
/// the numbers `motion-explorer-cli bench` reports.

#include <memory>
#include <string>
#include <vector>

#include "bench/ClassCount.h"
#include "bundle/FiberBundle.h"
#include "explorer/CpuClock.h"
#include "scene/Scene.h"
#include "spaces/LevelContext.h"
#include "spaces/Path.h"

namespace mex {

/// What one level contributed to an automatic exploration.
struct LevelStats {
    int level = 0;   ///< 0-based level index.
    int dof = 0;     ///< Its degrees of freedom.
    int minima = 0;  ///< Minima found under the expanded node.
    /// Distinct non-cycling classes among them as the fidelity oracle names
    /// them (ClassCount: windingClass(), split further by the scenes' own
    /// oracles where those apply); -1 where the level is not planar.
    int classes = -1;
    /// Listed minima that the explorer's own class test (KnownClasses),
    /// applied to the paths as the expansion left them, joins to one listed
    /// before them: minima that came apart and then converged, which
    /// nothing merges once both are listed. 0 where the tree is free of
    /// duplicates by its own measure; unlike `classes`, on every level.
    int ownJoined = 0;
    int expected = -1;             ///< Count the scene declares; -1 if none.
    double timeToFirst = -1.0;     ///< Seconds from the expansion's start; -1 if none found.
    double timeToExpected = -1.0;  ///< Seconds until `expected` minima; -1 if not reached.
    /// The oracle classes (ClassCount's names) listed when the expected
    /// count was reached: what a baseline must find to reach the same
    /// classes (BaselineRun::timeToOurClasses). Empty where the count was
    /// not reached or no oracle applies.
    std::vector<std::string> expectedClasses;
    double seconds = 0.0;             ///< Duration of the expansion.
    double cpuSeconds = 0.0;          ///< Process CPU time during it (all threads).
    double samplingSeconds = 0.0;     ///< Of its wall time, growing the roadmaps.
    double samplingCpuSeconds = 0.0;  ///< Process CPU time while growing them.
    long samples = 0;                 ///< Samples drawn.
    long samplesToFirst = -1;         ///< Samples drawn when the first was found; -1 if none.
    int denseVertices = 0, sparseVertices = 0, sparseEdges = 0;
    std::uint64_t collisionChecks = 0;
    double bestCost = 0.0;                                ///< Cheapest minimum found.
    std::vector<std::pair<double, int>> minimaOverTime;   ///< (seconds, minima so far).
    std::vector<std::pair<double, double>> costOverTime;  ///< (seconds, best cost so far).
    std::string status;                                   ///< The expansion's status name.
};

/// One automatic exploration (root, then the cheapest minimum level by level).
struct ExplorerRun {
    unsigned seed = 0;
    double seconds = 0.0;  ///< All levels together.
    /// The watchdog stopped an expansion (a hang, whatever it had listed).
    bool hung = false;
    std::vector<LevelStats> levels;
};

/// One baseline run on the full problem.
struct BaselineRun {
    unsigned seed = 0;
    int distinctMinima = 0;        ///< Distinct minima kept.
    int classes = -1;              ///< Their oracle classes, as LevelStats::classes.
    int solutions = 0;             ///< Solutions found before de-duplication.
    double timeToExpected = -1.0;  ///< Seconds until the expected count; -1 if not reached.
    /// Seconds until its minima hold every class the explorer's full level
    /// held at its expected count (LevelStats::expectedClasses), by the
    /// fidelity oracle; -1 if not reached or not known (set by the caller
    /// from timeToClasses()). The expected count alone can be reached with
    /// other classes: the three spheres' full level expects the 2 classes
    /// under one base minimum, and the full problem has 4 plain ones.
    double timeToOurClasses = -1.0;
    double seconds = 0.0;  ///< Time spent.
    std::vector<std::pair<double, int>> minimaOverTime;
    /// (seconds, oracle class) of each class as it was first found.
    std::vector<std::pair<double, std::string>> classesOverTime;
};

/// Seconds until \p run had found every class of \p classes (oracle names,
/// as LevelStats::expectedClasses); -1 when \p classes is empty or the run
/// did not find them all.
double timeToClasses(const BaselineRun& run, const std::vector<std::string>& classes);

/// Automatic exploration of \p bundle with \p params and \p seed. With
/// \p watchdogSeconds > 0 the run is cancelled once it has taken that long
/// in all, and marked hung.
ExplorerRun runExplorer(std::shared_ptr<const Scene> scene, const BundleSpec& bundle,
                        ExplorerParams params, unsigned seed, double watchdogSeconds = 0.0);

/// Baseline A: OMPL's RRTConnect restarted for \p seconds on the full problem;
/// each solution optimized by our optimizer and kept unless it deforms into
/// one already kept. \p expected is the full level's count (or -1).
BaselineRun runRrtRestarts(std::shared_ptr<const Scene> scene, const ExplorerParams& params,
                           unsigned seed, double seconds, int expected);

/// Baseline B: the explorer on the trivial bundle (the full problem only),
/// the root expanded again and again for \p seconds; \p expected counted
/// in oracle classes where the oracle applies, as runExplorer() does.
BaselineRun runSingleLevel(std::shared_ptr<const Scene> scene, ExplorerParams params, unsigned seed,
                           double seconds, int expected);

/// How many of \p paths (minima of one parent on \p context's level, in the
/// order listed) the explorer's own class test joins to one before them
/// (LevelStats::ownJoined).
int joinedByOwnTest(const Scene& scene, const LevelContext& context,
                    const std::vector<Path>& paths);

/// Validity checks per second through our checker, against the same
/// configurations checked as raw FCL calls, for the full level of \p scene.
struct CollisionThroughput {
    double checkerPerSecond = 0.0;  ///< Our CollisionChecker::isValid().
    double fclPerSecond = 0.0;      ///< fcl::collide() on every pair, no fast paths.
    long checks = 0;                ///< Configurations checked by each.
    bool agree = true;              ///< Both gave the same answers.
    int pairs = 0;                  ///< Shape pairs per configuration.
};

/// Measures CollisionThroughput on \p configs uniform configurations.
CollisionThroughput measureCollision(const Scene& scene, long configs, unsigned seed);

}  // namespace mex
