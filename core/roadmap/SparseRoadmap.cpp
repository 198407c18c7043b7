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

int SparseRoadmap::root(int v) const {
    while (component_[v] != v)
        v = component_[v];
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

void SparseRoadmap::addChain(const Path& path) {
    int previous = start();
    for (size_t i = 1; i + 1 < path.size(); ++i) {
        const int id = graph_.addVertex(path[i]);
        component_.push_back(id);
        graph_.addEdge(previous, id);
        unite(previous, id);
        previous = id;
    }
    if (path.size() >= 2) {
        graph_.addEdge(previous, goal());
        unite(previous, goal());
    }
}

bool SparseRoadmap::solved() const {
    return graph_.capacity() >= 2 && find(0) == find(1);
}

namespace {
/// Cycles tested per sample: the nearest pairs of visible vertices.
constexpr int kMaxCyclePairs = 3;
}  // namespace

template <typename F>
void SparseRoadmap::forCyclePairs(const std::vector<int>& visible, F&& f) const {
    // The nearest visible, non-adjacent pairs; f returns true to stop.
    int pairs = 0;
    for (size_t i = 0; i < visible.size() && pairs < kMaxCyclePairs; ++i)
        for (size_t j = i + 1; j < visible.size() && pairs < kMaxCyclePairs; ++j) {
            const int a = visible[i], b = visible[j];
            if (graph_.hasEdge(a, b))
                continue;
            ++pairs;
            if (f(a, b))
                return;
        }
}

std::vector<int> SparseRoadmap::near(const std::vector<double>& x) const {
    return graph_.nearestR(x, delta_);
}

std::vector<int> SparseRoadmap::nearNow(const std::vector<double>& x, const Probe* probe) const {
    if (!probe || probe->capacity > graph_.capacity())
        return near(x);
    // The probe's neighbours still are (vertices never move), and the few
    // vertices added since its batch are measured directly: a second index
    // query per sample was a tenth of the one thread's share of sampling.
    std::vector<std::pair<double, int>> found;
    for (int v : probe->near)
        if (graph_.alive(v))
            found.emplace_back(graph_.distance(v, x), v);
    for (int v = probe->capacity; v < graph_.capacity(); ++v)
        if (graph_.alive(v)) {
            const double d = graph_.distance(v, x);
            if (d <= delta_)
                found.emplace_back(d, v);
        }
    std::sort(found.begin(), found.end());
    std::vector<int> out;
    for (const auto& [d, v] : found)
        out.push_back(v);
    return out;
}

SparseRoadmap::Probe SparseRoadmap::probe(const std::vector<double>& x,
                                          std::vector<int> near) const {
    const LevelContext& c = graph_.context();
    Probe p;
    p.near = std::move(near);
    p.capacity = graph_.capacity();
    std::vector<int> visible;
    // x is valid, as are the vertices: the motions' ends need no check.
    for (int v : p.near) {
        p.visible.push_back(c.checkBetween(graph_.config(v), x, c.si()) ? 1 : 0);
        if (p.visible.back())
            visible.push_back(v);
    }
    // A guard or a connector as things stand tests no cycle.
    std::vector<int> reps;
    for (int v : visible)
        if (std::find(reps.begin(), reps.end(), root(v)) == reps.end())
            reps.push_back(root(v));
    if (reps.size() != 1)
        return p;
    forCyclePairs(visible, [&](int a, int b) {
        Probe::Cycle cycle{a, b, graph_.shortestPath(a, b), false};
        if (cycle.route.empty())
            return false;
        cycle.deforms =
            deformable(c, graph_.toPath(cycle.route), {graph_.config(a), x, graph_.config(b)}, 16);
        const bool useful = !cycle.deforms;
        p.cycles.push_back(std::move(cycle));
        return useful;
    });
    return p;
}

SparseRoadmap::Added SparseRoadmap::add(const std::vector<double>& x, const Probe* probe) {
    const LevelContext& c = graph_.context();
    // Alive vertices within delta, nearest first; motions the probe checked
    // are not checked again (vertices never move).
    const std::vector<int> candidates = nearNow(x, probe);
    std::vector<int> visible;
    for (int v : candidates) {
        int known = -1;
        if (probe)
            for (size_t k = 0; k < probe->near.size() && known < 0; ++k)
                if (probe->near[k] == v)
                    known = probe->visible[k];
        if (known < 0)  // x is valid: the motion's ends need no check
            known = c.checkBetween(graph_.config(v), x, c.si()) ? 1 : 0;
        if (known)
            visible.push_back(v);
    }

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
    bool useful = false;
    int a = -1, b = -1;
    forCyclePairs(visible, [&](int u, int v) {
        const auto route = graph_.shortestPath(u, v);
        if (route.empty())
            return false;
        bool deforms = false;
        const Probe::Cycle* known = nullptr;
        if (probe)
            for (const auto& cycle : probe->cycles)
                if (cycle.a == u && cycle.b == v && cycle.route == route)
                    known = &cycle;
        if (known) {
            deforms = known->deforms;
        } else {
            // A coarse test suffices here: a cycle kept in doubt costs one more
            // candidate path later, which the careful test then sorts out.
            deforms =
                deformable(c, graph_.toPath(route), {graph_.config(u), x, graph_.config(v)}, 16);
        }
        if (!deforms) {
            useful = true;
            a = u;
            b = v;
        }
        return useful;
    });
    if (useful) {
        insert({a, b});
        return Added::Cycle;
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
