#include "minima/Deformation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mex {

Path resample(const LevelContext& context, const Path& path, int count) {
    Path out;
    if (path.empty())
        return out;
    std::vector<double> cum{0.0};
    for (size_t i = 1; i < path.size(); ++i)
        cum.push_back(cum.back() + context.distance(path[i - 1], path[i]));
    const double total = cum.back();
    size_t seg = 1;
    for (int k = 0; k < count; ++k) {
        const double s = count == 1 ? 0.0 : total * k / (count - 1);
        while (seg + 1 < cum.size() && cum[seg] < s)
            ++seg;
        if (path.size() == 1 || total <= 0.0) {
            out.push_back(path.front());
            continue;
        }
        const double len = cum[seg] - cum[seg - 1];
        const double t = len > 0.0 ? std::clamp((s - cum[seg - 1]) / len, 0.0, 1.0) : 0.0;
        out.push_back(context.interpolate(path[seg - 1], path[seg], t));
    }
    return out;
}

int deformationRungs(const LevelContext& context, const Path& a, const Path& b) {
    const double step = context.si()->getStateSpace()->getLongestValidSegmentLength();
    const double len = std::max(context.length(a), context.length(b));
    return std::clamp(static_cast<int>(std::ceil(len / step)) + 1, 8, 512);
}

bool sweepsFree(const LevelContext& context, const Path& a, const Path& b, int points,
                const ompl::base::SpaceInformationPtr& si) {
    const int n = std::max(points, 2);
    const Path ra = resample(context, a, n);
    const Path rb = resample(context, b, n);
    // The end rungs join equal points when a and b share their ends; the
    // middle rungs are the likeliest to cross an obstacle, so go from there.
    for (int k = 0; k < n; ++k) {
        const int i = (n / 2 + (k % 2 == 0 ? k / 2 : -(k + 1) / 2) + n) % n;
        if (!context.checkMotion(ra[i], rb[i], si))
            return false;
    }
    return true;
}

double frechetDistance(const LevelContext& context, const Path& a, const Path& b) {
    const size_t n = a.size(), m = b.size();
    if (n == 0 || m == 0)
        return std::numeric_limits<double>::infinity();
    std::vector<double> prev(m), cur(m);
    for (size_t i = 0; i < n; ++i) {
        for (size_t j = 0; j < m; ++j) {
            const double d = context.distance(a[i], b[j]);
            double best;
            if (i == 0 && j == 0)
                best = d;
            else if (i == 0)
                best = std::max(cur[j - 1], d);
            else if (j == 0)
                best = std::max(prev[j], d);
            else
                best = std::max(std::min({prev[j], prev[j - 1], cur[j - 1]}), d);
            cur[j] = best;
        }
        std::swap(prev, cur);
    }
    return prev[m - 1];
}

namespace {

/// Whether the free-space diagram of \p n by \p n rungs, each tested by
/// \p freeRung(i, j) when the search reaches it, holds a chain of free
/// rungs from (0, 0) to (n - 1, n - 1) within a band about the diagonal:
/// monotone, or, with \p backwards, one that may also step back along
/// either path. Either is a homotopy: the path that follows a up to i, the
/// rung, then b from j on, moves continuously along the chain from b to a.
/// Monotone chains are re-timings of one path against the other; going
/// back lets one minimum's robots undo a move the other never made.
template <class FreeRung>
bool chainThroughDiagram(int n, FreeRung&& freeRung, bool backwards) {
    // Depth first, diagonal first, each rung checked only when the search
    // reaches it: similar paths cost about n rung checks, not the 3n of
    // checking every neighbour on discovery. The answer is reachability in
    // the diagram, so the order changes the cost only.
    const int band = std::max(2, n / 4);
    std::vector<bool> seen(static_cast<size_t>(n) * n, false);
    std::vector<std::pair<int, int>> stack{{0, 0}};
    seen[0] = true;
    while (!stack.empty()) {
        const auto [i, j] = stack.back();
        stack.pop_back();
        if ((i > 0 || j > 0) && !freeRung(i, j))
            continue;
        if (i == n - 1 && j == n - 1)
            return true;
        // Pushed in reverse preference: the diagonal is explored first.
        const std::pair<int, int> moves[8] = {{i - 1, j - 1}, {i - 1, j + 1}, {i + 1, j - 1},
                                              {i - 1, j},     {i, j - 1},     {i + 1, j},
                                              {i, j + 1},     {i + 1, j + 1}};
        for (int m = backwards ? 0 : 5; m < 8; ++m) {
            const auto [u, v] = moves[m];
            if (u < 0 || v < 0 || u >= n || v >= n || std::abs(u - v) > band)
                continue;
            const size_t k = static_cast<size_t>(u) * n + v;
            if (seen[k])
                continue;
            seen[k] = true;
            stack.emplace_back(u, v);
        }
    }
    return false;
}

}  // namespace

std::pair<Path, Path> canonicalResampled(const LevelContext& context, const Path& a, const Path& b,
                                         int maxPoints) {
    const bool swap = b < a;
    const Path& p = swap ? b : a;
    const Path& q = swap ? a : b;
    const int n = std::min(deformationRungs(context, p, q), std::max(maxPoints, 4));
    return {resample(context, p, n), resample(context, q, n)};
}

bool deformable(const LevelContext& context, const Path& a, const Path& b, int maxPoints,
                double tube, const ompl::base::SpaceInformationPtr& si) {
    const ompl::base::SpaceInformationPtr& rungs = si ? si : context.si();
    // Canonical order, so that the answer is exactly symmetric.
    const auto [rp, rq] = canonicalResampled(context, a, b, maxPoints);
    const int n = static_cast<int>(rp.size());
    // Search a monotone matching i <-> j of the two resampled paths whose
    // rungs rp[i] -> rq[j] are all free (a discrete free-space diagram): the
    // paths deform into each other by straight lines under some re-timing of
    // one against the other. Strict same-time rungs would call two paths of
    // one class different just because robots move in another rhythm.
    std::vector<signed char> cell(static_cast<size_t>(n) * n, -1);  // -1 unknown, 0 blocked, 1 free
    auto freeRung = [&](int i, int j) {
        signed char& c = cell[static_cast<size_t>(i) * n + j];
        if (c < 0)
            c = context.checkMotion(rp[i], rq[j], rungs) ? 1 : 0;
        return c == 1;
    };
    if (chainThroughDiagram(n, freeRung, false))
        return true;
    return tube > 0.0 && frechetDistance(context, rp, rq) < tube;
}

bool deformableStaggered(const LevelContext& context, const Path& a, const Path& b, int maxPoints,
                         const ompl::base::SpaceInformationPtr& si) {
    const auto& parts = context.level().components;
    const int r = static_cast<int>(parts.size());
    const auto [rp, rq] = canonicalResampled(context, a, b, maxPoints);
    const int n = static_cast<int>(rp.size());
    // Rung kinds: robot k moves first (k < r), or last (k >= r); for two
    // robots "first" and "last" are the same two kinds. One kind per
    // diagram: a rung of one kind moves continuously with its ends, while
    // "1 first" and "2 first" between the same ends may enclose the set
    // where the robots touch, so mixing kinds could change the class.
    // Straight rungs come first (kind -1), the chain free to go back.
    for (int kind = -1; kind < (r < 2 ? 0 : r == 2 ? 2 : 2 * r); ++kind) {
        if (kind < 0) {
            auto straight = [&](int i, int j) { return context.checkMotion(rp[i], rq[j], si); };
            if (chainThroughDiagram(n, straight, true))
                return true;
            continue;
        }
        const int moved = kind % r;
        const bool first = kind < r;
        const int from = parts[moved].offset, to = from + parts[moved].space.reals();
        auto freeRung = [&](int i, int j) {
            // The corner: robot `moved` already at rq[j] (first), or still
            // at rp[i] (last), the others where the other end has them.
            std::vector<double> corner = first ? rp[i] : rq[j];
            const std::vector<double>& source = first ? rq[j] : rp[i];
            std::copy(source.begin() + from, source.begin() + to, corner.begin() + from);
            return context.checkMotion(rp[i], corner, si) && context.checkMotion(corner, rq[j], si);
        };
        if (chainThroughDiagram(n, freeRung, true))
            return true;
    }
    return false;
}

bool deformableThroughMixes(const LevelContext& context, const Path& a, const Path& b,
                            int maxPoints, const ompl::base::SpaceInformationPtr& si) {
    const auto& parts = context.level().components;
    const int r = static_cast<int>(parts.size());
    if (r < 2)
        return false;
    const int n = std::min(deformationRungs(context, a, b), std::max(maxPoints, 4));
    const Path ra = resample(context, a, n);
    const Path rb = resample(context, b, n);
    // b at warped fractions: \p warp moves its midpoint by that much.
    auto warpedB = [&](double warp) {
        Path out(n);
        for (int i = 0; i < n; ++i) {
            const double s = static_cast<double>(i) / (n - 1);
            const double at = (s + 4.0 * warp * s * (1.0 - s)) * (n - 1);
            const int lo = std::clamp(static_cast<int>(at), 0, n - 2);
            out[i] = context.interpolate(rb[lo], rb[lo + 1], std::clamp(at - lo, 0.0, 1.0));
        }
        return out;
    };
    // One robot from b and the rest from a, then one from a and the rest from
    // b: 2r intermediate paths (both are the same two for r = 2). The robots
    // from b keep their timing, or go ahead of it or behind by up to a
    // sixteenth of the path: where one disk waits in a pocket in a and the other
    // in the other pocket in b, both step aside in the mix only if they reach
    // the pockets at about one time.
    for (double warp : {0.0, 1.0 / 64, -1.0 / 64, 1.0 / 32, -1.0 / 32, 1.0 / 16, -1.0 / 16}) {
        const Path wb = warp == 0.0 ? rb : warpedB(warp);
        for (int k = 0; k < (r == 2 ? 2 : 2 * r); ++k) {
            const int moved = k % r;
            const bool fromB = k < r;
            Path mix = ra;
            for (int c = 0; c < r; ++c) {
                if ((c == moved) != fromB)
                    continue;
                const int from = parts[c].offset, to = from + parts[c].space.reals();
                for (int i = 0; i < n; ++i)
                    std::copy(wb[i].begin() + from, wb[i].begin() + to, mix[i].begin() + from);
            }
            if (context.pathValid(mix, si) && deformable(context, a, mix, maxPoints, 0.0, si) &&
                deformable(context, mix, b, maxPoints, 0.0, si))
                return true;
        }
    }
    return false;
}

}  // namespace mex
