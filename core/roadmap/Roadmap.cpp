#include "roadmap/Roadmap.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <stdexcept>

namespace mex {

Roadmap::Roadmap(const LevelContext& context, bool indexed) : context_(context) {
    if (!indexed)
        return;
    index_ = std::make_unique<ompl::NearestNeighborsGNATNoThreadSafety<int>>();
    index_->setDistanceFunction([this](int a, int b) {
        return context_.distance(a < 0 ? *query_ : configs_[a], b < 0 ? *query_ : configs_[b]);
    });
}

std::vector<int> Roadmap::nearestK(const std::vector<double>& x, size_t k) const {
    if (!index_)
        throw std::logic_error("Roadmap::nearestK on a graph without an index");
    std::vector<int> out;
    if (vertices_ == 0)
        return out;
    query_ = &x;
    index_->nearestK(-1, k, out);
    query_ = nullptr;
    return out;
}

std::vector<int> Roadmap::nearestR(const std::vector<double>& x, double r) const {
    if (!index_)
        throw std::logic_error("Roadmap::nearestR on a graph without an index");
    std::vector<int> out;
    if (vertices_ == 0)
        return out;
    query_ = &x;
    index_->nearestR(-1, r, out);
    query_ = nullptr;
    return out;
}

Roadmap::~Roadmap() = default;

int Roadmap::addVertex(const std::vector<double>& x) {
    configs_.push_back(x);
    adjacency_.emplace_back();
    alive_.push_back(true);
    ++vertices_;
    const int id = static_cast<int>(configs_.size()) - 1;
    if (index_)
        index_->add(id);
    return id;
}

bool Roadmap::hasEdge(int a, int b) const {
    for (const auto& [n, w] : adjacency_[a])
        if (n == b)
            return true;
    return false;
}

void Roadmap::addEdge(int a, int b) {
    if (a == b || hasEdge(a, b))
        return;
    const double w = distance(a, b);
    adjacency_[a].emplace_back(b, w);
    adjacency_[b].emplace_back(a, w);
    ++edges_;
}

void Roadmap::removeEdge(int a, int b) {
    auto drop = [](std::vector<std::pair<int, double>>& adj, int v) {
        const auto it =
            std::find_if(adj.begin(), adj.end(), [v](const auto& e) { return e.first == v; });
        if (it == adj.end())
            return false;
        adj.erase(it);
        return true;
    };
    if (drop(adjacency_[a], b) && drop(adjacency_[b], a))
        --edges_;
}

void Roadmap::removeVertex(int v) {
    if (!alive(v))
        return;
    const auto neighbours = adjacency_[v];
    for (const auto& [n, w] : neighbours)
        removeEdge(v, n);
    alive_[v] = false;
    --vertices_;
    if (index_)
        index_->remove(v);
}

double Roadmap::distance(int a, int b) const {
    return context_.distance(configs_[a], configs_[b]);
}

double Roadmap::distance(int v, const std::vector<double>& x) const {
    return context_.distance(configs_[v], x);
}

void Roadmap::search(int s, int t, const std::set<int>& bannedVertices,
                     const std::set<std::pair<int, int>>& bannedEdges, std::vector<double>& dist,
                     std::vector<int>& prev) const {
    const int n = capacity();
    dist.assign(n, std::numeric_limits<double>::infinity());
    prev.assign(n, -1);
    if (!alive(s) || bannedVertices.count(s))
        return;
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    dist[s] = 0.0;
    open.emplace(0.0, s);
    while (!open.empty()) {
        const auto [d, v] = open.top();
        open.pop();
        if (d > dist[v])
            continue;
        if (v == t)
            break;
        for (const auto& [u, w] : adjacency_[v]) {
            if (bannedVertices.count(u) || bannedEdges.count({std::min(u, v), std::max(u, v)}))
                continue;
            const double nd = d + w;
            if (nd < dist[u] || (nd == dist[u] && v < prev[u])) {
                dist[u] = nd;
                prev[u] = v;
                open.emplace(nd, u);
            }
        }
    }
}

void Roadmap::shortestPathTree(int s, std::vector<double>* dist, std::vector<int>* prev) const {
    search(s, -1, {}, {}, *dist, *prev);
}

std::vector<int> Roadmap::shortestPath(int s, int t, const std::set<int>& bannedVertices,
                                       const std::set<std::pair<int, int>>& bannedEdges) const {
    if (!alive(s) || !alive(t) || bannedVertices.count(s) || bannedVertices.count(t))
        return {};
    std::vector<double> dist;
    std::vector<int> prev;
    search(s, t, bannedVertices, bannedEdges, dist, prev);
    if (prev[t] < 0 && s != t)
        return {};
    std::vector<int> path;
    for (int v = t; v != -1; v = prev[v]) {
        path.push_back(v);
        if (v == s)
            break;
    }
    std::reverse(path.begin(), path.end());
    return path;
}

Path Roadmap::toPath(const std::vector<int>& vertices) const {
    Path p;
    for (int v : vertices)
        p.push_back(configs_[v]);
    return p;
}

}  // namespace mex
