/// \file ExplorerSampling.cpp
/// Explorer::grow and the samplers it draws from (paper Alg. 1 lines 4-5,
/// Alg. 3): component restriction sampling, the bridge test, and samples
/// drawn in batches whose roadmap checks run on every core. Apart from
/// Explorer.cpp, which runs an expansion's rounds, because it is the
/// expansion's other half with findMinima (ExplorerMinima.cpp).
#include <algorithm>
#include <random>

#include "explorer/CorePool.h"
#include "explorer/Expansion.h"
#include "explorer/Explorer.h"
#include "minima/Deformation.h"
#include "roadmap/DenseRoadmap.h"
#include "roadmap/LiftedRoute.h"
#include "roadmap/SparseRoadmap.h"

namespace ob = ompl::base;

namespace mex {

namespace {

/// Tree-search targets drawn uniformly on \p c's level from \p rng.
TargetSampler uniformTargets(const LevelContext& c, Rng& rng) {
    return [&c, &rng](std::vector<double>& x) {
        x.resize(c.level().reals());
        c.sampler().sample(rng, x.data());
        return true;
    };
}

}  // namespace

bool Explorer::sampleBundle(Expansion& e, int id, Rng& rng, std::vector<double>& x) {
    const MinimumNode& node = tree_.node(id);
    const int k = node.level + 1;
    const LevelContext& top = *contexts_[k];
    x.resize(top.level().reals());
    if (node.parent < 0 && k == 0) {  // the root: uniform on level 1
        top.sampler().sample(rng, x.data());
        return true;
    }
    // Component restriction sampling (paper Alg. 3): a base sample near the
    // selected minimum, a uniform fiber, lifted component by component.
    const LevelContext& base = *contexts_[k - 1];
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> b;
    const DenseRoadmap* baseGraph = denseRoadmap(node.parent);
    const double graphShare = 0.2;
    if (baseGraph && baseGraph->graph().vertexCount() > 2 && u(rng) < graphShare) {
        // Graph sampling: any known free base configuration.
        std::uniform_int_distribution<int> pick(0, baseGraph->graph().capacity() - 1);
        b = baseGraph->graph().config(pick(rng));
    } else {
        // Towards the minimum: a point along it, spread by rho.
        // The minimum resampled once per expansion, not per sample: resampling
        // was a fifth of the sampling on the Bhattacharya square's bundle level,
        // on the one thread.
        if (e.towardsOf != node.path) {
            e.towardsOf = node.path;
            e.towards = resample(base, node.path, 65);
        }
        const Path& one = e.towards;
        const double s = u(rng) * 64.0;
        const int i = std::min(63, static_cast<int>(s));
        b = base.interpolate(one[i], one[i + 1], s - i);
        // Spread by rho: wider spreads reach classes whose projections still
        // deform into the minimum but that loop around the other robots.
        std::normal_distribution<double> n(
            0.0, params_.biasFactor * base.measure() / std::sqrt(double(b.size())));
        for (double& v : b)
            v += n(rng);
    }
    // The epsilon-neighbourhood perturbation helps through narrow passages.
    const double eps = params_.perturbationFactor * base.measure();
    for (double& v : b)
        v += (2.0 * u(rng) - 1.0) * eps;
    base.sampler().normalize(b.data());
    if (!base.isValid(b))
        return false;  // admissible: its lifts would all collide
    std::vector<double> any(x.size()), fiber(bundle_->fiberReals(k - 1));
    top.sampler().sample(rng, any.data());
    bundle_->fiber(k - 1, any.data(), fiber.data());
    bundle_->lift(k - 1, b.data(), fiber.data(), x.data());
    return true;
}

std::optional<ExpansionResult::Stop> Explorer::grow(Expansion& e, int id, long samplesWanted,
                                                    long roundEnd, long firstAt,
                                                    std::chrono::steady_clock::time_point since,
                                                    const ob::PlannerTerminationCondition& cancel,
                                                    ExpansionResult& result, ExplorerProgress& pr,
                                                    const Reporter& report) {
    using Stop = ExpansionResult::Stop;
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
    };
    const bool bySamples = samplesWanted > 0;
    const bool byRule = !bySamples && params_.saturation > 0;
    long quiet = pr.quietSamples;  // consecutive valid samples the sparse roadmap did not take
    const std::array<double, 3> with{params_.biasFactor, params_.perturbationFactor,
                                     params_.bridgeFactor};
    if (with != e.drawnWith)
        e.drawn.clear();
    e.drawnWith = with;
    for (;;) {
        if (cancel)
            return Stop::Cancelled;
        const bool timeUp = params_.budgetSeconds > 0.0 && elapsed() >= params_.budgetSeconds;
        if (bySamples) {
            if (result.samples >= samplesWanted)
                return Stop::Budget;
        } else if (!byRule) {
            // With neither budget set the expansion runs until cancelled (the GUI's "until I stop
            // it").
            if (timeUp)
                return Stop::Budget;
        } else if (quiet >= params_.saturation && e.sparse.solved()) {
            return Stop::Saturated;
        } else if (params_.sampleCap > 0 && result.samples >= params_.sampleCap) {
            return Stop::SampleCap;
        } else if (timeUp) {
            return Stop::TimeCap;
        } else if (result.samples >= roundEnd) {
            return std::nullopt;  // the round is over
        }
        if (e.earlyAt >= 0 && e.samples >= e.earlyAt && !e.sparse.solved())
            return std::nullopt;  // an early search is due
        if (!e.sparse.solved() && e.samples >= e.connectAt) {
            // Under a time cap the search stops at it too: a late search has
            // as many targets as half the samples drawn.
            const double left = params_.budgetSeconds - elapsed();
            const ob::PlannerTerminationCondition stop =
                !bySamples && params_.budgetSeconds > 0.0
                    ? ob::plannerOrTerminationCondition(cancel,
                                                        ob::timedPlannerTerminationCondition(left))
                    : cancel;
            // Stopped part way, it goes on with the targets it owes when
            // the expansion goes on.
            if (connectByTrees(e, id, stop))
                e.connectAt = 2 * e.samples;
        }
        while (e.drawn.empty() || !e.drawn.front().ready)
            drawBatch(e, id, cancel);
        const Expansion::Drawn d = std::move(e.drawn.front());
        e.drawn.pop_front();
        ++result.samples;
        ++e.samples;
        if (d.valid) {
            e.dense.add(d.x);
            // Guards and connectors reset the count, useful cycles do not: the
            // set where two robots touch is a cylinder that the roadmap can
            // circle anywhere along its length, and the three disks of the
            // Bhattacharya square took such cycles until the sample cap, long
            // after every class was in.
            const SparseRoadmap::Added what = e.sparse.add(d.x, &d.probe);
            const bool took = what != SparseRoadmap::Added::Nothing;
            quiet = what == SparseRoadmap::Added::Guard || what == SparseRoadmap::Added::Connector
                        ? 0
                        : quiet + 1;
            pr.quietSamples = quiet;
            ++e.valid;
            e.taken += took ? 1 : 0;
            if (firstAt >= 0 && result.samples >= firstAt && e.sparse.solved())
                return std::nullopt;
        }
        if (result.samples % 64 == 0)
            report("sampling");
    }
}

void Explorer::drawBatch(Expansion& e, int id, const ob::PlannerTerminationCondition& cancel) {
    // Drawn in order with the expansion's generator, so the samples are those
    // of drawing one at a time; the checks of the lifts and the probes are
    // checks only, each a function of its sample and the roadmap as it is, so
    // neither the machine nor the thread count changes what the roadmaps
    // become. The bridge test draws from the generator after a lift
    // collided: with it on, each lift is checked as it is drawn.
    const LevelContext& top = *contexts_[tree_.node(id).level + 1];
    const bool bridging = params_.bridgeFactor > 0.0;
    // The batch drawn last time, its validity checked: probed now, against
    // the roadmap that every sample before it has joined, as when batches
    // were checked and probed at once. Empty on the first call (and after
    // new sampling parameters dropped the drawn samples): that call only
    // draws and checks.
    std::vector<Expansion::Drawn*> pending;  // deque elements stay where they are
    for (auto& d : e.drawn)
        if (!d.ready)
            pending.push_back(&d);
    std::vector<Expansion::Drawn*> lifted;
    const long valid = e.valid - e.validAtBatch, taken = e.taken - e.takenAtBatch;
    const int batch = valid > 0 && 4 * taken > valid ? kBusyBatch : kBatch;
    e.validAtBatch = e.valid;
    e.takenAtBatch = e.taken;
    for (int k = 0; k < batch; ++k) {
        Expansion::Drawn& d = e.drawn.emplace_back();
        if (!sampleBundle(e, id, e.rng, d.x))
            continue;
        if (bridging)
            d.valid = top.isValid(d.x) || bridge(e, top, d.x);
        else
            lifted.push_back(&d);
    }
    std::vector<Expansion::Drawn*> probed;
    std::vector<std::vector<int>> near;
    for (Expansion::Drawn* d : pending)
        if (d->valid) {
            probed.push_back(d);
            near.push_back(e.sparse.near(d->x));  // the index is not thread-safe
        }
    if (!cores_)
        cores_ = std::make_unique<CorePool>();
    // The probes first: they cost most, and the cheap checks after them
    // fill the cores' ends. A probe left out on cancel only means that add()
    // checks it all.
    cores_->forEach(probed.size() + lifted.size(), [&](size_t k) {
        if (k >= probed.size())
            lifted[k - probed.size()]->valid = top.isValid(lifted[k - probed.size()]->x);
        else if (!cancel)
            probed[k]->probe = e.sparse.probe(probed[k]->x, std::move(near[k]));
    });
    for (Expansion::Drawn* d : pending)
        d->ready = true;
}

bool Explorer::connectByTrees(Expansion& e, int id, const ob::PlannerTerminationCondition& stop) {
    const LevelContext& c = *contexts_[tree_.node(id).level + 1];
    if (!e.trees) {
        e.trees = std::make_unique<ConnectTrees>(c, c.level().start, c.level().goal,
                                                 kTreeStep * e.sparse.delta());
        // A generator of its own, seeded by the node (and the seed as the
        // first search begins): the roadmap's samples stay those that the
        // expansion's generator draws without it.
        std::seed_seq seeds{static_cast<unsigned long>(params_.seed),
                            static_cast<unsigned long>(id)};
        e.treesRng.seed(seeds);
    }
    // Targets uniform on the whole level, as many in all as the roadmap has
    // drawn samples. RRT-Connect explores by its Voronoi bias, which needs
    // targets spread over the space: drawn about the selected minimum, where
    // the trees already are, they mostly pulled the trees along it (the
    // tee's full level, `--minima 1`, seeds 1-20: a median 0.068 s to its
    // minimum, 0.037 s with uniform targets, 0.028 s with the path
    // straightened too, ConnectTrees::grow). A path that does not project
    // onto the minimum joins the roadmap all the same; the searches screen
    // its routes as they screen any.
    const Path path =
        e.trees->grow(uniformTargets(c, e.treesRng), e.samples - e.trees->targets(), stop);
    if (path.empty())
        return e.trees->targets() >= e.samples;
    e.sparse.addChain(path);
    for (size_t i = 1; i + 1 < path.size(); ++i)
        e.dense.add(path[i]);
    e.trees.reset();  // joined: the roadmaps take it from here
    return true;
}

Path Explorer::treeRoute(Expansion& e, int id, bool restricted,
                         const ob::PlannerTerminationCondition& cancel) {
    const LevelContext& c = *contexts_[tree_.node(id).level + 1];
    // Apart from the expansion's generator and from the first tree search's,
    // so that the roadmaps' samples stay those drawn without these routes.
    std::seed_seq seeds{static_cast<unsigned long>(params_.seed), static_cast<unsigned long>(id),
                        77ul, e.treeRoutes++};
    Rng rng(seeds);
    ConnectTrees trees(c, c.level().start, c.level().goal, kTreeStep * e.sparse.delta());
    if (!restricted)
        return trees.grow(uniformTargets(c, rng), kFirstRound, cancel);
    // The selected minimum lifted (LiftedRoute): its valid ends seed the
    // trees, which repair the stretch between them toward targets about it.
    const int k = tree_.node(id).level + 1;
    const LevelContext& base = *contexts_[k - 1];
    const LiftedRoute lift(*bundle_, k, base, c, tree_.node(id).path, kTreeStep * e.sparse.delta());
    if (lift.valid())
        return lift.path();
    trees.addChain(true, lift.prefix());
    trees.addChain(false, lift.suffix());
    const double spread = params_.biasFactor * base.measure();
    return trees.grow([&](std::vector<double>& x) { return lift.sampleGap(rng, spread, x); },
                      kFirstRound, cancel);
}

bool Explorer::bridge(Expansion& e, const LevelContext& c, std::vector<double>& x) {
    // Bridge test (Hsu et al. 2003): two colliding ends a short step apart
    // with a free midpoint mark a narrow passage, where uniform samples are rare.
    if (params_.bridgeFactor <= 0.0)
        return false;
    std::normal_distribution<double> n(0.0,
                                       params_.bridgeFactor * c.measure() / std::sqrt(x.size()));
    std::vector<double> y = x;
    for (double& v : y)
        v += n(e.rng);
    c.sampler().normalize(y.data());
    if (c.isValid(y))
        return false;
    std::vector<double> m = c.interpolate(x, y, 0.5);
    if (!c.isValid(m))
        return false;
    x = std::move(m);
    return true;
}

}  // namespace mex
