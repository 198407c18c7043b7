#pragma once
/// \file Retiming.h
/// A deformation that changes only when robots move, not where: each robot
/// keeps its own track and is re-timed to move along it at a constant rate.
/// Two minima of one class can differ mostly in timing (one drone a tenth of
/// the path ahead of where it is in the other), which puts their points at
/// equal fractions far apart: straight rungs between them then cut into the
/// obstacle both hug, and they stay outside each other's tube. Re-timed,
/// the tracks line up, and the tube sees how close they are.

#include <ompl/base/SpaceInformation.h>

#include "spaces/LevelContext.h"

namespace mex {

/// \p path at \p count points, with every robot's motion re-timed \p lambda
/// of the way from its own timing to a constant rate along its own track.
/// At lambda 0 this is resample(context, path, count). Point i puts robot c
/// where (1 - lambda) f + lambda i/(count-1) of its track's length lies, f
/// being the fraction it covers by that point of \p path (by arc length).
/// Robots that do not move keep their place. Each robot stays on its track
/// through \p path's waypoints, so where \p path is valid only robot-robot
/// contacts can make a point invalid.
Path retimed(const LevelContext& context, const Path& path, int count, double lambda);

/// Whether \p a and \p b deform into each other through their re-timed
/// versions: each re-timed in four steps, every point of every step valid
/// (LevelContext::isValid; robots keep their tracks, so steps change only how they meet
/// each other), and the two at a constant rate within \p tube of each other
/// or joined by straight rungs (deformable() in \p si). At the rung count of
/// deformable() (at most \p maxPoints points). Symmetric; false for one
/// robot (nothing to re-time against).
bool deformableByRetiming(const LevelContext& context, const Path& a, const Path& b, int maxPoints,
                          double tube, const ompl::base::SpaceInformationPtr& si);

}  // namespace mex
