#pragma once
/// \file WindingRoutes.h
/// Candidate routes through a roadmap of a level whose robots move in the
/// plane: the shortest route of each combination of winding numbers that
/// the roadmap offers (pairwise windings of the robots, windings of each
/// robot about each obstacle: the invariant entries of minima/Winding.h).
/// This is the H-signature-augmented graph search of Bhattacharya, Kumar
/// and Likhachev (homotopy classes in 2D): a state is a vertex and how many
/// whole turns each entry has made beyond a reference route to it.
///
/// Why: routes of two signatures are certainly of two classes, so each of
/// these is a distinct candidate. Yen's enumeration, by contrast, lists the
/// cheapest variants of the routes it has; with four disks it gave 14000
/// routes, nearly all variants of classes already listed, before two of the
/// 24 passing orders that the roadmap held.

#include <limits>
#include <vector>

#include "roadmap/Roadmap.h"
#include "scene/Scene.h"

namespace mex {

/// One shortest route per winding signature, computed on construction.
class WindingRoutes {
  public:
    /// Routes from \p s to \p t in \p graph on \p scene's level of the
    /// graph's context. A signature's turns stay within \p maxTurns of the
    /// reference in every entry, routes within \p lengthFactor of the
    /// shortest, and the search within \p maxStates states, so that a
    /// roadmap with many obstacles stays cheap. Routes that wind by more
    /// than \p maxWinding (radians) in some entry are left out: they loop
    /// (minima/Cycling.h), and the explorer hides such minima by default. No
    /// routes when the level has no invariant entries (no robot in the
    /// plane).
    WindingRoutes(const Scene& scene, const Roadmap& graph, int s, int t,
                  double maxWinding = std::numeric_limits<double>::infinity(), int maxTurns = 1,
                  double lengthFactor = 3.0, size_t maxStates = 400000);

    /// The routes (vertex ids), shortest first, one per signature reached.
    const std::vector<std::vector<int>>& routes() const { return routes_; }

  private:
    std::vector<std::vector<int>> routes_;
};

}  // namespace mex
