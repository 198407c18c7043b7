#pragma once
/// \file SparseRoadmap.h
/// The sparse graph S of the paper: a visibility roadmap (guards within the
/// visibility radius delta_S, connectors), that keeps a cycle only when it is
/// useful (Jaillet & Simeon's path deformation roadmap): a connector closing
/// a cycle is added only if the detour it offers does not deform into the
/// route the graph already has. Distinct path classes thus survive while
/// the graph stays small enough for k-shortest-path enumeration.

#include <ompl/base/PlannerTerminationCondition.h>

#include <vector>

#include "roadmap/Roadmap.h"

namespace mex {

/// Visibility roadmap with useful cycles.
class SparseRoadmap {
  public:
    /// What add() did with a sample.
    enum class Added { Nothing, Guard, Connector, Cycle };

    /// Roadmap on \p context's level with visibility radius \p delta.
    SparseRoadmap(const LevelContext& context, double delta);

    /// What add() finds out about a sample by collision checks, computed
    /// ahead against the roadmap as it was then (probe()): which of its
    /// vertices the sample sees and whether the cycles it would close are
    /// useful. add() reuses what still holds (the same neighbour, the same
    /// route between a pair) and checks the rest, so a probe changes the
    /// cost of add(), never its answer.
    struct Probe {
        std::vector<int> near;      ///< Vertices within delta, as found then.
        int capacity = 0;           ///< Vertex ids handed out then: later ones are new.
        std::vector<char> visible;  ///< Per vertex of near: the motion to it is free.
        /// A cycle tested: pair a, b, the route between them then, and whether
        /// the route deformed into the detour through the sample.
        struct Cycle {
            int a = -1, b = -1;
            std::vector<int> route;
            bool deforms = false;
        };
        std::vector<Cycle> cycles;
    };

    /// Inserts start and goal as the first two guards.
    void setStartGoal(const std::vector<double>& start, const std::vector<double>& goal);
    /// Offers the valid configuration \p x to the roadmap.
    /// \p probe, when given, holds checks made ahead for \p x (see Probe).
    Added add(const std::vector<double>& x, const Probe* probe = nullptr);
    /// Adds the waypoints of \p path, a path from start to goal whose motions
    /// are valid (ConnectTrees), as a chain of vertices from start to goal:
    /// guards where a tree search crossed a passage that no sample reached.
    void addChain(const Path& path);
    /// Vertices within delta of \p x, nearest first (not thread-safe: the
    /// nearest-neighbour index keeps its query).
    std::vector<int> near(const std::vector<double>& x) const;
    /// The checks add() would make for the valid configuration \p x, whose
    /// neighbours are \p near, against the roadmap as it is. Safe to call
    /// from several threads at once while nothing changes the roadmap.
    Probe probe(const std::vector<double>& x, std::vector<int> near) const;
    /// Removes reducible faces (paper Alg. 1 line 6): for an edge s-t with a
    /// common neighbour n whose detour s-n-t deforms into s-t, the detour is
    /// dropped (n itself if it has no other neighbours, else its longer edge).
    /// Returns the number of faces removed.
    int removeReducibleFaces(const ompl::base::PlannerTerminationCondition& ptc);

    /// Whether start and goal are connected.
    bool solved() const;
    /// The graph.
    const Roadmap& graph() const { return graph_; }
    /// Start vertex id.
    int start() const { return 0; }
    /// Goal vertex id.
    int goal() const { return 1; }
    /// The visibility radius.
    double delta() const { return delta_; }

  private:
    /// Alive vertices within delta of \p x, nearest first: from \p probe's
    /// list and the vertices added since, or from the index without one.
    std::vector<int> nearNow(const std::vector<double>& x, const Probe* probe) const;
    int find(int v) const;
    /// find() without path compression: for probe(), which may run in parallel.
    int root(int v) const;
    /// The pairs of visible vertices whose cycles add() tests, in its order.
    template <typename F>
    void forCyclePairs(const std::vector<int>& visible, F&& f) const;
    void unite(int a, int b);

    Roadmap graph_;
    double delta_;
    mutable std::vector<int> component_;  ///< Union-find parents (faces removal never disconnects).
};

}  // namespace mex
