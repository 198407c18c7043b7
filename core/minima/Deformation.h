#pragma once
/// \file Deformation.h
/// Straight-line (visibility) deformation of paths, after Jaillet & Simeon:
/// path a deforms into path b if the two can be matched point to point
/// (monotonically, allowing one to be re-timed against the other) so that
/// every straight segment a(s) -> b(s') between matched points is free.
/// Decided on a fixed discretization (both paths resampled at the same
/// number of points, at most 48), never with a timed sub-planner, so the
/// answer depends on the inputs only.

#include <utility>

#include "spaces/LevelContext.h"

namespace mex {

/// Resamples \p path at \p count points equally spaced in arc length.
Path resample(const LevelContext& context, const Path& path, int count);

/// Number of rungs used for paths \p a and \p b: one per checker resolution
/// step along the longer path, between 8 and 512.
int deformationRungs(const LevelContext& context, const Path& a, const Path& b);

/// The pair \p a, \p b in canonical order (the lexicographically smaller
/// path first), both resampled at the rung count of the tests below (at
/// most \p maxPoints, at least 4): what makes every test exactly symmetric.
std::pair<Path, Path> canonicalResampled(const LevelContext& context, const Path& a, const Path& b,
                                         int maxPoints);

/// Whether \p a deforms into \p b by straight lines. Both must share start
/// and goal. Symmetric: the pair is put in a canonical order first, so
/// deformable(a, b) == deformable(b, a) exactly, also under rounding.
/// \p maxPoints caps the resampling (the roadmap's cheap local tests use few).
/// Paths within \p tube of each other (discrete Frechet distance) count as
/// deformable too: two minima pressed against the same convex obstacle have
/// chords between them that cut into it, so straight rungs alone would call
/// one class two. 0 disables this.
/// Rungs are checked in \p si (context.si() when null).
bool deformable(const LevelContext& context, const Path& a, const Path& b, int maxPoints = 48,
                double tube = 0.0, const ompl::base::SpaceInformationPtr& si = nullptr);

/// Whether \p a deforms into \p b by a chain of rungs that may also step
/// back along either path (one minimum's robots undo a move the other never
/// made), checked in \p si: straight rungs, then staggered ones, which move
/// one robot on its own first (or last) and the others together, all rungs
/// of one chain alike. Straight rungs fail where robots would have to pass
/// through each other on the way from one minimum's timing to the other's:
/// one disk waits in a pocket while the other is in the opposite one, and
/// the deformation must let one of them out first. Tries each robot first
/// and each robot last (2r kinds for r robots, 2 for two). Symmetric, as
/// deformable() is; no tube.
bool deformableStaggered(const LevelContext& context, const Path& a, const Path& b, int maxPoints,
                         const ompl::base::SpaceInformationPtr& si);
/// Whether \p a deforms into \p b through one intermediate path that takes
/// some robots' motions from a and the others' from b (at equal fractions of
/// arc length), both steps by deformable() in \p si. Straight rungs alone
/// fail where the robots of a and b take turns differently: one disk waits
/// in a pocket while the other passes, or the other way round, though both
/// deform into the path in which both step aside. Tries each robot's motion
/// from b with the others' from a, and the other way round (2r paths for r
/// robots), each with the motions from b on their own timing or warped
/// ahead of it or behind by up to a sixteenth of the path (one disk reaches
/// its pocket a little later in b than the other does in a, and the mix of
/// the two on their own timings grazes); false for one robot.
bool deformableThroughMixes(const LevelContext& context, const Path& a, const Path& b,
                            int maxPoints, const ompl::base::SpaceInformationPtr& si);

/// Whether \p a sweeps into \p b through free space along one fixed
/// matching: \p points rungs between the points at equal fractions of their
/// arc lengths, each a valid motion in \p si. Conservative (a re-timing that
/// would succeed is not searched) and cheap: the optimizer's test that a
/// local change keeps a path in its class, where a valid straight shortcut
/// alone may jump across an obstacle into another class.
bool sweepsFree(const LevelContext& context, const Path& a, const Path& b, int points,
                const ompl::base::SpaceInformationPtr& si);

/// Discrete Frechet distance between two paths of equal point counts.
double frechetDistance(const LevelContext& context, const Path& a, const Path& b);

}  // namespace mex
