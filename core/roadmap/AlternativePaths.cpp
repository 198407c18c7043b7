#include "roadmap/AlternativePaths.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace mex {

namespace {

/// The vertex path from the tree root to \p v (prev from shortestPathTree).
std::vector<int> walk(const std::vector<int>& prev, int v) {
    std::vector<int> p;
    for (; v != -1; v = prev[v])
        p.push_back(v);
    return p;  // v first, root last
}

}  // namespace

AlternativePaths::AlternativePaths(const Roadmap& graph, int s, int t, double sharing)
    : g_(graph), sharing_(sharing), yen_(graph, s, t) {
    std::vector<double> fromS, toT;
    std::vector<int> prevS, prevT;
    g_.shortestPathTree(s, &fromS, &prevS);
    g_.shortestPathTree(t, &toT, &prevT);
    std::vector<std::pair<double, std::vector<int>>> routes;
    for (int u = 0; u < g_.capacity(); ++u) {
        if (!g_.alive(u) || !std::isfinite(fromS[u]))
            continue;
        for (const auto& [v, w] : g_.neighbours(u)) {
            if (!std::isfinite(toT[v]))
                continue;
            std::vector<int> route = walk(prevS, u);  // u .. s
            std::reverse(route.begin(), route.end());
            const std::vector<int> tail = walk(prevT, v);  // v .. t
            route.insert(route.end(), tail.begin(), tail.end());
            // Only simple routes: where both halves meet, the edge is a spur
            // that the optimizer would cut away again.
            std::vector<int> sorted = route;
            std::sort(sorted.begin(), sorted.end());
            if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
                continue;
            routes.emplace_back(fromS[u] + w + toT[v], std::move(route));
        }
    }
    std::sort(routes.begin(), routes.end());
    routes.erase(std::unique(routes.begin(), routes.end()), routes.end());
    for (auto& r : routes)
        via_.push_back(std::move(r.second));
}

AlternativePaths::EdgeSet AlternativePaths::edgesOf(const std::vector<int>& route) {
    EdgeSet edges;
    for (size_t i = 1; i < route.size(); ++i)
        edges.insert({std::min(route[i - 1], route[i]), std::max(route[i - 1], route[i])});
    return edges;
}

double AlternativePaths::sharedFraction(const std::vector<int>& p, const EdgeSet& edges) const {
    double shared = 0.0, total = 0.0;
    for (size_t i = 1; i < p.size(); ++i) {
        const double w = g_.distance(p[i - 1], p[i]);
        total += w;
        if (edges.count({std::min(p[i - 1], p[i]), std::max(p[i - 1], p[i])}))
            shared += w;
    }
    return total > 0.0 ? shared / total : 1.0;
}

std::vector<int> AlternativePaths::next() {
    while (nextVia_ < via_.size()) {
        const std::vector<int>& route = via_[nextVia_++];
        if (seen_.count(route))
            continue;
        bool fresh = true;
        for (const EdgeSet& q : given_)
            if (sharedFraction(route, q) > sharing_) {
                fresh = false;
                break;
            }
        if (!fresh)
            continue;
        seen_.insert(route);
        given_.push_back(edgesOf(route));
        return route;
    }
    for (;;) {
        std::vector<int> route = yen_.next();
        if (route.empty())
            return route;
        if (seen_.insert(route).second)
            return route;  // past the via-edge routes, sharing no longer matters
    }
}

}  // namespace mex
