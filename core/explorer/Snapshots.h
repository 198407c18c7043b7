#pragma once
/// \file Snapshots.h
/// What the explorer hands out for display, in the manner of OMPL's
/// getPlannerData(): value copies of a minimum and of a sparse roadmap that
/// can cross threads while the explorer goes on. A minimum's record is
/// lossless: nodeOf(recordOf(explorer, id)) is the explorer's node.

#include <utility>
#include <vector>

#include "minima/LocalMinimaTree.h"
#include "spaces/Path.h"

namespace mex {

class Explorer;

/// One node of the local-minima tree, as shown and saved by a front end.
struct MinimumRecord {
    int id = 0;                 ///< Node id in the explorer's tree.
    int parent = -1;            ///< Parent id; -1 for the root.
    int level = -1;             ///< Level index (0 = base); -1 for the root.
    int dof = 0;                ///< Degrees of freedom of the level.
    double cost = 0.0;          ///< Path length on its level.
    double timeFound = 0.0;     ///< Seconds of exploration when it was found.
    long samplesWhenFound = 0;  ///< Samples drawn on its level when it was found.
    int expansions = 0;         ///< How often the node was expanded.
    Path path;                  ///< The minimum, start to goal.
    bool invalid = false;       ///< Collides in the current scene (restored after a scene change).
    bool cycling = false;       ///< Robots loop in it (minima/Cycling.h).
    int joined = -1;            ///< MinimumNode::joined: -1 while listed.
};

/// A copy of a sparse roadmap for drawing.
struct RoadmapSnapshot {
    int node = -1;                              ///< Node whose expansion grew it.
    int level = -1;                             ///< Level it lies on.
    std::vector<std::vector<double>> vertices;  ///< Configurations (level layout).
    std::vector<std::pair<int, int>> edges;     ///< Pairs of indices into vertices.
};

/// The record of node \p id of \p explorer's tree. Call from the thread
/// that runs its expansions.
MinimumRecord recordOf(const Explorer& explorer, int id);

/// The tree node \p record stands for (children left empty: the tree
/// rebuilds them from the parents).
MinimumNode nodeOf(const MinimumRecord& record);

/// The sparse roadmap grown under node \p id into \p out; false (and \p out
/// untouched) when the node was never expanded.
bool roadmapOf(const Explorer& explorer, int id, RoadmapSnapshot* out);

}  // namespace mex
