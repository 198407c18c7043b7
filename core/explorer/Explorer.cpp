#include "explorer/Explorer.h"

#include <algorithm>
#include <optional>

#include "explorer/CorePool.h"
#include "explorer/CpuClock.h"
#include "explorer/Expansion.h"
#include "minima/Cycling.h"
#include "minima/Winding.h"
#include "roadmap/DenseRoadmap.h"
#include "roadmap/SparseRoadmap.h"

namespace ob = ompl::base;

namespace mex {

Explorer::Explorer(std::shared_ptr<const Scene> scene, std::shared_ptr<const FiberBundle> bundle,
                   ExplorerParams params)
    : scene_(std::move(scene)),
      bundle_(std::move(bundle)),
      params_(params),
      started_(std::chrono::steady_clock::now()) {
    for (const Level& l : bundle_->levels())
        contexts_.push_back(std::make_unique<LevelContext>(*scene_, l, params_.resolution));
}

Explorer::~Explorer() = default;

bool Explorer::restoreTree(std::vector<MinimumNode> nodes, std::string* error, int* invalid) {
    int bad = 0;
    for (size_t i = 1; i < nodes.size(); ++i) {
        MinimumNode& n = nodes[i];
        const std::string where = "node " + std::to_string(i) + ": ";
        if (n.level < 0 || n.level >= bundle_->size()) {
            if (error)
                *error = where + "level " + std::to_string(n.level + 1) +
                         " does not exist in bundle '" + bundle_->name() + "'";
            return false;
        }
        const LevelContext& c = *contexts_[n.level];
        if (n.path.empty() || static_cast<int>(n.path.front().size()) != c.level().reals()) {
            if (error)
                *error =
                    where + "its configurations do not fit level " + std::to_string(n.level + 1);
            return false;
        }
        if (c.distance(n.path.front(), c.level().start) > 1e-6 ||
            c.distance(n.path.back(), c.level().goal) > 1e-6) {
            if (error)
                *error = where + "its path does not run from the level's start to its goal";
            return false;
        }
        n.invalid = !c.pathValid(n.path, c.si());
        // The rule may have grown since the session was saved (a robot's
        // turn about itself, 117b5b4): a shortened variant of the node is
        // compared with the flag, so the flag must be today's.
        n.cycling = cycles(*scene_, c, n.path);
        bad += n.invalid && n.joined < 0 ? 1 : 0;
    }
    tree_ = LocalMinimaTree(std::move(nodes));
    expansions_.clear();
    if (invalid)
        *invalid = bad;
    return true;
}

int Explorer::sampleBudget(int k) const {
    if (params_.budgetSamples <= 0)
        return 0;
    const std::vector<int>& perLevel = bundle_->spec().samples;
    if (params_.levelSamples && k >= 0 && k < static_cast<int>(perLevel.size()))
        return perLevel[k];
    return params_.budgetSamples;
}

std::uint64_t Explorer::collisionChecks() const {
    std::uint64_t n = 0;
    for (const auto& c : contexts_)
        n += c->checker().checks();
    return n;
}

const SparseRoadmap* Explorer::sparseRoadmap(int id) const {
    auto it = expansions_.find(id);
    return it == expansions_.end() ? nullptr : &it->second->sparse;
}

const DenseRoadmap* Explorer::denseRoadmap(int id) const {
    auto it = expansions_.find(id);
    return it == expansions_.end() ? nullptr : &it->second->dense;
}

Explorer::Expansion& Explorer::expansionOf(int id) {
    auto& slot = expansions_[id];
    if (!slot) {
        const int level = tree_.node(id).level + 1;
        const LevelContext& c = *contexts_[level];
        // One generator per node, seeded from the scene seed and the node id:
        // the same expansions in the same order give the same tree.
        const unsigned long seed =
            (static_cast<unsigned long>(params_.seed) << 20) ^ (0x5bd1e995ul * (id + 1));
        slot = std::make_unique<Expansion>(c, params_.visibilityFactor * c.measure(), seed);
        slot->sparse.setStartGoal(c.level().start, c.level().goal);
        slot->dense.add(c.level().start);
        slot->dense.add(c.level().goal);
    }
    return *slot;
}

bool Explorer::setParams(const ExplorerParams& p) {
    if (p.resolution != params_.resolution)
        return false;
    params_ = p;
    return true;
}

ExpansionResult Explorer::expand(int id, const ExplorerParams& params,
                                 const ob::PlannerTerminationCondition& cancel,
                                 const ProgressCallback& progress,
                                 const MinimumCallback& onMinimum) {
    if (!setParams(params)) {
        ExpansionResult result;
        result.status = ExpansionResult::Status::Invalid;
        result.message = "the levels were built with motion-check resolution " +
                         std::to_string(params_.resolution) +
                         "; another resolution needs a new explorer";
        return result;
    }
    return expand(id, cancel, progress, onMinimum);
}

ExpansionResult Explorer::expand(int id, const ob::PlannerTerminationCondition& cancel,
                                 const ProgressCallback& progress,
                                 const MinimumCallback& onMinimum) {
    ExpansionResult result;
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    if (id < 0 || id >= tree_.size()) {
        result.status = ExpansionResult::Status::Invalid;
        result.message = "no node " + std::to_string(id);
        return result;
    }
    const int k = tree_.node(id).level + 1;
    if (k >= bundle_->size()) {
        result.status = ExpansionResult::Status::TopLevel;
        result.message = "the node is a minimum of the full problem; there is no level above it";
        return result;
    }
    const LevelContext& c = *contexts_[k];
    for (const auto* what : {"start", "goal"}) {
        const auto& x = std::string(what) == "start" ? c.level().start : c.level().goal;
        const std::string hit = c.checker().firstCollision(x.data());
        if (!hit.empty() || !c.isValid(x)) {
            result.status = ExpansionResult::Status::Invalid;
            result.message = std::string(what) + " is in collision on level " +
                             std::to_string(k + 1) +
                             (hit.empty() ? " (outside the bounds)" : " (" + hit + ")");
            return result;
        }
    }
    Expansion& e = expansionOf(id);
    tree_.node(id).expansions++;
    const std::uint64_t checks0 = collisionChecks();
    struct CountChecks {
        ExpansionResult& r;
        const Explorer& ex;
        std::uint64_t from;
        ~CountChecks() { r.collisionChecks = ex.collisionChecks() - from; }
    } countChecks{result, *this, checks0};

    ExplorerProgress pr;
    pr.node = id;
    pr.level = k;
    const int samplesWanted = sampleBudget(k);
    const bool byRule = samplesWanted <= 0 && params_.saturation > 0;
    pr.budget = samplesWanted > 0 ? 0.0 : params_.budgetSeconds;
    pr.sampleBudget = samplesWanted;
    pr.saturation = byRule ? params_.saturation : 0;
    pr.sampleCap = byRule ? params_.sampleCap : 0;
    pr.settleRounds = byRule ? kSettleRounds : 0;
    const Reporter report = [&](const char* phase) {
        if (!progress)
            return;
        pr.samples = result.samples;
        pr.totalSamples = e.samples;
        pr.denseVertices = e.dense.graph().vertexCount();
        pr.sparseVertices = e.sparse.graph().vertexCount();
        pr.sparseEdges = e.sparse.graph().edgeCount();
        pr.minima = static_cast<int>(tree_.node(id).children.size());
        pr.elapsed = elapsed();
        pr.phase = phase;
        progress(pr);
    };

    // 1. Grow the roadmaps (Alg. 1 lines 4-5) until the budget is spent or,
    // under the stopping rule, until more sampling stops paying: the sparse
    // roadmap saturates, or rounds of doubling size give no new minimum
    // (their minima are found as they end, steps 2-3 below).
    bool minimaDone = false;
    long roundEnd = byRule ? kFirstRound : -1;
    long roundValid0 = e.valid, roundTaken0 = e.taken;  // at the round's start
    // First searches (Search::First): as soon as the roadmap joins start and
    // goal, then each time the samples double, a few candidates of no known
    // class, so that a level shows its minima long before its sampling ends
    // (a re-expansion waits for the samples it had to double). Off the plane
    // only until one is listed: nothing there certifies that a young
    // roadmap's minimum is another class than one listed (going on, the
    // torso's level listed four minima where every other run lists two, the
    // paper's count), and the rounds' searches see more.
    // The rounds and the budget go on as before, and a round that seeks
    // minima makes the next first search wait for the next round's end.
    const bool planar = allRigidPlanar(c.level());
    // Off the plane, below a minimum, before the first sample, an early
    // search: the minimum lifted, repaired by tree searches where it
    // collides (Search::Early). The drones' full level joins start and goal
    // after a median 338 samples; the lift is a route there at once. Not at
    // the root: there the trees' uniform routes follow no minimum (the drone
    // scene's arm level, searched so, led its seed 3 to a second level whose
    // drone passes the arms one way where the paper has two).
    if (!planar && k > 0 && e.samples == 0 && tree_.node(id).children.empty())
        e.earlyAt = kEarlyAt;
    long firstAt = tree_.node(id).children.empty() ? 0 : planar ? std::max(e.samples, 1l) : -1;
    size_t addedAtRound = 0;
    for (;;) {
        const double before = elapsed(), cpuBefore = processCpuSeconds();
        const auto stop =
            grow(e, id, samplesWanted, roundEnd, firstAt, t0, cancel, result, pr, report);
        result.samplingSeconds += elapsed() - before;
        result.samplingCpuSeconds += processCpuSeconds() - cpuBefore;
        minimaDone = false;
        if (stop) {
            result.stop = *stop;
            break;
        }
        bool roundSearch = false;
        if (roundEnd >= 0 && result.samples >= roundEnd) {
            // Rounds decide only while the roadmap still takes many of its
            // samples: in high dimension it never saturates, and rounds
            // without a new minimum are the only end. Where it nears
            // saturation, saturation decides (the tee's second level finds
            // its second minimum at 5x the samples of its first) and minima
            // wait for it.
            const long valid = e.valid - roundValid0;
            const bool farFromSaturation =
                valid > 0 && static_cast<double>(e.taken - roundTaken0) >= kSettleTakeRate * valid;
            roundSearch = e.sparse.solved() && farFromSaturation;
            roundEnd = 2 * result.samples;
            roundValid0 = e.valid;
            roundTaken0 = e.taken;
        }
        if (!roundSearch && e.earlyAt >= 0 && e.samples >= e.earlyAt) {
            e.earlyAt = -1;
            if (!e.sparse.solved() && tree_.node(id).children.empty()) {
                report("minima");
                findMinima(e, id, cancel, result, onMinimum, Search::Early);
                // Off the plane the first searches end once one is listed.
                if (!result.added.empty())
                    firstAt = -1;
                if (static_cast<int>(result.added.size()) >= params_.minimaPerExpansion) {
                    result.stop = ExpansionResult::Stop::Enough;
                    minimaDone = true;
                    break;
                }
                continue;
            }
        }
        if (!roundSearch) {
            if (firstAt < 0 || result.samples < firstAt || !e.sparse.solved())
                continue;
            // The roadmap is left as it is (its reducible faces too): the
            // rounds after see the roadmap they would have seen without it.
            report("minima");
            findMinima(e, id, cancel, result, onMinimum, Search::First);
            firstAt = planar || result.added.empty() ? 2 * std::max(result.samples, 1l) : -1;
            if (static_cast<int>(result.added.size()) >= params_.minimaPerExpansion) {
                result.stop = ExpansionResult::Stop::Enough;
                minimaDone = true;
                break;
            }
            continue;
        }
        report("minima");
        e.sparse.removeReducibleFaces(cancel);
        findMinima(e, id, cancel, result, onMinimum, Search::Round);
        minimaDone = true;
        if (planar && firstAt >= 0)
            firstAt = roundEnd;
        // New since the last round that counted, first searches included:
        // a first minimum makes its round a paying one.
        pr.idleRounds = result.added.size() > addedAtRound ? 0 : pr.idleRounds + 1;
        addedAtRound = result.added.size();
        if (static_cast<int>(result.added.size()) >= params_.minimaPerExpansion) {
            result.stop = ExpansionResult::Stop::Enough;
            break;
        }
        if (pr.idleRounds >= kSettleRounds) {
            result.stop = ExpansionResult::Stop::Settled;
            // The last round: the long routes left for later get their turn.
            findMinima(e, id, cancel, result, onMinimum, Search::Last);
            break;
        }
    }
    // Cancelled is cancelled, whatever was listed by then (a first search
    // may have): those minima stay in the tree, and the message says so.
    auto kept = [&] {
        return result.added.empty()
                   ? std::string()
                   : "; " + std::to_string(result.added.size()) + " new minima kept";
    };
    if (cancel) {
        result.status = ExpansionResult::Status::Cancelled;
        result.seconds = elapsed();
        result.message = "cancelled after " + std::to_string(result.samples) + " samples" + kept();
        return result;
    }
    if (!minimaDone) {
        report("simplifying");
        // 2. Remove reducible faces (line 6).
        e.sparse.removeReducibleFaces(cancel);
        if (!e.sparse.solved()) {
            result.status = ExpansionResult::Status::Infeasible;
            result.seconds = elapsed();
            result.message = "no path from start to goal on level " + std::to_string(k + 1) +
                             " after " + std::to_string(e.samples) + " samples (infeasible so far)";
            return result;
        }
        // 3. Update the tree (line 7).
        report("minima");
        findMinima(e, id, cancel, result, onMinimum, Search::Last);
    }
    report("polishing");
    polishListed(id, cancel, result);
    if (!cancel)
        joinConverged(id, result);
    result.seconds = elapsed();
    if (cancel) {
        result.status = ExpansionResult::Status::Cancelled;
        result.message = "cancelled while optimizing paths" + kept();
    } else {
        result.status = result.added.empty() ? ExpansionResult::Status::NoneNew
                                             : ExpansionResult::Status::Found;
        result.message =
            std::to_string(result.added.size()) + " new minima on level " + std::to_string(k + 1);
        if (result.cyclingHidden > 0)  // say so: hidden is not the same as absent
            result.message += " (" + std::to_string(result.cyclingHidden) +
                              " cycling hidden; show_cycling lists them)";
        if (!result.joined.empty())  // the front ends were told of them
            result.message += "; " + std::to_string(result.joined.size()) +
                              " taken out, shortened into a sibling's class";
    }
    report("done");
    return result;
}

}  // namespace mex
