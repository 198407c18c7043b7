/// \file ExplorerListed.cpp
/// What an expansion does to its minima once the searches have listed them
/// (paper Alg. 1 line 7, the tree's update): it polishes those a shorter
/// member of their class replaced, then takes out those whose paths, so
/// shortened, met a sibling's class.
#include <algorithm>
#include <future>

#include "explorer/Expansion.h"
#include "explorer/Explorer.h"
#include "minima/KnownClasses.h"
#include "minima/PathOptimizer.h"

namespace ob = ompl::base;

namespace mex {

void Explorer::polishListed(int id, const ob::PlannerTerminationCondition& cancel,
                            ExpansionResult& result) {
    const LevelContext& c = *contexts_[tree_.node(id).level + 1];
    const PathOptimizer optimizer(c);
    // Minima are polished as they are listed; those a shorter variant
    // replaced since are not, and their new paths are polished here.
    const std::vector<int> nodes = result.improved;
    // Two at a time, one per core, each with its own seed: the tree does not
    // depend on which finished first.
    for (size_t i = 0; i < nodes.size() && !cancel; i += 2) {
        std::vector<std::future<Path>> jobs;
        for (size_t j = i; j < std::min(i + 2, nodes.size()); ++j)
            jobs.push_back(std::async(j == i ? std::launch::deferred : std::launch::async, [&, j] {
                const MinimumNode& n = tree_.node(nodes[j]);
                return optimizer.polish(n.path, 7919ul * static_cast<unsigned long>(n.id + 1),
                                        cancel);
            }));
        for (size_t j = i; j < std::min(i + 2, nodes.size()); ++j) {
            const Path polished = jobs[j - i].get();
            MinimumNode& n = tree_.node(nodes[j]);
            const double cost = c.length(polished);
            if (cancel || cost >= n.cost)
                continue;
            n.path = polished;
            n.cost = cost;
            // Front ends were told of the node as found: they update it.
            if (std::find(result.improved.begin(), result.improved.end(), n.id) ==
                result.improved.end())
                result.improved.push_back(n.id);
        }
    }
}

void Explorer::joinConverged(int id, ExpansionResult& result) {
    const LevelContext& c = *contexts_[tree_.node(id).level + 1];
    // A leaf never expanded can go: no minimum projects onto it.
    auto removable = [&](int n) {
        return tree_.node(n).children.empty() && tree_.node(n).expansions == 0;
    };
    auto erase = [](std::vector<int>& ids, int out) {
        ids.erase(std::remove(ids.begin(), ids.end(), out), ids.end());
    };
    // Only a path that changed since it was listed can have met another
    // class: each was tested against its siblings as it was listed.
    const std::vector<int> shortened = result.improved;
    auto wasShortened = [&](int n) {
        return std::find(shortened.begin(), shortened.end(), n) != shortened.end();
    };
    // The siblings in the order listed, each tested against the classes of
    // those before it (as the bench's joinedByOwnTest does), until no pair
    // with a shortened member is one class.
    for (bool changed = true; changed;) {
        changed = false;
        KnownClasses known(*scene_, c, kSameMinimumTube * c.measure());
        std::vector<int> nodeOfClass;
        for (int b : tree_.node(id).children) {
            const int cls = known.find(tree_.node(b).path);
            const int a = cls >= 0 ? nodeOfClass[cls] : -1;
            if (a >= 0 && (wasShortened(a) || wasShortened(b)) &&
                tree_.node(a).cycling == tree_.node(b).cycling) {
                // The class keeps its shorter member, unless only it can go.
                const bool keepA =
                    !removable(b) || (removable(a) && tree_.node(a).cost <= tree_.node(b).cost);
                const int out = keepA ? b : a, kept = keepA ? a : b;
                if (removable(out)) {
                    tree_.takeOut(out, kept);
                    result.joined.push_back({out, kept});
                    erase(result.added, out);
                    erase(result.improved, out);
                    if (auto e = expansions_.find(id); e != expansions_.end())
                        erase(e->second->firstListed, out);
                    changed = true;
                    break;  // the children changed: test them again
                }
            }
            if (cls < 0) {
                known.add(tree_.node(b).path);
                nodeOfClass.push_back(b);
            }
        }
    }
}

}  // namespace mex
