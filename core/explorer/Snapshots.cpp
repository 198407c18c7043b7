#include "explorer/Snapshots.h"

#include <map>

#include "explorer/Explorer.h"
#include "roadmap/SparseRoadmap.h"

namespace mex {

MinimumRecord recordOf(const Explorer& explorer, int id) {
    const MinimumNode& n = explorer.tree().node(id);
    MinimumRecord r;
    r.id = n.id;
    r.parent = n.parent;
    r.level = n.level;
    r.dof = n.level >= 0 ? explorer.bundle().levels()[n.level].dof() : 0;
    r.cost = n.cost;
    r.timeFound = n.timeFound;
    r.samplesWhenFound = n.samplesWhenFound;
    r.expansions = n.expansions;
    r.path = n.path;
    r.invalid = n.invalid;
    r.cycling = n.cycling;
    r.joined = n.joined;
    return r;
}

MinimumNode nodeOf(const MinimumRecord& r) {
    MinimumNode n;
    n.id = r.id;
    n.parent = r.parent;
    n.level = r.level;
    n.cost = r.cost;
    n.timeFound = r.timeFound;
    n.samplesWhenFound = r.samplesWhenFound;
    n.expansions = r.expansions;
    n.path = r.path;
    n.invalid = r.invalid;
    n.cycling = r.cycling;
    n.joined = r.joined;
    return n;
}

bool roadmapOf(const Explorer& explorer, int id, RoadmapSnapshot* out) {
    const SparseRoadmap* sparse = explorer.sparseRoadmap(id);
    if (!sparse)
        return false;
    RoadmapSnapshot snapshot;
    snapshot.node = id;
    snapshot.level = explorer.tree().node(id).level + 1;
    const Roadmap& g = sparse->graph();
    // Dead vertices leave holes in the graph's ids; the copy numbers the live ones densely.
    std::map<int, int> index;
    for (int v = 0; v < g.capacity(); ++v)
        if (g.alive(v)) {
            index[v] = static_cast<int>(snapshot.vertices.size());
            snapshot.vertices.push_back(g.config(v));
        }
    for (const auto& [v, i] : index)
        for (const auto& edge : g.neighbours(v)) {
            const int w = edge.first;
            if (v < w && index.count(w))
                snapshot.edges.emplace_back(i, index[w]);
        }
    *out = std::move(snapshot);
    return true;
}

}  // namespace mex
