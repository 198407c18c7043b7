#include "minima/PathOptimizer.h"

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "minima/Deformation.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace mex {

namespace {

/// OMPL's simplifier with its random generator seeded by us: OMPL seeds each
/// generator from a process-wide sequence, which would make results depend
/// on how many generators were made before.
class SeededSimplifier : public og::PathSimplifier {
  public:
    SeededSimplifier(const ob::SpaceInformationPtr& si, unsigned long seed)
        : og::PathSimplifier(si) {
        rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed));
    }
};

og::PathGeometric toOmpl(const LevelContext& c, const Path& p) {
    og::PathGeometric g(c.si());
    for (const auto& x : p)
        g.append(c.state(x).get());  // append copies the state
    return g;
}

Path fromOmpl(const LevelContext& c, const og::PathGeometric& g) {
    Path p;
    for (size_t i = 0; i < g.getStateCount(); ++i)
        p.push_back(c.reals(g.getState(i)));
    return p;
}

}  // namespace

PathOptimizer::PathOptimizer(const LevelContext& context) : context_(context) {}

bool PathOptimizer::partialShortcut(Path& path, std::mt19937_64& rng) const {
    const auto& comps = context_.level().components;
    if (path.size() < 3 || comps.size() < 2)
        return false;
    std::uniform_int_distribution<size_t> pick(0, path.size() - 1);
    size_t i = pick(rng), j = pick(rng);
    if (i > j)
        std::swap(i, j);
    if (j < i + 2)
        return false;
    const LevelComponent& c =
        comps[std::uniform_int_distribution<size_t>(0, comps.size() - 1)(rng)];
    const int lo = c.offset, hi = c.offset + c.space.reals();
    Path candidate = path;
    for (size_t k = i + 1; k < j; ++k) {
        const double t = double(k - i) / double(j - i);
        const std::vector<double> line = context_.interpolate(path[i], path[j], t);
        for (int r = lo; r < hi; ++r)
            candidate[k][r] = line[r];
    }
    double before = 0.0, after = 0.0;
    for (size_t k = i + 1; k <= j; ++k) {
        before += context_.distance(path[k - 1], path[k]);
        after += context_.distance(candidate[k - 1], candidate[k]);
    }
    if (after >= before - 1e-9)
        return false;
    for (size_t k = i + 1; k <= j; ++k)
        if (!context_.checkMotion(candidate[k - 1], candidate[k]))
            return false;
    path = std::move(candidate);
    return true;
}

void PathOptimizer::tighten(Path& path, const ob::SpaceInformationPtr& si,
                            const ob::PlannerTerminationCondition& ptc, int maxPasses) const {
    const double length = context_.length(path);
    if (path.size() < 2 || length <= 0.0)
        return;
    const double step = std::max(
        length / 48.0, 2.0 * context_.si()->getStateSpace()->getLongestValidSegmentLength());
    Path fine{path.front()};
    for (size_t i = 1; i < path.size(); ++i) {
        const int n = std::max(
            1, static_cast<int>(std::ceil(context_.distance(path[i - 1], path[i]) / step)));
        for (int k = 1; k <= n; ++k)
            fine.push_back(k == n ? path[i]
                                  : context_.interpolate(path[i - 1], path[i], double(k) / n));
    }
    for (int pass = 0; pass < maxPasses && !ptc; ++pass) {
        bool moved = false;
        for (size_t i = 1; i + 1 < fine.size(); ++i) {
            const auto mid = context_.interpolate(fine[i - 1], fine[i + 1], 0.5);
            const double before =
                context_.distance(fine[i - 1], fine[i]) + context_.distance(fine[i], fine[i + 1]);
            for (double blend : {1.0, 0.5, 0.25}) {
                auto cand = blend == 1.0 ? mid : context_.interpolate(fine[i], mid, blend);
                const double after =
                    context_.distance(fine[i - 1], cand) + context_.distance(cand, fine[i + 1]);
                if (after >= before - 1e-9 * length)
                    break;
                if (context_.checkMotion(fine[i - 1], cand, si) &&
                    context_.checkMotion(cand, fine[i + 1], si)) {
                    fine[i] = std::move(cand);
                    // Only a real gain earns another pass: creeping moves cost
                    // checks and change nothing that matters.
                    moved = moved || before - after > 1e-5 * length;
                    break;
                }
            }
        }
        if (!moved)
            break;
    }
    path = std::move(fine);
}

Path PathOptimizer::optimize(const Path& input, unsigned long seed,
                             const ob::PlannerTerminationCondition& ptc) const {
    if (input.size() < 2)
        return input;
    SeededSimplifier simplifier(context_.si(), seed);
    std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ull);
    og::PathGeometric path = toOmpl(context_, input);
    double length = path.length();
    for (int round = 0; round < 30 && !ptc; ++round) {
        simplifier.reduceVertices(path, 0, 0, 0.33);
        simplifier.shortcutPath(path, 0, 0, 0.33, 0.005);
        Path flat = fromOmpl(context_, path);
        for (int k = 0; k < 40 && !ptc; ++k)
            partialShortcut(flat, rng);
        tighten(flat, context_.si(), ptc);
        path = toOmpl(context_, flat);
        simplifier.collapseCloseVertices(path);
        const double now = path.length();
        const bool converged = length - now < kConverged * length;
        length = now;
        if (converged && round >= 2)
            break;
    }
    return certify(input, fromOmpl(context_, path), ptc);
}

Path PathOptimizer::certify(const Path& input, Path path,
                            const ob::PlannerTerminationCondition& ptc) const {
    const auto& fine = context_.fineSi();
    if (context_.pathValid(path, fine))
        return path;
    // Tightened paths touch obstacles at the coarse resolution. Back off
    // toward the input (same class) until the fine resolution accepts it,
    // then tighten again with fine checks only.
    if (!context_.pathValid(input, fine))
        return {};
    const int n = std::max<int>(static_cast<int>(path.size()), 32);
    const Path a = resample(context_, path, n);
    const Path b = resample(context_, input, n);
    for (double lambda : {0.01, 0.02, 0.04, 0.08, 0.16, 0.32, 0.64}) {
        Path blend;
        for (int i = 0; i < n; ++i)
            blend.push_back(context_.interpolate(a[i], b[i], lambda));
        if (!context_.pathValid(blend, fine))
            continue;
        tighten(blend, fine, ptc, 8);
        return blend;
    }
    // Resampling may move points of a grazing path into contact; the input
    // itself passed the fine check.
    Path kept = input;
    tighten(kept, fine, ptc, 8);
    return kept;
}

}  // namespace mex
