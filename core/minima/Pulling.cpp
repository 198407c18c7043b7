#include "minima/Pulling.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "minima/Deformation.h"

namespace mex {

namespace {

/// Rounds of pulling before giving up, and rounds in a row that may bring
/// the chain less than 1 % closer.
constexpr int kMaxRounds = 200;
constexpr int kStalledRounds = 10;
/// Share of the remaining way that a waypoint moves in one round (at least
/// one checker step): far points move fast, near ones settle.
constexpr double kPull = 0.1;
/// Sweeps over the pairs when pushing robots apart.
constexpr int kPushSweeps = 8;

/// A translating rigid body: where its position lies in the level's reals,
/// and a radius about that position that holds it (in its plane for R2).
struct Body {
    int offset = 0;
    int dims = 2;
    double radius = 0.0;
};

std::vector<Body> bodies(const Level& level) {
    std::vector<Body> out;
    for (const LevelComponent& c : level.components) {
        Body b;
        b.offset = c.offset;
        b.dims = c.space.kind == SpaceKind::R2 ? 2 : 3;
        for (const Shape& s : c.model->links().front().collisions) {
            const bool round = s.type == ShapeType::Disk || s.type == ShapeType::Cylinder ||
                               s.type == ShapeType::Capsule || s.type == ShapeType::Sphere;
            const double own = b.dims == 2 && round ? s.radius : s.boundingRadius();
            b.radius = std::max(b.radius, s.origin.translation().head(b.dims).norm() + own);
        }
        out.push_back(b);
    }
    return out;
}

/// Pushes every pair of \p bodies closer than their radii apart along the
/// line between them, each by half the overlap (a few sweeps: one push may
/// make another overlap).
void pushApart(const std::vector<Body>& bodies, std::vector<double>& x) {
    for (int sweep = 0; sweep < kPushSweeps; ++sweep) {
        bool pushed = false;
        for (size_t i = 0; i < bodies.size(); ++i)
            for (size_t j = i + 1; j < bodies.size(); ++j) {
                const Body &p = bodies[i], &q = bodies[j];
                const int dims = std::min(p.dims, q.dims);
                Eigen::Map<Eigen::VectorXd> xp(&x[p.offset], dims), xq(&x[q.offset], dims);
                const Eigen::VectorXd d = xq - xp;
                const double len = d.norm(), need = p.radius + q.radius;
                if (len >= need)
                    continue;
                Eigen::VectorXd u = Eigen::VectorXd::Unit(dims, 0);
                if (len > 1e-12)
                    u = d / len;
                xp -= u * (0.5 * (need - len));
                xq += u * (0.5 * (need - len));
                pushed = true;
            }
        if (!pushed)
            return;
    }
}

/// Pulls \p path onto \p to (equal point counts, shared ends) round by round;
/// true once it is within a checker step of \p to everywhere and the
/// same-time rungs to \p to are free.
bool pullOnto(const LevelContext& context, const std::vector<Body>& bodies, Path path,
              const Path& to, const ompl::base::SpaceInformationPtr& si) {
    const size_t n = path.size();
    const double step = context.si()->getStateSpace()->getLongestValidSegmentLength();
    double best = std::numeric_limits<double>::infinity();
    for (int round = 0, stalled = 0; round < kMaxRounds; ++round) {
        double far = 0.0;
        for (size_t k = 0; k < n; ++k)
            far = std::max(far, context.distance(path[k], to[k]));
        if (far <= step) {
            for (size_t k = 1; k + 1 < n; ++k)
                if (!context.checkMotion(path[k], to[k], si))
                    return false;
            return true;
        }
        if (far < 0.99 * best) {
            best = far;
            stalled = 0;
        } else if (++stalled > kStalledRounds) {
            return false;
        }
        Path next = path;
        for (size_t k = 1; k + 1 < n; ++k) {
            const double d = context.distance(path[k], to[k]);
            if (d <= 0.0)
                continue;
            std::vector<double> x =
                context.interpolate(path[k], to[k], std::min(1.0, std::max(kPull, step / d)));
            pushApart(bodies, x);
            if (context.checkMotion(path[k], x, si))
                next[k] = std::move(x);
        }
        // A motion between two waypoints that moved apart, or one that moved
        // and one that did not, may be blocked: both keep their places, until
        // every motion is valid (at worst the path of the round before).
        for (bool reverted = true; reverted;) {
            reverted = false;
            for (size_t k = 0; k + 1 < n; ++k)
                if ((next[k] != path[k] || next[k + 1] != path[k + 1]) &&
                    !context.checkMotion(next[k], next[k + 1], si)) {
                    next[k] = path[k];
                    next[k + 1] = path[k + 1];
                    reverted = true;
                }
        }
        path = std::move(next);
    }
    return false;
}

}  // namespace

bool pullable(const Level& level) {
    for (const LevelComponent& c : level.components)
        if ((c.space.kind != SpaceKind::R2 && c.space.kind != SpaceKind::R3) || !c.model ||
            c.model->links().size() != 1)
            return false;
    return level.components.size() >= 2;
}

bool deformableByPulling(const LevelContext& context, const Path& a, const Path& b, int maxPoints,
                         const ompl::base::SpaceInformationPtr& si) {
    if (!pullable(context.level()))
        return false;
    // Canonical order, so that the answer is exactly symmetric.
    const bool swap = b < a;
    const Path& p = swap ? b : a;
    const Path& q = swap ? a : b;
    const int n = std::min(deformationRungs(context, p, q), std::max(maxPoints, 4));
    const Path rp = resample(context, p, n), rq = resample(context, q, n);
    const std::vector<Body> robots = bodies(context.level());
    return pullOnto(context, robots, rp, rq, si) || pullOnto(context, robots, rq, rp, si);
}

}  // namespace mex
