#pragma once
/// \file Comparison.h
/// Where two minima of one level differ, robot by robot: how far apart each
/// robot is in the two (its links, farthest apart) at the same moment of playback (equal fractions
/// of the paths), the largest such distance and when it first grows past a tolerance. What the
/// Compare panel lists next to the minima's costs.

#include <string>
#include <vector>

#include "bundle/Level.h"
#include "scene/Scene.h"
#include "spaces/Path.h"

namespace mex {

/// How one robot moves differently in path b than in path a.
struct RobotDeviation {
    int component = -1;    ///< Index into the level's components.
    std::string robot;     ///< The robot's name.
    double largest = 0.0;  ///< Largest distance between its two root positions (metres).
    double at = 0.0;       ///< Fraction of the paths where that distance is reached.
    double from = -1.0;    ///< First fraction where it exceeds the tolerance; -1 if never.
};

/// Every component of \p level, comparing \p a with \p b at \p samples + 1
/// equal fractions, largest deviation first. \p tolerance (metres) sets
/// RobotDeviation::from. Empty when a path is empty or does not fit \p level.
std::vector<RobotDeviation> compareRobots(const Scene& scene, const Level& level, const Path& a,
                                          const Path& b, double tolerance, int samples = 200);

}  // namespace mex
