/// \file PathOptimizerTightening.cpp
/// PathOptimizer's string tightening and the removal of redundant
/// waypoints: the moves of one waypoint at a time, apart from
/// PathOptimizer.cpp's moves of stretches (shortcuts, bends) and the
/// descent that runs them all.
#include <algorithm>
#include <cmath>

#include "minima/PathOptimizer.h"

namespace ob = ompl::base;

namespace mex {

void PathOptimizer::dropRedundant(Path& path, const ob::SpaceInformationPtr& si) const {
    // Waypoints a fine step from both neighbours whose removal keeps the path
    // valid: the sweep is a thin triangle, too small to hold an obstacle.
    const double step = 2.0 * context_.si()->getStateSpace()->getLongestValidSegmentLength();
    for (size_t i = 1; i + 1 < path.size();) {
        if (context_.distance(path[i - 1], path[i + 1]) < step &&
            context_.checkBetween(path[i - 1], path[i + 1], si))
            path.erase(path.begin() + static_cast<long>(i));
        else
            ++i;
    }
}

void PathOptimizer::tighten(Path& path, const ob::SpaceInformationPtr& si,
                            const ob::PlannerTerminationCondition& ptc, int maxPasses,
                            std::mt19937_64& rng) const {
    const double length = context_.length(path);
    if (path.size() < 2 || length <= 0.0)
        return;
    const double step = std::max(
        length / 48.0, 2.0 * context_.si()->getStateSpace()->getLongestValidSegmentLength());
    Path fine{path.front()};
    for (size_t i = 1; i < path.size(); ++i) {
        const int n = std::max(
            1, static_cast<int>(std::ceil(context_.distance(path[i - 1], path[i]) / step)));
        // A motion that grazes an obstacle passes its check at the points the
        // check looks at; its pieces are looked at elsewhere and may not
        // pass. Such a motion stays whole.
        Path pieces;
        bool valid = true;
        for (int k = 1; k <= n && valid; ++k) {
            pieces.push_back(k == n ? path[i]
                                    : context_.interpolate(path[i - 1], path[i], double(k) / n));
            valid = n == 1 ||
                    context_.checkMotion(k == 1 ? path[i - 1] : pieces[k - 2], pieces.back(), si);
        }
        if (valid)
            fine.insert(fine.end(), pieces.begin(), pieces.end());
        else
            fine.push_back(path[i]);
    }
    std::normal_distribution<double> gauss(0.0, 1.0);
    // A waypoint whose fixed moves (the first three below) all failed fails
    // them again while neither it nor a neighbour moves: it then gets only
    // the random moves, which draw what they drew before, so the result is
    // the same. lastMove[k] numbers waypoint k's latest move, stuck[k] the
    // moves made when its fixed ones last failed (-1: not yet).
    long moves = 0;
    std::vector<long> lastMove(fine.size(), 0), stuck(fine.size(), -1);
    for (int pass = 0; pass < maxPasses && !ptc; ++pass) {
        bool moved = false;
        for (size_t i = 1; i + 1 < fine.size(); ++i) {
            const double before =
                context_.distance(fine[i - 1], fine[i]) + context_.distance(fine[i], fine[i + 1]);
            if (before - context_.distance(fine[i - 1], fine[i + 1]) <= 1e-9 * length)
                continue;  // straight already
            const auto mid = context_.interpolate(fine[i - 1], fine[i + 1], 0.5);
            const auto half = context_.interpolate(fine[i], mid, 0.5);
            const double spread =
                context_.distance(fine[i], mid) / std::sqrt(double(fine[i].size()));
            // The midpoint, then part way, then three random moves about the
            // half-way point: where a contact blocks the way to the midpoint,
            // those slide the corner along it.
            const bool fixedFail = stuck[i] >= 0 && lastMove[i - 1] <= stuck[i] &&
                                   lastMove[i] <= stuck[i] && lastMove[i + 1] <= stuck[i];
            for (int attempt = fixedFail ? 3 : 0; attempt < 6; ++attempt) {
                if (attempt == 3)
                    stuck[i] = moves;
                std::vector<double> cand = attempt == 0   ? mid
                                           : attempt == 2 ? context_.interpolate(fine[i], mid, 0.25)
                                                          : half;
                if (attempt >= 3) {
                    for (double& v : cand)
                        v += spread * gauss(rng);
                    context_.sampler().normalize(cand.data());
                }
                const double after =
                    context_.distance(fine[i - 1], cand) + context_.distance(cand, fine[i + 1]);
                if (after >= before - 1e-9 * length)
                    continue;
                // The move itself must be free too, or a thin obstacle could
                // pass between the old and the new corner. The waypoints are
                // valid, so the motions' ends need no check.
                if (context_.isValid(cand) && context_.checkBetween(fine[i - 1], cand, si) &&
                    context_.checkBetween(cand, fine[i + 1], si) &&
                    context_.checkBetween(fine[i], cand, si)) {
                    fine[i] = std::move(cand);
                    lastMove[i] = ++moves;
                    // Only a real gain earns another pass: creeping moves cost
                    // checks and change nothing that matters.
                    moved = moved || before - after > 1e-5 * length;
                    break;
                }
            }
        }
        if (!moved)
            break;
    }
    path = std::move(fine);
}

}  // namespace mex
