#pragma once
/// \file FineDetour.h
/// Repairs an optimized path that passes its motion checks at the checker's
/// resolution and fails them at the fine one. A descent with coarse checks
/// ends taut against the obstacles, and its straight motions graze them
/// between the points the coarse check looks at; descending again with fine
/// checks from a path the fine check passes (the input, often) cost more
/// than the first descent (the tee's full level: 0.07 to 0.14 s a candidate,
/// two thirds of it the second descent). A grazed contact is a dent a
/// fraction of a check step deep, so a waypoint a fraction of a step off
/// the motion mostly clears it, at a cost in length of the order of a step
/// squared.

#include <random>

#include "spaces/LevelContext.h"

namespace mex {

/// Gives every motion of \p path that the fine check (fineSi()) refuses
/// waypoints that detour around its contacts, each within a few coarse check
/// steps of the motion, so the path keeps its class: no obstacle thin
/// enough to fit between a motion and its detour is seen at the checker's
/// resolution. Returns false, with \p path part way repaired, when some
/// contact has no such detour (the caller then descends with fine checks).
/// \p rng draws the detours' waypoints.
bool detourFineContacts(const LevelContext& context, Path& path, std::mt19937_64& rng);

}  // namespace mex
