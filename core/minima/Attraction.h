#pragma once
/// \file Attraction.h
/// A deformation found by search rather than tried along one family: path
/// a is pulled toward path b by local moves, each of which sweeps a stretch
/// of it through free space (as the optimizer's moves do), until a rung
/// test of Deformation.h joins it to b. Straight and staggered rungs try one
/// family of intermediate paths; where every path of that family collides
/// (two disks in a corridor with two pockets, a dance between the pockets
/// against one disk waiting in one; three disks in a square that must give
/// way to each other in turn), the search walks around the collisions. A
/// success is a certificate that the two paths are one class; a failure
/// proves nothing.

#include "spaces/LevelContext.h"

namespace mex {

/// Most moves of the explorer's search for a deformation that joins a
/// would-be new minimum to a listed class of its windings: the corridor's
/// dance needs about 60, the Bhattacharya square's disks 1000 to 5000.
constexpr int kAttractionMoves = 6000;
/// Moves in a row that bring a no closer to b (by 1 % of the closest
/// distance so far) after which the search gives up: paths of two classes
/// stop closing in long before kAttractionMoves.
constexpr int kAttractionStall = 500;

/// Whether \p a deforms into \p b by a search of at most \p moves local
/// moves (fewer when kAttractionStall moves in a row bring it no closer).
/// Each move displaces a window of a's points (all robots or one) toward
/// b's matching points, at equal fractions of arc length, with some random
/// spread; it is kept when the new stretch is valid, every point's own move
/// is a valid motion, and the summed squared distance to b drops, or rises
/// by less than an annealing temperature that falls to zero: a robot may
/// have to step aside before it can close in. Every few kept moves,
/// staggered rungs and mixes (Deformation.h, in \p rungSi) try to join the
/// moved path to b. Moves are checked in context.si(). Deterministic for a
/// given \p seed.
bool deformableByAttraction(const LevelContext& context, const Path& a, const Path& b, int moves,
                            unsigned long seed, const ompl::base::SpaceInformationPtr& rungSi);

}  // namespace mex
