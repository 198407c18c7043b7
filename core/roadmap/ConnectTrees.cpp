#include "roadmap/ConnectTrees.h"

#include <algorithm>
#include <cmath>

#include "roadmap/Roadmap.h"

namespace mex {

/// One tree: its vertices (indexed for nearest-neighbour queries) and each
/// vertex's parent, -1 at the root.
struct ConnectTrees::Tree {
    explicit Tree(const LevelContext& context) : graph(context) {}
    Roadmap graph;
    std::vector<int> parent;

    int add(const std::vector<double>& x, int from) {
        parent.push_back(from);
        return graph.addVertex(x);
    }
    /// Configurations from \p v up to the root.
    Path branch(int v) const {
        Path p;
        for (; v >= 0; v = parent[v])
            p.push_back(graph.config(v));
        return p;
    }
};

ConnectTrees::ConnectTrees(const LevelContext& context, const std::vector<double>& start,
                           const std::vector<double>& goal, double range)
    : context_(context),
      range_(range),
      fromStart_(std::make_unique<Tree>(context)),
      fromGoal_(std::make_unique<Tree>(context)) {
    fromStart_->add(start, -1);
    fromGoal_->add(goal, -1);
}

ConnectTrees::~ConnectTrees() = default;

std::array<int, 2> ConnectTrees::vertices() const {
    return {fromStart_->graph.vertexCount(), fromGoal_->graph.vertexCount()};
}

void ConnectTrees::addChain(bool fromStart, const Path& chain) {
    Tree& t = fromStart ? *fromStart_ : *fromGoal_;
    int at = 0;
    for (const auto& x : chain)
        at = t.add(x, at);
}

ConnectTrees::Grown ConnectTrees::extend(Tree& tree, const std::vector<double>& target, int& at) {
    const LevelContext& c = context_;
    const int near = tree.graph.nearestK(target, 1).front();
    const std::vector<double>& from = tree.graph.config(near);
    const double d = c.distance(from, target);
    if (d <= 0.0) {
        at = near;
        return Grown::Reached;
    }
    const bool reaches = d <= range_;
    std::vector<double> to = reaches ? target : c.interpolate(from, target, range_ / d);
    // Both ends valid, so the motion's check between them decides.
    if (!c.isValid(to) || !c.checkBetween(from, to, c.si()))
        return Grown::Trapped;
    at = tree.add(to, near);
    return reaches ? Grown::Reached : Grown::Advanced;
}

Path ConnectTrees::grow(const TargetSampler& sample, long targets,
                        const ompl::base::PlannerTerminationCondition& ptc) {
    std::vector<double> target;
    for (long i = 0; i < targets && !ptc; ++i) {
        ++targets_;
        const bool startGrows = startGrows_;
        startGrows_ = !startGrows_;
        Tree& growing = startGrows ? *fromStart_ : *fromGoal_;
        Tree& other = startGrows ? *fromGoal_ : *fromStart_;
        int added = -1;
        if (!sample(target) || extend(growing, target, added) == Grown::Trapped)
            continue;
        // The other tree steps toward the new vertex until it reaches it or
        // is trapped (the "connect" of RRT-Connect): at most the distance
        // over the range steps, and never cut short, so that a call stopped
        // by ptc leaves the trees as the draws so far make them.
        const std::vector<double> reached = growing.graph.config(added);
        int met = -1;
        Grown g = Grown::Advanced;
        while (g == Grown::Advanced)
            g = extend(other, reached, met);
        if (g != Grown::Reached)
            continue;
        Path path = fromStart_->branch(startGrows ? added : met);
        std::reverse(path.begin(), path.end());
        const Path toGoal = fromGoal_->branch(startGrows ? met : added);
        // Both branches hold the meeting configuration.
        path.insert(path.end(), toGoal.begin() + 1, toGoal.end());
        return straightened(path);
    }
    return {};
}

bool ConnectTrees::steps(const std::vector<double>& a, const std::vector<double>& b,
                         Path& out) const {
    const LevelContext& c = context_;
    // The tolerance keeps a step of the range itself in one piece.
    const int pieces = std::max(1, static_cast<int>(std::ceil(c.distance(a, b) / range_ - 1e-9)));
    out.clear();
    std::vector<double> from = a;
    for (int k = 1; k <= pieces; ++k) {
        std::vector<double> to = k == pieces ? b : c.interpolate(a, b, double(k) / pieces);
        // Each cut point and step checked as a tree's step is: the points
        // of the whole motion's check are not those of its steps'.
        if ((k < pieces && !c.isValid(to)) || !c.checkBetween(from, to, c.si()))
            return false;
        out.push_back(to);
        from = std::move(to);
    }
    return true;
}

Path ConnectTrees::straightened(const Path& path) const {
    // Greedy: from each waypoint kept, to the farthest of the next 2, 4, 8,
    // ... waypoints, stopping at the first whose straight motion fails;
    // a few long checks per waypoint kept.
    const size_t n = path.size();
    Path out{path.front()}, kept, tried;
    for (size_t i = 0; i + 1 < n;) {
        size_t to = i + 1;
        kept.assign(1, path[to]);  // the tree's own step
        for (size_t step = 2;; step *= 2) {
            const size_t j = std::min(i + step, n - 1);
            if (j <= to || !steps(path[i], path[j], tried))
                break;
            to = j;
            std::swap(kept, tried);
        }
        out.insert(out.end(), kept.begin(), kept.end());
        i = to;
    }
    return out;
}

}  // namespace mex
