#pragma once
/// \file BundleRanking.h
/// Ranks fiber-bundle sequences by a short trial exploration each: the
/// `suggest` command's and the bundle editor's Suggest list.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bench/Benchmark.h"
#include "bundle/BundleCandidates.h"

namespace mex {

/// What a trial exploration of one sequence gave.
struct BundleTrial {
    BundleCandidate candidate;
    bool sceneOwn = false;      ///< One of the scene's own (hand-made) sequences.
    ExplorerRun run;            ///< The trial: root, then the cheapest minimum level by level.
    bool reachedFull = false;   ///< A minimum of the full problem was found.
    int fullMinima = 0;         ///< Minima found on the full level.
    std::uint64_t checks = 0;   ///< Collision checks of the whole trial.
    double secondsToFull = -1;  ///< Seconds until the first full-level minimum; -1 if none.
};

/// Settings of the trials: the same for every sequence, so that they compare.
struct TrialSettings {
    int samples = 1000;  ///< Sample budget of every expansion (the stopping rule is off).
    unsigned seed = 1;   ///< Seed of every trial.
};

/// Runs a trial of every sequence in \p candidates and of the scene's own
/// sequences (marked sceneOwn) and returns them best first: a trial that
/// reaches the full problem before one that does not, then more full-level
/// minima, then fewer collision checks (the work done, which unlike seconds
/// is the same on every machine for a seed and budget). \p progress, if
/// given, hears of each trial as it ends (index, count). When \p cancelled
/// (asked before each trial) says so, the trials run so far are ranked.
std::vector<BundleTrial> rankBundles(std::shared_ptr<const Scene> scene,
                                     const std::vector<BundleCandidate>& candidates,
                                     const TrialSettings& settings,
                                     const std::function<void(int, int)>& progress = {},
                                     const std::function<bool()>& cancelled = {});

}  // namespace mex
