#include "minima/Winding.h"

#include <cmath>

namespace mex {

namespace {

/// Signed angle turned from direction \p a to direction \p b (planar).
double angleBetween(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

}  // namespace

bool allRigidPlanar(const Level& level) {
    for (const LevelComponent& c : level.components)
        if (!c.space.rootInPlane() || c.space.kind == SpaceKind::SE2Rn)
            return false;
    return !level.components.empty();
}

Windings windings(const Scene& scene, const LevelContext& context, const Path& path) {
    const Level& level = context.level();
    std::vector<size_t> movers;
    for (size_t i = 0; i < level.components.size(); ++i)
        if (level.components[i].space.rootInPlane())
            movers.push_back(i);
    Windings w;
    if (movers.empty() || path.empty())
        return w;
    auto positions = [&](const std::vector<double>& x) {
        std::vector<Eigen::Vector3d> p;
        for (size_t i : movers)
            p.push_back(level.components[i].rootPose(scene, x.data()).translation());
        return p;
    };
    const size_t m = movers.size(), n = scene.obstacles.size();
    std::vector<Eigen::Vector3d> before = positions(path.front());
    // Invariance: a root that lies in its own body can meet neither another
    // robot's root (at a height within that robot's inscribed sphere) nor a
    // centre inside an obstacle without a collision.
    std::vector<double> inside(m);
    for (size_t a = 0; a < m; ++a)
        inside[a] = context.inscribedRadii()[movers[a]];
    for (size_t a = 0; a < m; ++a) {
        for (size_t b = a + 1; b < m; ++b)
            w.pairInvariant.push_back(inside[a] > 0.0 && inside[b] > 0.0 &&
                                      std::abs(before[a].z() - before[b].z()) <
                                          std::max(inside[a], inside[b]));
        for (const Obstacle& o : scene.obstacles) {
            const Eigen::Vector3d c = o.shape.origin.translation();
            w.obstacleInvariant.push_back(
                inside[a] > 0.0 && o.shape.contains(Eigen::Vector3d(c.x(), c.y(), before[a].z())));
        }
    }
    w.pairs.assign(w.pairInvariant.size(), 0.0);
    w.obstacles.assign(m * n, 0.0);
    // Steps short enough that no relative direction turns by near pi in one.
    const double step = 2.0 * context.si()->getStateSpace()->getLongestValidSegmentLength();
    for (size_t k = 1; k < path.size(); ++k) {
        const int pieces =
            std::max(1, static_cast<int>(std::ceil(context.distance(path[k - 1], path[k]) / step)));
        for (int s = 1; s <= pieces; ++s) {
            const std::vector<Eigen::Vector3d> now = positions(
                s == pieces ? path[k]
                            : context.interpolate(path[k - 1], path[k], double(s) / pieces));
            size_t pair = 0;
            for (size_t a = 0; a < m; ++a) {
                for (size_t b = a + 1; b < m; ++b, ++pair)
                    w.pairs[pair] += angleBetween((before[b] - before[a]).head<2>(),
                                                  (now[b] - now[a]).head<2>());
                for (size_t o = 0; o < n; ++o) {
                    const Eigen::Vector2d c =
                        scene.obstacles[o].shape.origin.translation().head<2>();
                    w.obstacles[a * n + o] +=
                        angleBetween(before[a].head<2>() - c, now[a].head<2>() - c);
                }
            }
            before = now;
        }
    }
    return w;
}

bool windingsDiffer(const Windings& a, const Windings& b) {
    if (a.pairs.size() != b.pairs.size() || a.obstacles.size() != b.obstacles.size())
        return false;
    for (size_t i = 0; i < a.pairs.size(); ++i)
        if (a.pairInvariant[i] && b.pairInvariant[i] && std::abs(a.pairs[i] - b.pairs[i]) > M_PI)
            return true;
    for (size_t i = 0; i < a.obstacles.size(); ++i)
        if (a.obstacleInvariant[i] && b.obstacleInvariant[i] &&
            std::abs(a.obstacles[i] - b.obstacles[i]) > M_PI)
            return true;
    return false;
}

}  // namespace mex
