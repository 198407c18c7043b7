#pragma once
/// \file Pulling.h
/// Deformation of one path into another by pulling it there step by step,
/// robots that would touch pushed apart on the way. The straight-rung tests
/// of Deformation.h move every robot along a straight line at once, so they
/// cannot carry one pair around another: three disks that pass each other
/// pair after pair, and the same three passing nearly at once, are one class
/// (the braid relation s1 s2 s1 = s2 s1 s2), yet every straight rung between
/// them, staggered or through a mix, has a pair of disks touching.

#include "spaces/LevelContext.h"

namespace mex {

/// Whether every robot of the level translates only (an R2 or R3 space) and
/// is one rigid body: the robots that pulling can push apart.
bool pullable(const Level& level);

/// Whether \p a deforms into \p b by pulling: a chain of paths from one to
/// the other, each waypoint moved a step towards its match on the other
/// path. A step may move every robot or only some (the others wait), along
/// every axis or one (a disk at a wall's corner slides past it), and robots
/// closer than their bounding radii are pushed apart along the line between
/// their centres (evenly, or the one at a wall left in place); the valid
/// step nearest the match is taken, and a waypoint with none keeps its
/// place this round. Every path of the chain is checked as a path and every
/// step of every waypoint as a motion, in \p si, and the last path joins
/// the other by straight same-time rungs: a homotopy in the sense of
/// deformable(), wherever the steps take it. False where the chain stops getting closer, or after a
/// bounded number of steps; false unless pullable(). Tries a into b and b
/// into a; symmetric, as deformable() is.
bool deformableByPulling(const LevelContext& context, const Path& a, const Path& b, int maxPoints,
                         const ompl::base::SpaceInformationPtr& si);

}  // namespace mex
