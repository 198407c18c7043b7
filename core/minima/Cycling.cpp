#include "minima/Cycling.h"

#include <cmath>

namespace mex {

namespace {

bool planar(SpaceKind k) {
    return k == SpaceKind::Line || k == SpaceKind::R2 || k == SpaceKind::SE2 ||
           k == SpaceKind::SE2Rn;
}

/// Signed angle turned from direction \p a to direction \p b (planar).
double angleBetween(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

}  // namespace

bool cycles(const Scene& scene, const LevelContext& context, const Path& path) {
    const Level& level = context.level();
    std::vector<size_t> movers;
    for (size_t i = 0; i < level.components.size(); ++i)
        if (planar(level.components[i].space.kind))
            movers.push_back(i);
    if (movers.empty() || path.size() < 2)
        return false;
    std::vector<Eigen::Vector2d> centres;
    for (const Obstacle& o : scene.obstacles)
        centres.push_back(o.shape.origin.translation().head<2>());
    auto positions = [&](const std::vector<double>& x) {
        std::vector<Eigen::Vector2d> p;
        for (size_t i : movers)
            p.push_back(level.components[i].rootPose(scene, x.data()).translation().head<2>());
        return p;
    };
    const size_t m = movers.size();
    std::vector<double> pairTurn(m * m, 0.0), obstacleTurn(m * centres.size(), 0.0);
    std::vector<Eigen::Vector2d> before = positions(path.front());
    // Steps short enough that no relative direction turns by near pi in one.
    const double step = 2.0 * context.si()->getStateSpace()->getLongestValidSegmentLength();
    for (size_t k = 1; k < path.size(); ++k) {
        const int pieces =
            std::max(1, static_cast<int>(std::ceil(context.distance(path[k - 1], path[k]) / step)));
        for (int s = 1; s <= pieces; ++s) {
            const std::vector<Eigen::Vector2d> now = positions(
                s == pieces ? path[k]
                            : context.interpolate(path[k - 1], path[k], double(s) / pieces));
            for (size_t a = 0; a < m; ++a) {
                for (size_t b = a + 1; b < m; ++b)
                    pairTurn[a * m + b] += angleBetween(before[b] - before[a], now[b] - now[a]);
                for (size_t o = 0; o < centres.size(); ++o)
                    obstacleTurn[a * centres.size() + o] +=
                        angleBetween(before[a] - centres[o], now[a] - centres[o]);
            }
            before = now;
        }
    }
    const double limit = 1.75 * M_PI;
    for (double t : pairTurn)
        if (std::abs(t) > limit)
            return true;
    for (double t : obstacleTurn)
        if (std::abs(t) > limit)
            return true;
    return false;
}

}  // namespace mex
