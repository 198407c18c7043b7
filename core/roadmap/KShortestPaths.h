#pragma once
/// \file KShortestPaths.h
/// Yen's k-shortest simple paths, produced lazily one at a time: the
/// explorer asks for the next path only while it still lacks minima, so the
/// cost is polynomial in the number of paths taken, never an enumeration of
/// all simple paths.

#include <set>
#include <vector>

#include "roadmap/Roadmap.h"

namespace mex {

/// Lazily enumerates simple s -> t paths in order of length.
class KShortestPaths {
  public:
    /// Paths from \p s to \p t in \p graph (which must not change meanwhile).
    KShortestPaths(const Roadmap& graph, int s, int t);
    /// The next shortest path, or empty when there are no more.
    std::vector<int> next();

  private:
    double cost(const std::vector<int>& p) const;

    const Roadmap& g_;
    int s_, t_;
    std::vector<std::vector<int>> found_;
    std::set<std::pair<double, std::vector<int>>> candidates_;
};

}  // namespace mex
