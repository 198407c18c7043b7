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

    /// Inserts start and goal as the first two guards.
    void setStartGoal(const std::vector<double>& start, const std::vector<double>& goal);
    /// Offers the valid configuration \p x to the roadmap.
    Added add(const std::vector<double>& x);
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
    int find(int v) const;
    void unite(int a, int b);

    Roadmap graph_;
    double delta_;
    mutable std::vector<int> component_;  ///< Union-find parents (faces removal never disconnects).
};

}  // namespace mex
