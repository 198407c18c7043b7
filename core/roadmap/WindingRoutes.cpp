#include "roadmap/WindingRoutes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <string>
#include <unordered_map>

#include "minima/Winding.h"

namespace mex {

namespace {

/// The invariant entries of \p w (pairs, then obstacles), in that order.
std::vector<double> invariantEntries(const Windings& w, const Windings& flags) {
    std::vector<double> out;
    for (size_t i = 0; i < flags.pairInvariant.size(); ++i)
        if (flags.pairInvariant[i])
            out.push_back(w.pairs[i]);
    for (size_t i = 0; i < flags.obstacleInvariant.size(); ++i)
        if (flags.obstacleInvariant[i])
            out.push_back(w.obstacles[i]);
    return out;
}

/// A search state's key: its vertex and its turns, as bytes.
std::string key(int v, const std::vector<signed char>& turns) {
    std::string k(reinterpret_cast<const char*>(&v), sizeof v);
    k.append(reinterpret_cast<const char*>(turns.data()), turns.size());
    return k;
}

}  // namespace

WindingRoutes::WindingRoutes(const Scene& scene, const Roadmap& g, int s, int t, double maxWinding,
                             int maxTurns, double lengthFactor, size_t maxStates) {
    const LevelContext& c = g.context();
    if (!g.alive(s) || !g.alive(t))
        return;
    const Windings flags = windings(scene, c, Path{g.config(s)});
    const size_t m = invariantEntries(flags, flags).size();
    if (m == 0)
        return;
    std::vector<double> dist;
    std::vector<int> prev;
    g.shortestPathTree(s, &dist, &prev);
    if (!std::isfinite(dist[t]))
        return;
    const double bound = lengthFactor * dist[t];

    // Turn of every entry along edge u -> v (a straight motion), cached per
    // edge: the reverse motion turns by the opposite angles.
    std::map<std::pair<int, int>, std::vector<double>> cache;
    auto turnAlong = [&](int u, int v) {
        const auto edge = std::minmax(u, v);
        auto it = cache.find(edge);
        if (it == cache.end()) {
            const Windings w =
                windings(scene, c, Path{g.config(edge.first), g.config(edge.second)});
            it = cache.emplace(edge, invariantEntries(w, flags)).first;
        }
        std::vector<double> a = it->second;
        if (u != edge.first)
            for (double& x : a)
                x = -x;
        return a;
    };
    // The reference: each vertex's winding along its shortest route. Any
    // other route to it winds by the same plus whole turns per entry.
    std::vector<int> order;
    for (int v = 0; v < g.capacity(); ++v)
        if (g.alive(v) && std::isfinite(dist[v]))
            order.push_back(v);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return dist[a] != dist[b] ? dist[a] < dist[b] : a < b; });
    std::vector<std::vector<double>> ref(g.capacity());
    ref[s].assign(m, 0.0);
    for (int v : order) {
        if (v == s)
            continue;
        ref[v] = ref[prev[v]];
        const std::vector<double> a = turnAlong(prev[v], v);
        for (size_t e = 0; e < m; ++e)
            ref[v][e] += a[e];
    }

    // Dijkstra over (vertex, turns); ties by state id keep it deterministic.
    std::vector<int> vertex{s}, from{-1};
    std::vector<std::vector<signed char>> turns{std::vector<signed char>(m, 0)};
    std::vector<double> cost{0.0};
    std::vector<char> done{0};
    std::unordered_map<std::string, int> id{{key(s, turns[0]), 0}};
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    open.push({0.0, 0});
    std::vector<int> reached;  // states at t, in the order settled
    while (!open.empty()) {
        const auto [d, i] = open.top();
        open.pop();
        if (done[i] || d > cost[i])
            continue;
        done[i] = 1;
        const int u = vertex[i];
        if (u == t) {
            reached.push_back(i);
            continue;  // a route ends at the goal
        }
        for (const auto& [v, w] : g.neighbours(u)) {
            const double nd = d + w;
            if (!g.alive(v) || nd > bound || ref[v].empty())
                continue;
            const std::vector<double> a = turnAlong(u, v);
            std::vector<signed char> k(m);
            bool within = true;
            for (size_t e = 0; e < m && within; ++e) {
                const double wound = ref[u][e] + 2.0 * M_PI * turns[i][e] + a[e];
                const long n = std::lround((wound - ref[v][e]) / (2.0 * M_PI));
                within = std::abs(n) <= maxTurns;
                k[e] = static_cast<signed char>(n);
            }
            if (!within)
                continue;
            const std::string kk = key(v, k);
            auto it = id.find(kk);
            if (it == id.end()) {
                if (vertex.size() >= maxStates)
                    continue;
                it = id.emplace(kk, static_cast<int>(vertex.size())).first;
                vertex.push_back(v);
                from.push_back(-1);
                turns.push_back(std::move(k));
                cost.push_back(std::numeric_limits<double>::infinity());
                done.push_back(0);
            }
            const int j = it->second;
            if (nd < cost[j]) {
                cost[j] = nd;
                from[j] = i;
                open.push({nd, j});
            }
        }
    }
    for (int i : reached) {
        bool loops = false;
        for (size_t e = 0; e < m; ++e)
            loops = loops || std::abs(ref[t][e] + 2.0 * M_PI * turns[i][e]) > maxWinding;
        if (loops)
            continue;
        std::vector<int> route;
        for (int j = i; j >= 0; j = from[j])
            route.push_back(vertex[j]);
        std::reverse(route.begin(), route.end());
        routes_.push_back(std::move(route));
    }
}

}  // namespace mex
