#include "minima/Retiming.h"

#include <algorithm>
#include <cmath>

#include "minima/Deformation.h"

namespace mex {

namespace {
/// Re-timing steps from a path's own timing to the constant rate.
constexpr int kSteps = 4;

/// Cumulative distances along \p path: of the whole state (\p from = \p to
/// = -1) or of the coordinates [from, to) (a robot's own progress; any
/// monotone measure gives a re-timing, the checks decide).
std::vector<double> cumulative(const LevelContext& context, const Path& path, int from, int to) {
    std::vector<double> cum(path.size(), 0.0);
    for (size_t i = 1; i < path.size(); ++i) {
        double d = 0.0;
        if (from < 0) {
            d = context.distance(path[i - 1], path[i]);
        } else {
            for (int j = from; j < to; ++j)
                d += (path[i][j] - path[i - 1][j]) * (path[i][j] - path[i - 1][j]);
            d = std::sqrt(d);
        }
        cum[i] = cum[i - 1] + d;
    }
    return cum;
}

/// The segment of \p cum holding \p s and the fraction of it: (k, t) with
/// point k-1 + t of the way to k.
std::pair<size_t, double> locate(const std::vector<double>& cum, double s) {
    size_t k = 1;
    while (k + 1 < cum.size() && cum[k] < s)
        ++k;
    const double len = cum[k] - cum[k - 1];
    return {k, len > 0.0 ? std::clamp((s - cum[k - 1]) / len, 0.0, 1.0) : 0.0};
}
}  // namespace

Path retimed(const LevelContext& context, const Path& path, int count, double lambda) {
    Path out = resample(context, path, count);
    if (path.size() < 2 || count < 3)
        return out;
    const std::vector<double> joint = cumulative(context, path, -1, -1);
    if (joint.back() <= 0.0)
        return out;
    for (const LevelComponent& part : context.level().components) {
        const int from = part.offset, to = from + part.space.reals();
        const std::vector<double> own = cumulative(context, path, from, to);
        if (own.back() <= 0.0)
            continue;
        for (int i = 1; i + 1 < count; ++i) {
            const double sigma = static_cast<double>(i) / (count - 1);
            // How far the robot has come by this point of the path...
            const auto [k, t] = locate(joint, sigma * joint.back());
            const double f = (own[k - 1] + t * (own[k] - own[k - 1])) / own.back();
            // ... and where re-timing puts it on its track. The whole state
            // interpolated, this robot's part taken: each part interpolates
            // on its own, so it lies on the robot's track.
            const auto [m, u] = locate(own, ((1.0 - lambda) * f + lambda * sigma) * own.back());
            const std::vector<double> at = context.interpolate(path[m - 1], path[m], u);
            std::copy(at.begin() + from, at.begin() + to, out[i].begin() + from);
        }
    }
    return out;
}

bool deformableByRetiming(const LevelContext& context, const Path& a, const Path& b, int maxPoints,
                          double tube, const ompl::base::SpaceInformationPtr& si) {
    if (context.level().components.size() < 2)
        return false;
    // In canonical order, so that the test is symmetric.
    const bool swap = b < a;
    const Path& first = swap ? b : a;
    const Path& second = swap ? a : b;
    const int n = std::min(deformationRungs(context, a, b), std::max(maxPoints, 4));
    auto atConstantRate = [&](const Path& p, Path* out) {
        for (int k = 1; k <= kSteps; ++k) {
            *out = retimed(context, p, n, static_cast<double>(k) / kSteps);
            for (const auto& x : *out)
                if (!context.isValid(x))
                    return false;
        }
        return true;
    };
    Path ua, ub;
    return atConstantRate(first, &ua) && atConstantRate(second, &ub) &&
           deformable(context, ua, ub, maxPoints, tube, si);
}

}  // namespace mex
