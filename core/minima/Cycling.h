#pragma once
/// \file Cycling.h
/// Cycling minima (the paper's own limitation, section 6): locally optimal
/// paths in which robots loop — a pair of robots winding about each other
/// by a full turn or more, or a robot looping about an obstacle. They are
/// real minima of real classes, but not ways a user means by "how can this
/// be solved", so the explorer hides them unless asked to show them.
///
/// Decided for robots that move in the plane (R1-line, R2, SE2, SE2xRn):
/// their positions give exact winding angles. Elsewhere nothing cycles.

#include <cmath>

#include "bundle/Level.h"
#include "scene/Scene.h"
#include "spaces/LevelContext.h"

namespace mex {

/// Winding (radians) beyond which a pair of robots, or a robot about an
/// obstacle, loops.
constexpr double kCyclingWinding = 1.75 * M_PI;

/// Whether \p path on \p context's level loops: some pair of planar robots
/// turns about each other by more than 1.75 pi (a swap takes pi, a loop
/// about each other 2 pi, a swap with a loop 3 pi), or a planar robot turns
/// about an obstacle's centre by as much.
bool cycles(const Scene& scene, const LevelContext& context, const Path& path);

}  // namespace mex
