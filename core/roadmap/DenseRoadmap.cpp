#include "roadmap/DenseRoadmap.h"

namespace mex {

// Without edges nothing asks for neighbours: no index to keep up.
DenseRoadmap::DenseRoadmap(const LevelContext& context, int k) : graph_(context, k > 0), k_(k) {}

int DenseRoadmap::add(const std::vector<double>& x) {
    std::vector<int> near;
    if (k_ > 0) {
        near = graph_.nearestK(x, static_cast<size_t>(k_));
    }
    const int id = graph_.addVertex(x);
    // x is valid, as are the vertices: the motions' ends need no check.
    for (int v : near)
        if (graph_.context().checkBetween(graph_.config(v), x, graph_.context().si()))
            graph_.addEdge(id, v);
    return id;
}

}  // namespace mex
