#include "minima/PathOptimizer.h"

#include <algorithm>
#include <cmath>

#include "minima/Deformation.h"
#include "minima/FineDetour.h"
#include "minima/Winding.h"

namespace ob = ompl::base;

namespace mex {

namespace {

/// Sum of the motion lengths of path[i..j].
double stretchLength(const LevelContext& c, const Path& path, size_t i, size_t j) {
    double sum = 0.0;
    for (size_t k = i + 1; k <= j; ++k)
        sum += c.distance(path[k - 1], path[k]);
    return sum;
}

Path stretch(const Path& path, size_t i, size_t j) {
    return Path(path.begin() + static_cast<long>(i), path.begin() + static_cast<long>(j) + 1);
}

/// i+1 .. j, middle first, then alternately toward either end: a bump
/// moves the middle waypoints most, so a collision is found there first.
std::vector<size_t> middleOut(size_t i, size_t j) {
    std::vector<size_t> order;
    const size_t lo = i + 1, mid = (lo + j) / 2;
    for (size_t d = 0; order.size() < j - i; ++d) {
        if (mid + d <= j)
            order.push_back(mid + d);
        if (d > 0 && mid >= lo + d)
            order.push_back(mid - d);
    }
    return order;
}

/// path[i..j] with the reals [lo, hi) (one robot, or one part of it) moved
/// onto the straight motion from path[i] to path[j], the others as they are.
Path withStraightPart(const LevelContext& c, const Path& path, size_t i, size_t j, int lo, int hi) {
    Path sub = stretch(path, i, j);
    for (size_t k = 1; k + 1 < sub.size(); ++k) {
        const std::vector<double> line = c.interpolate(path[i], path[j], double(k) / double(j - i));
        std::copy(line.begin() + lo, line.begin() + hi, sub[k].begin() + lo);
    }
    return sub;
}

}  // namespace

PathOptimizer::PathOptimizer(const LevelContext& context)
    : context_(context), detours_(allRigidPlanar(context.level())) {}

int PathOptimizer::sweepRungs(const Path& sub) const {
    const double step = 4.0 * context_.si()->getStateSpace()->getLongestValidSegmentLength();
    return std::clamp(static_cast<int>(std::ceil(context_.length(sub) / step)) + 1, 4, 32);
}

bool PathOptimizer::shortcut(Path& path, std::mt19937_64& rng,
                             const ob::SpaceInformationPtr& si) const {
    if (path.size() < 3)
        return false;
    const size_t range = std::max<size_t>(2, path.size() / 3);
    const size_t i = std::uniform_int_distribution<size_t>(0, path.size() - 3)(rng);
    const size_t j =
        std::min(path.size() - 1, i + 2 + std::uniform_int_distribution<size_t>(0, range - 2)(rng));
    const double before = stretchLength(context_, path, i, j);
    if (context_.distance(path[i], path[j]) >= before - 1e-9 * before)
        return false;
    if (!context_.checkBetween(path[i], path[j], si))  // waypoints are valid
        return false;
    // A valid straight line can still jump across an obstacle (the free line
    // through a gap is a shortcut of the route around a pillar): the old
    // stretch must sweep onto the new one through free space.
    const Path old = stretch(path, i, j);
    if (!sweepsFree(context_, old, {path[i], path[j]}, sweepRungs(old), si))
        return false;
    path.erase(path.begin() + static_cast<long>(i) + 1, path.begin() + static_cast<long>(j));
    return true;
}

bool PathOptimizer::partialShortcut(Path& path, std::mt19937_64& rng,
                                    const ob::SpaceInformationPtr& si) const {
    const auto& comps = context_.level().components;
    if (path.size() < 3 || comps.empty() || (comps.size() < 2 && comps[0].space.parts().size() < 2))
        return false;
    std::uniform_int_distribution<size_t> pick(0, path.size() - 1);
    size_t i = pick(rng), j = pick(rng);
    if (i > j)
        std::swap(i, j);
    if (j < i + 2)
        return false;
    const LevelComponent& c =
        comps[std::uniform_int_distribution<size_t>(0, comps.size() - 1)(rng)];
    int lo = c.offset, hi = c.offset + c.space.reals();
    // Every other time (a lone robot always) one part alone, as a drone's
    // rotation: the drones kept turns of 0.014-0.041 rad by the trunk.
    const auto parts = c.space.parts();
    const int n = static_cast<int>(parts.size()), whole = comps.size() > 1 ? -n : 0;
    if (const int part = n > 1 ? std::uniform_int_distribution<int>(whole, n - 1)(rng) : -1;
        part >= 0) {
        lo = c.offset + parts[part].first;
        hi = c.offset + parts[part].second;
    }
    // The robot's straight motion may pass another robot on its other side:
    // the sweep test sees to that.
    return replaceStretch(path, withStraightPart(context_, path, i, j, lo, hi), i, si);
}

void PathOptimizer::straightenParts(Path& path, const ob::SpaceInformationPtr& si) const {
    for (const LevelComponent& c : context_.level().components) {
        const auto parts = c.space.parts();
        if (parts.size() < 2)
            continue;
        for (const auto& [first, end] : parts) {
            // From each waypoint reached, the longest stretch (halving from
            // the rest of the path) whose part goes straight.
            for (size_t i = 0; i + 2 < path.size();) {
                size_t reached = i + 1;
                for (size_t w = path.size() - 1 - i; w >= 2; w /= 2)
                    if (replaceStretch(path,
                                       withStraightPart(context_, path, i, i + w, c.offset + first,
                                                        c.offset + end),
                                       i, si)) {
                        reached = i + w;
                        break;
                    }
                i = reached;
            }
        }
    }
}

bool PathOptimizer::replaceStretch(Path& path, const Path& sub, size_t i,
                                   const ob::SpaceInformationPtr& si, double before) const {
    const size_t m = sub.size() - 1, j = i + m;
    if (before < 0.0)
        before = stretchLength(context_, path, i, j);
    if (context_.length(sub) >= before - 1e-9 * before)
        return false;
    // The moved waypoints first, then the motions between them, each middle
    // first: the verdict is the same in any order, the checks to a refusal
    // are fewer. sub's ends are path's, valid already.
    const std::vector<size_t> order = middleOut(0, m);  // 1 .. m
    for (size_t k : order)
        if (k < m && !context_.isValid(sub[k]))
            return false;
    for (size_t k : order)
        if (!context_.checkBetween(sub[k - 1], sub[k], si))
            return false;
    const Path was = stretch(path, i, j);
    if (!sweepsFree(context_, was, sub, sweepRungs(was), si))
        return false;
    std::copy(sub.begin(), sub.end(), path.begin() + static_cast<long>(i));
    return true;
}

bool PathOptimizer::bend(Path& path, std::mt19937_64& rng,
                         const ob::SpaceInformationPtr& si) const {
    if (path.size() < 4)
        return false;
    const size_t span =
        std::uniform_int_distribution<size_t>(2, std::max<size_t>(2, path.size() / 2))(rng);
    const size_t i = std::uniform_int_distribution<size_t>(
        0, path.size() - 1 - std::min(span, path.size() - 1))(rng);
    const size_t j = std::min(path.size() - 1, i + span);
    const double before = stretchLength(context_, path, i, j);
    static const double scales[3] = {0.02, 0.06, 0.18};
    const double sigma = before * scales[std::uniform_int_distribution<int>(0, 2)(rng)] /
                         std::sqrt(double(path[i].size()));
    std::normal_distribution<double> gauss(0.0, sigma);
    std::vector<double> d(path[i].size(), 0.0);
    // Every robot at once, or (every other bend, with two robots or more)
    // one robot alone: it slides past another without the rest moving.
    const auto& comps = context_.level().components;
    const int pick = comps.size() > 1 ? std::uniform_int_distribution<int>(
                                            -static_cast<int>(comps.size()),
                                            static_cast<int>(comps.size()) - 1)(rng)
                                      : -1;
    const int lo = pick < 0 ? 0 : comps[pick].offset;
    const int hi = pick < 0 ? static_cast<int>(d.size()) : lo + comps[pick].space.reals();
    for (int r = lo; r < hi; ++r)
        d[r] = gauss(rng);
    // Into a scratch stretch of this thread's: nearly every bump of a taut
    // path is refused, and allocating its waypoints was a fifth of the
    // crossing disks' optimization.
    thread_local Path sub;
    sub.resize(j - i + 1);
    for (size_t k = 0; k < sub.size(); ++k)
        sub[k].assign(path[i + k].begin(), path[i + k].end());
    // The bump's profile sin(pi k / span), kept per span: a sine per
    // waypoint was an eighth of the bends' time.
    thread_local std::vector<std::vector<double>> profiles;
    const size_t n = j - i;
    if (profiles.size() <= n)
        profiles.resize(n + 1);
    if (profiles[n].empty())
        for (size_t k = 0; k <= n; ++k)
            profiles[n].push_back(std::sin(M_PI * double(k) / double(n)));
    for (size_t k = 1; k + 1 < sub.size(); ++k) {
        const double w = profiles[n][k];
        for (size_t r = 0; r < d.size(); ++r)
            sub[k][r] += w * d[r];
        context_.sampler().normalize(sub[k].data());
    }
    return replaceStretch(path, sub, i, si, before);
}

void PathOptimizer::descend(Path& path, const ob::SpaceInformationPtr& si, std::mt19937_64& rng,
                            int maxRounds, const ob::PlannerTerminationCondition& ptc,
                            std::vector<Path>* rounds) const {
    double length = context_.length(path);
    for (int round = 0; round < maxRounds && !ptc; ++round) {
        const int attempts = std::clamp(3 * static_cast<int>(path.size()), 30, 300);
        for (int k = 0; k < attempts && !ptc; ++k)
            shortcut(path, rng, si);
        for (int k = 0; k < 40 && !ptc; ++k)
            partialShortcut(path, rng, si);
        tighten(path, si, ptc, 25, rng);
        // Bends after tightening: it leaves a dense path whose stretches a
        // smooth bump moves as one.
        for (int k = 0; k < 400 && !ptc; ++k)
            bend(path, rng, si);
        dropRedundant(path, si);
        if (rounds)
            rounds->push_back(path);
        const double now = context_.length(path);
        const bool converged = length - now < kConverged * length;
        length = now;
        if (converged && round >= 2)
            break;
    }
}

Path PathOptimizer::backOff(const Path& input, const Path& path) const {
    // Points of the optimized path moved a little toward the matching points
    // of the input leave the contacts that the fine check refuses; the
    // input is of the same class, so the blend is too for small steps.
    const int n = std::max<int>(static_cast<int>(path.size()), 32);
    const Path a = resample(context_, path, n);
    const Path b = resample(context_, input, n);
    for (double lambda : {0.01, 0.02, 0.04, 0.08, 0.16, 0.32}) {
        Path blend;
        for (int i = 0; i < n; ++i)
            blend.push_back(context_.interpolate(a[i], b[i], lambda));
        if (context_.pathValid(blend, context_.fineSi()))
            return blend;
    }
    return {};
}

Path PathOptimizer::optimize(const Path& input, unsigned long seed,
                             const ob::PlannerTerminationCondition& ptc) const {
    return optimizeFrom(input, seed, ptc, true);
}

Path PathOptimizer::optimizeFrom(const Path& input, unsigned long seed,
                                 const ob::PlannerTerminationCondition& ptc,
                                 bool straighten) const {
    if (input.size() < 2)
        return input;
    const auto& fine = context_.fineSi();
    std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ull);
    // Descend with coarse checks, which is cheap; a tightened path grazes
    // obstacles, so if the fine resolution rejects the result, it gets
    // detours around its contacts (planar levels), else a descent with fine
    // checks from the last path that the fine check passed.
    Path path = input;
    if (straighten)
        straightenParts(path, context_.si());
    std::vector<Path> rounds;
    descend(path, context_.si(), rng, 30, ptc, &rounds);
    if (context_.pathValid(path, fine))
        return path;
    // The detours' kinks, a fraction of a check step each, tightened away
    // with fine checks: what a descent from an earlier path gains, at a
    // fraction of its cost. The windings certify that no obstacle (nor
    // robot) came to lie between the path and its detours.
    if (detours_) {
        Path detoured = path;
        if (detourFineContacts(context_, detoured, rng, ptc)) {
            tighten(detoured, fine, ptc, 25, rng);
            dropRedundant(detoured, fine);
            const Scene& scene = context_.scene();
            if (!windingsDiffer(windings(scene, context_, path),
                                windings(scene, context_, detoured)))
                return detoured;
        }
    }
    // The latest round's path that the fine check passes, else the input if
    // it does: checked only now, when it is needed (the last round's is
    // `path`).
    Path lastFine;
    for (size_t r = rounds.size(); r >= 2 && lastFine.empty(); --r)
        if (context_.pathValid(rounds[r - 2], fine))
            lastFine = std::move(rounds[r - 2]);
    // Off the plane the result backed off toward the input comes before the
    // input itself: a fine descent from it has most of the coarse descent's
    // gain already (the drones' full level, seed 1: from 3.58 to 3.543 in
    // 5 ms, where from the input, 4.42, it took 22 ms to reach 3.564).
    if (lastFine.empty() && !detours_)
        lastFine = backOff(input, path);
    if (lastFine.empty() && context_.pathValid(input, fine))
        lastFine = input;
    if (lastFine.empty() && detours_)
        lastFine = backOff(input, path);
    // The input's own motions refused by the fine check too (a roadmap edge
    // grazing an obstacle between the points the coarse check looks at),
    // and no round nor blend passing it: on planar levels the input with
    // detours around its contacts, the windings certifying its class. The
    // fine descent from the coarse result below left such candidates
    // unrepaired (the tee's 321 full level: 8 of 55 candidates over seeds 1
    // and 2; detoured, 7 of them passed).
    if (lastFine.empty() && detours_) {
        Path detoured = input;
        const Scene& scene = context_.scene();
        if (detourFineContacts(context_, detoured, rng, ptc) &&
            !windingsDiffer(windings(scene, context_, input),
                            windings(scene, context_, detoured)) &&
            context_.pathValid(detoured, fine))
            lastFine = std::move(detoured);
    }
    if (lastFine.empty()) {
        // Fine checks from here on: moves that replace the motions the fine
        // check refuses can still repair the path.
        descend(path, fine, rng, 10, ptc, nullptr);
        return context_.pathValid(path, fine) ? path : Path{};
    }
    descend(lastFine, fine, rng, 10, ptc, nullptr);
    return lastFine;
}

Path PathOptimizer::polish(const Path& path, unsigned long seed,
                           const ob::PlannerTerminationCondition& ptc) const {
    Path best = path;
    double length = context_.length(best);
    for (int run = 1; run <= kPolishRuns && !ptc; ++run) {
        Path again =
            optimizeFrom(best, seed + 7919ul * static_cast<unsigned long>(run), ptc, false);
        if (again.empty() || ptc)
            break;
        const double now = context_.length(again);
        const bool quiet = length - now < kQuiet * length;
        if (now < length) {
            best = std::move(again);
            length = now;
        }
        if (quiet)
            break;
    }
    return best;
}

}  // namespace mex
