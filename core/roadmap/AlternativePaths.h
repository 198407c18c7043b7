#pragma once
/// \file AlternativePaths.h
/// Candidate start-goal routes through a sparse roadmap, in an order that
/// reaches distinct classes early: first the shortest route through each
/// edge (a via-edge alternative, as alternative-route planners use), cheapest
/// first, admitted only where it shares at most a set fraction of its length
/// with each route already given; then Yen's k-shortest simple paths.
///
/// Why not Yen's alone: its next paths are the cheapest variants of the
/// routes it has, so a route around an obstacle beside a free straight line
/// may come only after dozens of near-copies of that line. Every useful
/// cycle of the sparse roadmap holds an edge whose via-edge route goes
/// around it.

#include <set>
#include <vector>

#include "roadmap/KShortestPaths.h"
#include "roadmap/Roadmap.h"

namespace mex {

/// Lazily produces candidate routes s -> t, each once.
class AlternativePaths {
  public:
    /// Routes from \p s to \p t in \p graph (which must not change meanwhile).
    /// A via-edge route sharing more than \p sharing of its length with one
    /// already produced is skipped (it comes later from Yen's, if at all).
    AlternativePaths(const Roadmap& graph, int s, int t, double sharing = 0.8);
    /// The next route, or empty when there are no more.
    std::vector<int> next();

  private:
    using EdgeSet = std::set<std::pair<int, int>>;
    /// The edges of \p route, each as (smaller id, larger id).
    static EdgeSet edgesOf(const std::vector<int>& route);
    /// Fraction of \p p's length on edges in \p edges.
    double sharedFraction(const std::vector<int>& p, const EdgeSet& edges) const;

    const Roadmap& g_;
    std::vector<std::vector<int>> via_;  ///< Via-edge routes, cheapest first.
    size_t nextVia_ = 0;
    double sharing_;
    KShortestPaths yen_;
    std::vector<EdgeSet> given_;  ///< Edges of the via-edge routes given so far.
    std::set<std::vector<int>> seen_;
};

}  // namespace mex
