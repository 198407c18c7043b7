#pragma once
/// \file DenseRoadmap.h
/// The dense graph G of the paper: every valid sample of a level.

#include <vector>

#include "roadmap/Roadmap.h"

namespace mex {

/// The dense graph G of the paper: every valid sample, with a
/// nearest-neighbour index. The next level samples its base configurations
/// from it. With k > 0 each sample is also connected to its k nearest
/// neighbours (PRM); the explorer searches paths in the sparse graph only, so
/// it leaves k at 0 and saves those motion checks (a third of all checks).
class DenseRoadmap {
  public:
    /// Dense graph on \p context's level connecting \p k nearest neighbours.
    explicit DenseRoadmap(const LevelContext& context, int k = 0);
    /// Adds valid configuration \p x; returns its id.
    int add(const std::vector<double>& x);
    /// The graph.
    const Roadmap& graph() const { return graph_; }

  private:
    Roadmap graph_;
    int k_;
};

}  // namespace mex
