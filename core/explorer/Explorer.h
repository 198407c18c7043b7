#pragma once
/// \file Explorer.h
/// The multi-robot motion explorer (paper Alg. 1-3): expands a selected
/// minimum by growing the next level's roadmaps with component restriction
/// sampling, then adds the next level's minima that project onto it.

#include <ompl/base/PlannerTerminationCondition.h>

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bundle/FiberBundle.h"
#include "explorer/ExpansionResult.h"
#include "minima/LocalMinimaTree.h"
#include "scene/Scene.h"
#include "spaces/LevelContext.h"

namespace mex {

/// The explorer: one tree over one fiber bundle.
class Explorer {
  public:
    /// Called from the expanding thread with progress; keep it short.
    using ProgressCallback = std::function<void(const ExplorerProgress&)>;
    /// Called from the expanding thread after each new minimum (its id).
    using MinimumCallback = std::function<void(int)>;

    /// Explorer over \p bundle of \p scene with \p params (both kept alive by it).
    Explorer(std::shared_ptr<const Scene> scene, std::shared_ptr<const FiberBundle> bundle,
             ExplorerParams params);
    ~Explorer();

    /// Expands node \p id: grows level (its level + 1) for the budget in the
    /// parameters (samples if set, else seconds), then adds up to N new
    /// minima. \p cancel stops it within a few milliseconds.
    ExpansionResult expand(int id,
                           const ompl::base::PlannerTerminationCondition& cancel =
                               ompl::base::plannerNonTerminatingCondition(),
                           const ProgressCallback& progress = {},
                           const MinimumCallback& onMinimum = {});
    /// The same with \p params for this and later expansions (a request
    /// that carries the parameters it runs with). Invalid, expanding
    /// nothing, when \p params has another resolution (see setParams()).
    ExpansionResult expand(int id, const ExplorerParams& params,
                           const ompl::base::PlannerTerminationCondition& cancel =
                               ompl::base::plannerNonTerminatingCondition(),
                           const ProgressCallback& progress = {},
                           const MinimumCallback& onMinimum = {});

    /// Replaces the tree by \p nodes (a saved session), checking every node
    /// against the bundle (levels, path sizes, start and goal), marking
    /// minima that collide in the current scene as invalid and those that
    /// loop as cycling by this build's rule (Cycling.h). Roadmaps are
    /// grown afresh on the next expansion; known minima stay known. Returns
    /// false with \p error (naming the node) if the nodes do not fit.
    bool restoreTree(std::vector<MinimumNode> nodes, std::string* error, int* invalid = nullptr);

    /// The tree. Only the thread calling expand() may read it during an expansion.
    const LocalMinimaTree& tree() const { return tree_; }
    /// Parameters in use.
    const ExplorerParams& params() const { return params_; }
    /// Changes the parameters of later expansions. The motion-check
    /// resolution is fixed when the levels are built: parameters with
    /// another resolution are refused (false, nothing changed); a new
    /// resolution needs a new explorer.
    bool setParams(const ExplorerParams& p);
    /// The bundle.
    const FiberBundle& bundle() const { return *bundle_; }
    /// The scene.
    const Scene& scene() const { return *scene_; }
    /// Sample budget of one expansion onto level \p k: the bundle's budget
    /// for that level where it has one (and ExplorerParams::levelSamples is
    /// set), else ExplorerParams::budgetSamples; 0 when running by time.
    int sampleBudget(int k) const;
    /// The planning context of level \p k.
    const LevelContext& level(int k) const { return *contexts_[k]; }
    /// Collision checks done on all levels so far.
    std::uint64_t collisionChecks() const;
    /// The sparse roadmap grown under node \p id (nullptr if never expanded).
    const class SparseRoadmap* sparseRoadmap(int id) const;
    /// The dense roadmap grown under node \p id (nullptr if never expanded).
    const class DenseRoadmap* denseRoadmap(int id) const;

  private:
    struct Expansion;
    Expansion& expansionOf(int id);
    /// Draws one sample of node \p id's expansion from \p rng into \p out:
    /// uniform on level 1 at the root, else a free base sample near the minimum lifted
    /// with a uniform fiber (paper Alg. 3). False when the base sample
    /// collided, leaving nothing to lift; the lift is not checked here
    /// (drawBatch checks the lifts on every core).
    bool sampleBundle(Expansion& e, int id, Rng& rng, std::vector<double>& out);
    /// Grows node \p id's tree search between start and goal (ConnectTrees)
    /// toward targets drawn uniformly on the level, until it has drawn as
    /// many as the expansion has samples, or \p stop. grow runs it while
    /// the sparse roadmap has not joined start and goal, from kFirstRound
    /// samples on and each time they double. A path found joins the sparse roadmap as
    /// a chain and the dense one vertex by vertex. False when \p stop cut
    /// it short: the targets owed are drawn the next time.
    bool connectByTrees(Expansion& e, int id, const ompl::base::PlannerTerminationCondition& stop);
    /// A route from a fresh tree search between start and goal on node
    /// \p id's level (ConnectTrees, at most kFirstRound targets drawn
    /// uniformly; if \p restricted, the node's minimum lifted, the trees
    /// grown from its valid ends toward targets about the stretch between
    /// them, or the lift itself where it is valid all along: LiftedRoute),
    /// its generator seeded by the node and the expansion's count of such
    /// searches, for a first search whose roadmap offers fewer routes of
    /// no known class than it has cores (RRT-Connect's paths fall into
    /// classes as its random targets pull them, where a young roadmap often
    /// holds one class's routes only), or for an early search. Empty when
    /// the trees did not meet (or \p cancel). The roadmaps are left as
    /// they are.
    Path treeRoute(Expansion& e, int id, bool restricted,
                   const ompl::base::PlannerTerminationCondition& cancel);
    /// The tree search's step, a fraction of the visibility radius: steps
    /// of the radius itself ended in collision in 97 of 100 extensions in
    /// the Solovey tee's corridors, one disk wide; at a third of it the
    /// trees met by 4000 samples with seeds 1, 2, 3 and 5 (seed 4's
    /// roadmap joined start and goal on its own), with targets about the
    /// selected minimum (before 8bc050b; not measured again since).
    static constexpr double kTreeStep = 1.0 / 3.0;
    /// Makes the next batch of node \p id's expansion ready in
    /// Expansion::drawn: probes the sparse roadmap for the free samples of
    /// the batch drawn last time, whose validity is checked, while the next
    /// batch (kBatch samples, kBusyBatch while the roadmap takes many) is
    /// drawn and its validity checked, all in one pass on every core
    /// (probing stops at \p cancel). One pass rather than two: on a level
    /// whose checks cost a microsecond, waking the other core for the
    /// validity checks alone cost more than the checks.
    void drawBatch(Expansion& e, int id, const ompl::base::PlannerTerminationCondition& cancel);
    /// Samples drawn, and probed in parallel, at a time.
    static constexpr int kBatch = 64;
    /// Samples drawn at a time after a batch of which the sparse roadmap took
    /// more than a quarter: each sample it takes makes the later samples'
    /// probes stale, and add() redoes their cycle tests on one thread (on
    /// the drones' full level, 754 of them in 1000 samples, a fifth of the
    /// sampling). The batch size changes what a sample costs, never what
    /// the roadmaps become.
    static constexpr int kBusyBatch = 16;
    bool bridge(Expansion& e, const LevelContext& c, std::vector<double>& x);
    /// Reports progress in a phase ("sampling", "minima", ...).
    using Reporter = std::function<void(const char*)>;
    /// Samples until the budget or the stopping rule ends sampling (its
    /// reason) or, under the rule, until \p roundEnd samples (nullopt); with
    /// \p firstAt >= 0, also as soon as the sparse roadmap joins start and
    /// goal after at least \p firstAt samples (nullopt), both counted in
    /// this expansion. Time budgets count
    /// from \p since, the expansion's start.
    std::optional<ExpansionResult::Stop> grow(Expansion& e, int id, long samplesWanted,
                                              long roundEnd, long firstAt,
                                              std::chrono::steady_clock::time_point since,
                                              const ompl::base::PlannerTerminationCondition& cancel,
                                              ExpansionResult& result, ExplorerProgress& pr,
                                              const Reporter& report);
    /// Samples in the stopping rule's first round; each next round doubles.
    static constexpr long kFirstRound = 1000;
    /// Rounds in a row without a new minimum that end sampling.
    static constexpr int kSettleRounds = 2;
    /// Share of a round's free samples the sparse roadmap must take for the
    /// round's minima to be sought and, if none is new, for it to count as
    /// idle (below it, saturation is near and decides).
    static constexpr double kSettleTakeRate = 0.2;
    /// Longest route optimized in a round of sampling that is not the last,
    /// as a multiple of the round's shortest route: a young roadmap reaches
    /// some classes only by long detours, and their minima would fill N
    /// before the roadmap's later rounds give the short routes of others
    /// (four crossing disks: orders in which a disk backs up through the
    /// centre took the places of plain passing orders).
    static constexpr double kRoundRouteSlack = 1.5;
    /// Optimized candidates in a row without a new class, per minimum
    /// wanted (N), that end a search for minima.
    static constexpr int kIdleCandidates = 4;
    /// Most candidates one search for minima optimizes, per minimum wanted.
    static constexpr int kMostCandidates = 12;
    /// Which search for minima findMinima runs.
    enum class Search {
        /// As soon as the roadmap first joins start and goal, and again each
        /// time the samples double (on planar levels until sampling ends,
        /// elsewhere while it lists none): kFirstCandidates routes of no
        /// known class (every minimum listed screens here; on planar levels
        /// among its kFirstRoutes shortest, one per winding signature), so
        /// that a level shows its first minimum, and the others its young
        /// roadmap holds, long before its sampling ends (the paper's
        /// explorer lists each as soon as it has it). Longer routes than
        /// kRoundRouteSlack times the shortest are not kept, except the
        /// shortest route of each winding signature. On planar levels one
        /// of them, mostly the first, fills spare candidates with fresh
        /// tree searches' routes (treeRoute).
        First,
        /// Off the plane, below a minimum, once a node without minima has
        /// drawn kEarlyAt samples in its expansions (due from its first
        /// expansion on) and its roadmap has not joined start and goal:
        /// kFirstCandidates routes (treeRoute) that follow the selected
        /// minimum lifted (LiftedRoute), tree searches repairing the
        /// stretch where the lift collides, so that their minima project
        /// onto it. It lists one minimum at most. A roadmap in many
        /// dimensions joins start and goal late (the drones' full level: a
        /// median 338 samples); the lift is a route at once. Otherwise a
        /// first search.
        Early,
        Round,  ///< At the end of a round of sampling that is not the last.
        Last    ///< Once sampling has ended: the routes left for later too.
    };
    /// Samples after which an off-plane node without minima whose roadmap
    /// has not joined start and goal runs an early search: none, since its
    /// routes need no roadmap.
    static constexpr long kEarlyAt = 0;
    /// Candidates a first search optimizes: one per core.
    static constexpr int kFirstCandidates = 2;
    /// Routes a first search on a planar level screens for them, at most:
    /// it runs at every doubling and must cost little beside the sampling
    /// it interrupts.
    static constexpr int kFirstRoutes = 16;
    /// Fresh tree searches' routes (treeRoute) that a first search on a
    /// planar level tries once its roadmap's routes are screened, while it
    /// has a candidate to spare, until one search of the expansion has.
    static constexpr int kFirstTreeRoutes = 2;
    /// Finds the minima of node \p id's roadmap (see ExplorerMinima.cpp).
    /// Routes longer than kRoundRouteSlack times the shortest are left for
    /// a later round unless this is the last \p search, where they come after
    /// the shorter ones: where N minima are wanted, short classes first.
    void findMinima(Expansion& e, int id, const ompl::base::PlannerTerminationCondition& cancel,
                    ExpansionResult& result, const MinimumCallback& onMinimum, Search search);
    /// Polishes (PathOptimizer::polish) the minima the expansion of \p id
    /// shortened, once it has found them all: a listed minimum is polished
    /// as it is found, and a variant that later takes its place is not.
    void polishListed(int id, const ompl::base::PlannerTerminationCondition& cancel,
                      ExpansionResult& result);
    /// Takes out of the tree each minimum under \p id that, shortened after
    /// it was listed, the equivalence test (KnownClasses) now finds of a
    /// sibling's class, and keeps the shorter of the two (the one with
    /// children or expansions, if either has them): a pair that a first
    /// search listed apart can converge as later members and the polish
    /// shorten one (the drones). Recorded in \p result's `joined`.
    void joinConverged(int id, ExpansionResult& result);

    std::shared_ptr<const Scene> scene_;
    std::shared_ptr<const FiberBundle> bundle_;
    ExplorerParams params_;
    std::vector<std::unique_ptr<LevelContext>> contexts_;
    LocalMinimaTree tree_;
    std::map<int, std::unique_ptr<Expansion>> expansions_;
    std::chrono::steady_clock::time_point started_;
    /// Threads for the sampling's checks, started by the first batch.
    std::unique_ptr<class CorePool> cores_;
};

}  // namespace mex
