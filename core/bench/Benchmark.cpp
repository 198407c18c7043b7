#include "bench/Benchmark.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <algorithm>
#include <chrono>
#include <ctime>

#include "bench/ClassCount.h"
#include "bench/Fidelity.h"
#include "collision/CollisionChecker.h"
#include "collision/CollisionGeometry.h"
#include "explorer/Explorer.h"
#include "minima/Deformation.h"
#include "minima/KnownClasses.h"
#include "minima/PathOptimizer.h"
#include "roadmap/DenseRoadmap.h"
#include "roadmap/SparseRoadmap.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace mex {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::shared_ptr<const FiberBundle> buildOrThrow(const Scene& scene, const BundleSpec& spec) {
    Diagnostics d;
    auto fb = FiberBundle::build(scene, spec, d);
    if (!fb)
        throw LoadError(d);
    return fb;
}

/// Appends to \p out, at time \p t, the classes \p classes counted since
/// \p out was last brought up to date.
void recordNew(const ClassCount& classes, double t,
               std::vector<std::pair<double, std::string>>& out) {
    while (out.size() < classes.seen().size())
        out.emplace_back(t, classes.seen()[out.size()]);
}

}  // namespace

int joinedByOwnTest(const Scene& scene, const LevelContext& context,
                    const std::vector<Path>& paths) {
    KnownClasses known(scene, context, kSameMinimumTube * context.measure());
    int joined = 0;
    for (const Path& p : paths) {
        if (known.find(p) >= 0)
            ++joined;
        else
            known.add(p);
    }
    return joined;
}

ExplorerRun runExplorer(std::shared_ptr<const Scene> scene, const BundleSpec& spec,
                        ExplorerParams params, unsigned seed, double watchdogSeconds) {
    params.seed = seed;
    Explorer ex(scene, buildOrThrow(*scene, spec), params);
    ExplorerRun run;
    run.seed = seed;
    const auto t0 = Clock::now();
    int node = 0;
    for (;;) {
        LevelStats st;
        st.level = ex.tree().node(node).level + 1;
        st.dof = ex.bundle().levels()[st.level].dof();
        st.expected =
            st.level < static_cast<int>(spec.expected.size()) ? spec.expected[st.level] : -1;
        const auto tl = Clock::now();
        const double cpu0 = processCpuSeconds();
        double best = 0.0;
        ClassCount classes(*scene, ex.bundle().levels()[st.level]);
        auto onMinimum = [&](int id) {
            const double t = since(tl);
            const int count = classes.count(static_cast<int>(ex.tree().node(node).children.size()),
                                            ex.tree().node(id).path);
            if (st.timeToFirst < 0) {
                st.timeToFirst = t;
                st.samplesToFirst = ex.tree().node(id).samplesWhenFound;
            }
            if (st.expected > 0 && count >= st.expected && st.timeToExpected < 0) {
                st.timeToExpected = t;
                st.expectedClasses = classes.seen();
            }
            const double c = ex.tree().node(id).cost;
            best = best == 0.0 ? c : std::min(best, c);
            st.minimaOverTime.emplace_back(t, count);
            st.costOverTime.emplace_back(t, best);
        };
        const auto r = ex.expand(
            node,
            watchdogSeconds > 0.0
                ? ob::timedPlannerTerminationCondition(std::max(0.0, watchdogSeconds - since(t0)))
                : ob::plannerNonTerminatingCondition(),
            {}, onMinimum);
        run.hung = r.status == ExpansionResult::Status::Cancelled;
        st.seconds = since(tl);
        st.cpuSeconds = processCpuSeconds() - cpu0;
        st.samplingSeconds = r.samplingSeconds;
        st.samplingCpuSeconds = r.samplingCpuSeconds;
        st.status = statusName(r.status);
        st.samples = r.samples;
        st.collisionChecks = r.collisionChecks;
        st.minima = static_cast<int>(ex.tree().node(node).children.size());
        std::vector<Path> found;
        for (int child : ex.tree().node(node).children)
            found.push_back(ex.tree().node(child).path);
        st.classes = oracleClasses(*scene, ex.bundle().levels()[st.level], found);
        st.ownJoined = joinedByOwnTest(*scene, ex.level(st.level), found);
        st.bestCost = best;
        if (const auto* s = ex.sparseRoadmap(node)) {
            st.sparseVertices = s->graph().vertexCount();
            st.sparseEdges = s->graph().edgeCount();
        }
        if (const auto* d = ex.denseRoadmap(node))
            st.denseVertices = d->graph().vertexCount();
        run.levels.push_back(st);
        if (run.hung)
            break;
        const int next = ex.tree().cheapestChild(node);
        if (next < 0 || ex.tree().node(next).level + 1 >= ex.bundle().size())
            break;
        node = next;
    }
    run.seconds = since(t0);
    return run;
}

BaselineRun runRrtRestarts(std::shared_ptr<const Scene> scene, const ExplorerParams& params,
                           unsigned seed, double seconds, int expected) {
    const auto fb = buildOrThrow(*scene, scene->fullBundle());
    const LevelContext c(*scene, fb->levels().front(), params.resolution);
    const PathOptimizer optimizer(c);
    BaselineRun run;
    run.seed = seed;
    std::vector<Path> kept;
    ClassCount classes(*scene, c.level());
    const auto t0 = Clock::now();
    auto pdef = std::make_shared<ob::ProblemDefinition>(c.si());
    pdef->setStartAndGoalStates(c.state(c.level().start).get(), c.state(c.level().goal).get());
    unsigned long attempt = 0;
    while (since(t0) < seconds) {
        og::RRTConnect planner(c.si());
        planner.setProblemDefinition(pdef);
        planner.setup();
        pdef->clearSolutionPaths();
        const double left = seconds - since(t0);
        if (planner.solve(ob::timedPlannerTerminationCondition(left)) !=
            ob::PlannerStatus::EXACT_SOLUTION)
            continue;
        ++run.solutions;
        auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
        Path raw;
        for (size_t i = 0; i < path->getStateCount(); ++i)
            raw.push_back(c.reals(path->getState(i)));
        const Path opt =
            optimizer.optimize(raw, (static_cast<unsigned long>(seed) << 16) + ++attempt);
        if (opt.empty() || since(t0) > seconds)
            continue;
        bool known = false;
        for (const Path& k : kept)
            known = known || deformable(c, k, opt);
        if (known)
            continue;
        kept.push_back(opt);
        const double t = since(t0);
        run.minimaOverTime.emplace_back(t, static_cast<int>(kept.size()));
        const int count = classes.count(static_cast<int>(kept.size()), opt);
        recordNew(classes, t, run.classesOverTime);
        if (expected > 0 && count >= expected && run.timeToExpected < 0)
            run.timeToExpected = t;
    }
    run.distinctMinima = static_cast<int>(kept.size());
    run.classes = oracleClasses(*scene, c.level(), kept);
    run.seconds = since(t0);
    return run;
}

BaselineRun runSingleLevel(std::shared_ptr<const Scene> scene, ExplorerParams params, unsigned seed,
                           double seconds, int expected) {
    params.seed = seed;
    Explorer ex(scene, buildOrThrow(*scene, scene->fullBundle()), params);
    const Level& level = ex.bundle().levels().front();
    BaselineRun run;
    run.seed = seed;
    // Its expected count in oracle classes where the oracle applies, as ours
    // and baseline A's.
    ClassCount classes(*scene, level);
    const auto t0 = Clock::now();
    do {
        const auto r =
            ex.expand(0, ob::timedPlannerTerminationCondition(std::max(0.0, seconds - since(t0))),
                      {}, [&](int id) {
                          const int n = static_cast<int>(ex.tree().node(0).children.size());
                          const double t = since(t0);
                          run.minimaOverTime.emplace_back(t, n);
                          const int count = classes.count(n, ex.tree().node(id).path);
                          recordNew(classes, t, run.classesOverTime);
                          if (expected > 0 && count >= expected && run.timeToExpected < 0)
                              run.timeToExpected = t;
                      });
        run.solutions += static_cast<int>(r.added.size());
        if (r.status == ExpansionResult::Status::Invalid ||
            r.status == ExpansionResult::Status::Cancelled)
            break;
    } while (since(t0) < seconds);
    run.distinctMinima = static_cast<int>(ex.tree().node(0).children.size());
    std::vector<Path> found;
    for (int child : ex.tree().node(0).children)
        found.push_back(ex.tree().node(child).path);
    run.classes = oracleClasses(*scene, level, found);
    run.seconds = since(t0);
    return run;
}

double timeToClasses(const BaselineRun& run, const std::vector<std::string>& classes) {
    if (classes.empty())
        return -1.0;
    double latest = 0.0;
    for (const std::string& name : classes) {
        const auto found =
            std::find_if(run.classesOverTime.begin(), run.classesOverTime.end(),
                         [&](const std::pair<double, std::string>& c) { return c.second == name; });
        if (found == run.classesOverTime.end())
            return -1.0;
        latest = std::max(latest, found->first);
    }
    return latest;
}

CollisionThroughput measureCollision(const Scene& scene, long configs, unsigned seed) {
    const auto fb = buildOrThrow(scene, scene.fullBundle());
    const Level& level = fb->levels().front();
    CollisionChecker checker(scene, level);
    ConfigurationSampler sampler(scene, level);
    Rng rng(seed);
    std::vector<std::vector<double>> xs(static_cast<size_t>(configs),
                                        std::vector<double>(level.reals()));
    for (auto& x : xs)
        sampler.sample(rng, x.data());

    // The raw FCL side: every shape of every robot against every obstacle and
    // every other robot's shapes, and the same self-collision pairs.
    struct Item {
        const LevelComponent* comp;
        const Robot* robot;
        std::vector<std::pair<int, std::shared_ptr<const CollisionGeometry>>> shapes;
        std::vector<std::pair<int, int>> self;
    };
    std::vector<Item> items;
    for (const LevelComponent& c : level.components) {
        Item it{&c, &scene.robots[c.robot], {}, {}};
        for (size_t l = 0; l < c.model->links().size(); ++l)
            for (const Shape& s : c.model->links()[l].collisions)
                it.shapes.emplace_back(static_cast<int>(l), CollisionGeometry::make(s));
        items.push_back(std::move(it));
    }
    std::vector<std::shared_ptr<const CollisionGeometry>> obstacles;
    for (const Obstacle& o : scene.obstacles)
        obstacles.push_back(CollisionGeometry::make(o.shape));
    auto fclHit = [](const CollisionGeometry& a, const Eigen::Isometry3d& ta,
                     const CollisionGeometry& b, const Eigen::Isometry3d& tb) {
        fcl::CollisionRequestd req;
        fcl::CollisionResultd res;
        fcl::collide(a.fcl.get(), ta, b.fcl.get(), tb, req, res);
        return res.isCollision();
    };
    std::vector<std::vector<Eigen::Isometry3d>> poses(items.size());
    std::vector<Eigen::Isometry3d> links;
    auto place = [&](const std::vector<double>& x) {
        for (size_t i = 0; i < items.size(); ++i) {
            items[i].comp->linkPoses(scene, x.data(), links);
            poses[i].clear();
            for (const auto& [l, g] : items[i].shapes)
                poses[i].push_back(links[l] * g->shape.origin);
        }
    };
    // Self pairs as the checker makes them: not joined, not touching at zero.
    std::vector<double> zero(level.reals(), 0.0);
    for (const auto& c : level.components)
        if (c.space.kind == SpaceKind::SE3 || c.space.kind == SpaceKind::SE3Rn)
            zero[c.offset + 6] = 1.0;
    place(zero);
    CollisionThroughput out;
    for (size_t i = 0; i < items.size(); ++i) {
        auto& it = items[i];
        for (size_t a = 0; a < it.shapes.size(); ++a)
            for (size_t b = a + 1; b < it.shapes.size(); ++b) {
                const int la = it.shapes[a].first, lb = it.shapes[b].first;
                if (la == lb || it.comp->model->adjacent(la, lb))
                    continue;
                if (fclHit(*it.shapes[a].second, poses[i][a], *it.shapes[b].second, poses[i][b]))
                    continue;
                it.self.emplace_back(static_cast<int>(a), static_cast<int>(b));
            }
        out.pairs += static_cast<int>(it.shapes.size() * obstacles.size() + it.self.size());
        for (size_t j = 0; j < i; ++j)
            out.pairs += static_cast<int>(it.shapes.size() * items[j].shapes.size());
    }
    auto raw = [&](const std::vector<double>& x) {
        place(x);
        for (size_t i = 0; i < items.size(); ++i) {
            for (size_t s = 0; s < items[i].shapes.size(); ++s)
                for (size_t o = 0; o < obstacles.size(); ++o)
                    if (fclHit(*items[i].shapes[s].second, poses[i][s], *obstacles[o],
                               obstacles[o]->shape.origin))
                        return true;
            for (const auto& [a, b] : items[i].self)
                if (fclHit(*items[i].shapes[a].second, poses[i][a], *items[i].shapes[b].second,
                           poses[i][b]))
                    return true;
            for (size_t j = 0; j < i; ++j)
                for (size_t s = 0; s < items[i].shapes.size(); ++s)
                    for (size_t t = 0; t < items[j].shapes.size(); ++t)
                        if (fclHit(*items[i].shapes[s].second, poses[i][s],
                                   *items[j].shapes[t].second, poses[j][t]))
                            return true;
        }
        return false;
    };
    std::vector<char> ours(xs.size()), theirs(xs.size());
    auto t0 = Clock::now();
    for (size_t k = 0; k < xs.size(); ++k)
        ours[k] = checker.isValid(xs[k].data());
    const double tOurs = since(t0);
    t0 = Clock::now();
    for (size_t k = 0; k < xs.size(); ++k)
        theirs[k] = !raw(xs[k]);
    const double tFcl = since(t0);
    out.checks = configs;
    out.checkerPerSecond = configs / std::max(tOurs, 1e-9);
    out.fclPerSecond = configs / std::max(tFcl, 1e-9);
    long disagree = 0;
    for (size_t k = 0; k < xs.size(); ++k)
        disagree += ours[k] != theirs[k];
    // FCL's GJK and the closed forms may differ on contacts within rounding.
    out.agree = disagree <= configs / 1000;
    return out;
}

}  // namespace mex
