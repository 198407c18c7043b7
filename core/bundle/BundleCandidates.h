#pragma once
/// \file BundleCandidates.h
/// Fiber-bundle sequences proposed from a scene's structure, for the user who
/// does not want to hand-make one (the paper names hand-made sequences as its
/// own limitation). Ranking them by trial explorations is bench/BundleRanking.h.

#include <string>
#include <vector>

#include "scene/Scene.h"

namespace mex {

/// One proposed sequence and how it was made.
struct BundleCandidate {
    BundleSpec bundle;   ///< Base level first, the full problem last; named after its recipe.
    std::string recipe;  ///< How it was made, in words ("proxies added one at a time, ...").
};

/// The coarsest stand-in of robot \p robot that a sequence can start it with:
/// a rigid body or a mobile base as its largest inscribed sphere in R2 / R3
/// (`SE2 -> R2`, `SE3 -> R3`, `SE2xRn -> R2`, `SE3xRn -> R3`), a chain of more
/// than three joints as its first three; false for robots already minimal
/// (points and disks in R2 / R3, segments, short chains).
bool coarsestProxy(const Scene& scene, int robot, ComponentSpec* out);

/// Orders in which robots can be added, each with its name: as listed, by
/// size (largest first: it constrains the others most) and by interaction
/// (robots whose straight start-goal sweeps come closest to the most others
/// first). Orders that coincide are given once.
std::vector<std::pair<std::string, std::vector<int>>> robotOrders(const Scene& scene);

/// Admissible sequences for \p scene: for every robot order, proxies added
/// one at a time then lifted together; robots added one at a time in full;
/// all proxies at once then the full problem; all proxies, lifted one robot
/// at a time; for a mobile manipulator alone, its disk, then its base, then
/// all of it. Each passes validateBundle(), the rule the bundle editor uses;
/// \p rejected (if given) counts those that did not. Sequences with the same
/// levels are given once, and none equals one the scene already has.
std::vector<BundleCandidate> suggestBundles(const Scene& scene, int* rejected = nullptr);

}  // namespace mex
