#pragma once
/// \file FineDetour.h
/// Repairs an optimized path that passes its motion checks at the checker's
/// resolution and fails them at the fine one. A descent with coarse checks
/// ends taut against the obstacles, and its straight motions graze them
/// between the points the coarse check looks at; descending again with fine
/// checks from a path the fine check passes (often the input) costs more
/// than the first descent. A grazed contact is a dent a fraction of a check
/// step deep, so a waypoint a fraction of a step off the motion mostly
/// clears it, at a cost in length of the order of a step squared.

#include <ompl/base/PlannerTerminationCondition.h>

#include <random>

#include "spaces/LevelContext.h"

namespace mex {

/// Gives every motion of \p path that the fine check (fineSi()) refuses
/// waypoints that detour around its contacts, each within a few coarse
/// check steps of the contact. Local, but not certified: an obstacle a few
/// steps wide can lie between a motion and its detour, so the caller
/// compares the classes (PathOptimizer, by the windings of planar levels).
/// Returns false, with \p path part way repaired, when a motion is refused
/// by the coarse check too, when some contact has no such detour, or when
/// \p ptc stops it. \p rng draws the detours' waypoints.
bool detourFineContacts(const LevelContext& context, Path& path, std::mt19937_64& rng,
                        const ompl::base::PlannerTerminationCondition& ptc);

}  // namespace mex
