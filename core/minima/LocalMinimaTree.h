#pragma once
/// \file LocalMinimaTree.h
/// The local-minima tree of the paper (section 3.3): a root, then per level
/// the minima found, each a child of the minimum on the level below that it
/// projects onto.

#include <string>
#include <vector>

#include "spaces/LevelContext.h"

namespace mex {

/// One node of the tree. The root has level -1 and no path.
struct MinimumNode {
    int id = 0;
    int parent = -1;            ///< Parent id; -1 for the root.
    int level = -1;             ///< Level index (0 = base); -1 for the root.
    double cost = 0.0;          ///< Path length on its level.
    double timeFound = 0.0;     ///< Seconds of exploration when it was found.
    long samplesWhenFound = 0;  ///< Samples drawn on its level when it was found.
    Path path;                  ///< The minimum, start to goal, on its level.
    std::vector<int> children;  ///< Child ids in the order found.
    int expansions = 0;         ///< How often this node was expanded.
    bool invalid = false;       ///< Collides in the current scene (restored after a scene change).
    bool cycling = false;       ///< Robots loop in it (listed only when asked for).
    /// -1 while listed. Else the id of the minimum this one was found to
    /// be of the class of after it was listed (their paths met as they
    /// shortened): it is out of its parent's children, kept only so that
    /// ids stay indices and front ends that were told of it can drop it.
    int joined = -1;
};

/// The tree; node ids are indices and never change (a minimum taken out
/// keeps its slot).
class LocalMinimaTree {
  public:
    LocalMinimaTree();
    /// A tree made of \p nodes (root first, ids = indices, children filled in).
    explicit LocalMinimaTree(std::vector<MinimumNode> nodes);
    /// Adds a minimum under \p parent; returns its id.
    int add(int parent, int level, Path path, double cost, double timeFound, long samples);
    /// Takes minimum \p id out of its parent's children as one of the class
    /// of its sibling \p into (MinimumNode::joined). It must be a leaf that
    /// was never expanded: no minimum projects onto it.
    void takeOut(int id, int into);
    /// The node with id \p id.
    const MinimumNode& node(int id) const { return nodes_.at(id); }
    /// Mutable access for bookkeeping (expansion counts).
    MinimumNode& node(int id) { return nodes_.at(id); }
    /// All nodes, root first.
    const std::vector<MinimumNode>& nodes() const { return nodes_; }
    /// Number of nodes including the root.
    int size() const { return static_cast<int>(nodes_.size()); }
    /// Ids of the minima listed on \p level (none taken out).
    std::vector<int> onLevel(int level) const;
    /// Follows child indices from the root ("0/1" = second child of the first child); -1 if
    /// invalid.
    int select(const std::vector<int>& childIndices) const;
    /// The cheapest child of \p id, or -1.
    int cheapestChild(int id) const;
    /// Indented text listing (level, cost, time found) of the whole tree.
    std::string format() const;

  private:
    std::vector<MinimumNode> nodes_;
};

}  // namespace mex
