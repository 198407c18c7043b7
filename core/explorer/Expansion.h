#pragma once
/// \file Expansion.h
/// What the explorer keeps per expanded node (private to explorer/).

#include <array>
#include <deque>
#include <memory>

#include "explorer/Explorer.h"
#include "roadmap/ConnectTrees.h"
#include "roadmap/DenseRoadmap.h"
#include "roadmap/SparseRoadmap.h"

namespace mex {

/// The roadmaps grown on level (node level + 1) for one node, kept across
/// re-expansions so that expanding again only adds.
struct Explorer::Expansion {
    Expansion(const LevelContext& c, double delta, unsigned long seed)
        : sparse(c, delta), dense(c), rng(seed) {}
    SparseRoadmap sparse;
    DenseRoadmap dense;
    Rng rng;
    long samples = 0;
    long valid = 0;  ///< Samples that were free.
    long taken = 0;  ///< Free samples the sparse roadmap took (guard, connector, cycle).
    /// Samples at which grow next runs connectByTrees while start and goal
    /// are not joined.
    long connectAt = Explorer::kFirstRound;
    /// The tree search between start and goal, until it joined them, and
    /// the generator of its targets.
    std::unique_ptr<ConnectTrees> trees;
    Rng treesRng;
    int candidatesTried = 0;
    /// Samples at which an early search (Explorer::Search::Early) is due
    /// while start and goal are not joined; -1 when none is.
    long earlyAt = -1;
    /// Fresh tree searches run for first searches (Explorer::treeRoute).
    unsigned long treeRoutes = 0;
    int firstTried = 0;        ///< Candidates of first searches (Explorer::Search::First).
    std::vector<Path> hidden;  ///< Cycling minima found and not listed.
    /// Minima listed by a first search (Explorer::Search::First) and not
    /// replaced by a shorter member since: they do not screen routes.
    std::vector<int> firstListed;
    /// Routes a round left for the last (longer than kRoundRouteSlack times
    /// its shortest), cheapest round first: the roadmap only grows, so they
    /// stay valid, and some classes are reached only by such detours.
    std::vector<Path> deferred;
    /// The selected minimum resampled to 65 evenly spaced points, towards
    /// which sampleBundle draws base samples, and the path it was made from.
    Path towards, towardsOf;
    /// A sample drawn ahead of its turn, with the roadmap's checks for it.
    struct Drawn {
        std::vector<double> x;
        bool valid = false;
        /// Its checks are done: valid is known and, if it is free, probe
        /// holds the sparse roadmap's checks. Until then it waits in drawn,
        /// its validity alone checked (the batch after the one offered).
        bool ready = false;
        SparseRoadmap::Probe probe;
    };
    /// Samples drawn and not offered yet, in the order drawn: the roadmaps
    /// take them one by one in that order, as if drawn one at a time. The
    /// ready ones come first, then at most one batch checked for validity
    /// only.
    std::deque<Drawn> drawn;
    /// Free samples and samples taken when the last batch was drawn: their
    /// rate sets the next batch's size (Explorer::kBusyBatch).
    long validAtBatch = 0, takenAtBatch = 0;
    /// The sampling parameters (bias, perturbation, bridge) they were drawn
    /// with: other parameters drop them.
    std::array<double, 3> drawnWith{};
};

}  // namespace mex
