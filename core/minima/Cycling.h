#pragma once
/// \file Cycling.h
/// Cycling minima (the paper's own limitation, section 6): locally optimal
/// paths in which robots loop — a pair of robots winding about each other
/// by a full turn or more, a robot looping about an obstacle, or a robot
/// turning a full turn about itself. They are real minima of real classes,
/// but not ways a user means by "how can this be solved", so the explorer
/// hides them unless asked to show them.
///
/// Windings are decided for robots that move in the plane (R1-line, R2,
/// SE2, SE2xRn): their positions give exact winding angles. Turns about
/// itself for every robot whose pose rotates (SE2, SE3 and their chains)
/// and for chains of continuous joints.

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
/// about each other 2 pi, a swap with a loop 3 pi), a planar robot turns
/// about an obstacle's centre by as much, or some robot turns about itself
/// (turnsAboutItself).
bool cycles(const Scene& scene, const LevelContext& context, const Path& path);

/// Whether component \p c of a level turns a full turn about itself along
/// \p path (that level's flat layout): a planar rotation (an SE2 yaw, a
/// continuous joint) whose net turn exceeds kCyclingWinding, or a spatial
/// one (an SE3 quaternion) that, followed continuously and closed by the
/// shortest rotation back to the start, ends on the negative of the
/// start's quaternion, after turning more than kCyclingWinding in all. The latter is a loop of the
/// rotations that no deformation undoes (the drones' full level: a drone flipping once about any
/// axis on its way round the tree, 2 pi longer than the same way unturned), where turning back and
/// forth, or the long way to a goal turned from the start, turns less.
bool turnsAboutItself(const LevelComponent& c, const Path& path);

}  // namespace mex
