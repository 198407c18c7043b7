#include "roadmap/SparseRoadmap.h"

#include <algorithm>
#include <numeric>

#include "minima/Deformation.h"

namespace mex {

SparseRoadmap::SparseRoadmap(const LevelContext& context, double delta)
    : graph_(context), delta_(delta) {}

int SparseRoadmap::find(int v) const {
    while (component_[v] != v)
        v = component_[v] = component_[component_[v]];
    return v;
}

void SparseRoadmap::unite(int a, int b) {
    component_[find(a)] = find(b);
}

void SparseRoadmap::setStartGoal(const std::vector<double>& start,
                                 const std::vector<double>& goal) {
    graph_.addVertex(start);
    graph_.addVertex(goal);
    component_ = {0, 1};
    if (graph_.context().checkMotion(start, goal)) {
        graph_.addEdge(0, 1);
        unite(0, 1);
    }
}

bool SparseRoadmap::solved() const {
    return graph_.capacity() >= 2 && find(0) == find(1);
}

SparseRoadmap::Added SparseRoadmap::add(const std::vector<double>& x) {
    const LevelContext& c = graph_.context();
    // Alive vertices within delta, nearest first.
    const std::vector<int> near = graph_.nearestR(c.state(x).get(), delta_);
    std::vector<int> visible;
    for (int v : near)
        if (c.checkMotion(graph_.config(v), x))
            visible.push_back(v);

    auto insert = [&](const std::vector<int>& to) {
        const int id = graph_.addVertex(x);
        component_.push_back(id);
        for (int v : to) {
            graph_.addEdge(id, v);
            unite(id, v);
        }
        return id;
    };
    if (visible.empty()) {
        insert({});
        return Added::Guard;
    }
    // Connectivity: join every component the sample sees.
    std::vector<int> reps;
    std::vector<int> joined;
    for (int v : visible) {
        const int r = find(v);
        if (std::find(reps.begin(), reps.end(), r) == reps.end()) {
            reps.push_back(r);
            joined.push_back(v);
        }
    }
    if (joined.size() > 1) {
        insert(joined);
        return Added::Connector;
    }
    // Useful cycle: the two nearest visible, non-adjacent vertices whose graph
    // route does not deform into the detour through x.
    const int maxPairs = 3;
    int pairs = 0;
    for (size_t i = 0; i < visible.size() && pairs < maxPairs; ++i)
        for (size_t j = i + 1; j < visible.size() && pairs < maxPairs; ++j) {
            const int a = visible[i], b = visible[j];
            if (graph_.hasEdge(a, b))
                continue;
            ++pairs;
            const auto route = graph_.shortestPath(a, b);
            if (route.empty())
                continue;
            const Path existing = graph_.toPath(route);
            const Path detour{graph_.config(a), x, graph_.config(b)};
            // A coarse test suffices here: a cycle kept in doubt costs one more
            // candidate path later, which the careful test then sorts out.
            if (!deformable(c, existing, detour, 16)) {
                insert({a, b});
                return Added::Cycle;
            }
        }
    return Added::Nothing;
}

int SparseRoadmap::removeReducibleFaces(const ompl::base::PlannerTerminationCondition& ptc) {
    const LevelContext& c = graph_.context();
    int removed = 0;
    for (int s = 0; s < graph_.capacity() && !ptc; ++s) {
        if (!graph_.alive(s))
            continue;
        const auto edges = graph_.neighbours(s);
        for (const auto& [t, w] : edges) {
            if (t <= s || !graph_.hasEdge(s, t))
                continue;
            const auto ns = graph_.neighbours(s);
            for (const auto& [n, wn] : ns) {
                if (n == t || n <= 1 || !graph_.hasEdge(n, t))
                    continue;
                const Path face{graph_.config(s), graph_.config(n), graph_.config(t)};
                const Path direct{graph_.config(s), graph_.config(t)};
                if (!deformable(c, face, direct, 16))
                    continue;
                if (graph_.neighbours(n).size() == 2)
                    graph_.removeVertex(n);
                else if (graph_.distance(s, n) > graph_.distance(n, t))
                    graph_.removeEdge(s, n);
                else
                    graph_.removeEdge(n, t);
                ++removed;
                break;
            }
        }
    }
    return removed;
}

}  // namespace mex
