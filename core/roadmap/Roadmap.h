#pragma once
/// \file Roadmap.h
/// An undirected graph of configurations on one level, edges weighted by
/// distance. The storage under both the dense and the sparse roadmap.

// OMPL 1.5's GNAT header uses std::cout without including <iostream>.
#include <iostream>

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "spaces/LevelContext.h"

namespace mex {

/// Undirected weighted graph of configurations. Vertex ids stay valid after
/// removals (removed vertices are only marked).
class Roadmap {
  public:
    /// A graph on \p context's level (which must outlive it). Without
    /// \p indexed it keeps no nearest-neighbour index: adding a vertex costs
    /// no distances, and nearestK() and nearestR() throw std::logic_error.
    explicit Roadmap(const LevelContext& context, bool indexed = true);
    ~Roadmap();
    Roadmap(const Roadmap&) = delete;
    Roadmap& operator=(const Roadmap&) = delete;

    /// Adds configuration \p x; returns its id.
    int addVertex(const std::vector<double>& x);
    /// Connects \p a and \p b (no-op if already connected).
    void addEdge(int a, int b);
    /// Disconnects \p a and \p b.
    void removeEdge(int a, int b);
    /// Removes \p v and its edges.
    void removeVertex(int v);
    /// Whether edge a-b exists.
    bool hasEdge(int a, int b) const;

    /// Whether \p v exists (was added and not removed).
    bool alive(int v) const { return v >= 0 && v < static_cast<int>(alive_.size()) && alive_[v]; }
    /// Configuration of \p v.
    const std::vector<double>& config(int v) const { return configs_[v]; }
    /// Neighbours of \p v with edge lengths.
    const std::vector<std::pair<int, double>>& neighbours(int v) const { return adjacency_[v]; }
    /// Ids ever handed out (alive or not).
    int capacity() const { return static_cast<int>(configs_.size()); }
    /// Number of alive vertices.
    int vertexCount() const { return vertices_; }
    /// Number of edges.
    int edgeCount() const { return edges_; }
    /// Distance between vertices.
    double distance(int a, int b) const;
    /// Distance from \p v to configuration \p x.
    double distance(int v, const std::vector<double>& x) const;

    /// Alive vertices nearest to configuration \p x, closest first (exact;
    /// the index is a GNAT, whose internal randomness does not change the
    /// answer). Distances are the level's on flat reals
    /// (LevelContext::distance), OMPL's to the last bit: through OMPL's
    /// compound states they were a sixth of the drones' full level, in the
    /// tree searches' queries.
    std::vector<int> nearestK(const std::vector<double>& x, size_t k) const;
    /// Alive vertices within distance \p r of configuration \p x, closest first.
    std::vector<int> nearestR(const std::vector<double>& x, double r) const;

    /// Shortest path s -> t avoiding \p bannedVertices and \p bannedEdges
    /// (pairs with first < second); empty if none. Ties are broken by vertex
    /// id, so the result is deterministic.
    std::vector<int> shortestPath(int s, int t, const std::set<int>& bannedVertices = {},
                                  const std::set<std::pair<int, int>>& bannedEdges = {}) const;
    /// Shortest distances from \p s to every vertex (infinity where
    /// unreachable) and each vertex's predecessor on its shortest path (-1
    /// for \p s and unreachable ones); ties broken by vertex id.
    void shortestPathTree(int s, std::vector<double>* dist, std::vector<int>* prev) const;
    /// The configurations along a vertex path.
    Path toPath(const std::vector<int>& vertices) const;
    /// The level context.
    const LevelContext& context() const { return context_; }

  private:
    /// Dijkstra from \p s, stopping at \p t (-1: runs to completion).
    void search(int s, int t, const std::set<int>& bannedVertices,
                const std::set<std::pair<int, int>>& bannedEdges, std::vector<double>& dist,
                std::vector<int>& prev) const;

    const LevelContext& context_;
    std::vector<std::vector<double>> configs_;
    std::vector<std::vector<std::pair<int, double>>> adjacency_;
    std::vector<bool> alive_;
    int vertices_ = 0;
    int edges_ = 0;
    /// Nearest-neighbour index over vertex ids (null when not indexed); id -1
    /// stands for query_.
    std::unique_ptr<ompl::NearestNeighborsGNATNoThreadSafety<int>> index_;
    mutable const std::vector<double>* query_ = nullptr;
};

}  // namespace mex
