#include "minima/Cycling.h"

#include <algorithm>
#include <cmath>

#include "minima/Winding.h"

namespace mex {

namespace {

/// Net turn of the angle at real \p i along \p path, each step taken the
/// short way round.
double netTurn(const Path& path, int i) {
    double turn = 0.0;
    for (size_t k = 1; k < path.size(); ++k)
        turn += std::remainder(path[k][i] - path[k - 1][i], 2.0 * M_PI);
    return turn;
}

/// Whether the unit quaternion at reals [i, i + 4) of \p path loops (see
/// turnsAboutItself): its angle summed along the path, and the side of the
/// start's quaternion it ends on when followed continuously.
bool quaternionLoops(const Path& path, int i) {
    auto dot = [i](const std::vector<double>& a, const std::vector<double>& b, double sign) {
        double d = 0.0;
        for (int j = 0; j < 4; ++j)
            d += a[i + j] * b[i + j];
        return sign * d;
    };
    // The continued quaternion at path[k] is sign * path[k]'s: the one of
    // the two that is nearer the continued one at path[k - 1].
    double sign = 1.0, turned = 0.0;
    for (size_t k = 1; k < path.size(); ++k) {
        const double d = dot(path[k - 1], path[k], sign);
        sign = d < 0.0 ? -1.0 : 1.0;
        turned += 2.0 * std::acos(std::min(std::abs(d), 1.0));
    }
    // Closed by the shortest rotation from the goal back to the start, the
    // path is a loop; followed continuously, that loop ends on the start's
    // own quaternion or on its negative, which no deformation undoes.
    return dot(path.back(), path.front(), sign) < 0.0 && turned > kCyclingWinding;
}

}  // namespace

bool turnsAboutItself(const LevelComponent& c, const Path& path) {
    if (path.size() < 2)
        return false;
    const SpaceKind k = c.space.kind;
    if (k == SpaceKind::SE2 || k == SpaceKind::SE2Rn) {
        if (std::abs(netTurn(path, c.offset + 2)) > kCyclingWinding)
            return true;
    } else if (k == SpaceKind::SE3 || k == SpaceKind::SE3Rn) {
        if (quaternionLoops(path, c.offset + 3))
            return true;
    } else if (k == SpaceKind::SO2n) {
        for (int j = 0; j < c.space.joints; ++j)
            if (std::abs(netTurn(path, c.offset + j)) > kCyclingWinding)
                return true;
    }
    return false;
}

bool cycles(const Scene& scene, const LevelContext& context, const Path& path) {
    for (const LevelComponent& c : context.level().components)
        if (turnsAboutItself(c, path))
            return true;
    const Windings w = windings(scene, context, path);
    const double limit = kCyclingWinding;
    for (double t : w.pairs)
        if (std::abs(t) > limit)
            return true;
    for (double t : w.obstacles)
        if (std::abs(t) > limit)
            return true;
    return false;
}

}  // namespace mex
