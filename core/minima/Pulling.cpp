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
/// line between them, each by half the overlap, or the other one by all of
/// it where one of the pair is body \p pinned (a few sweeps: one push may
/// make another overlap). A pinned body stays where a wall would stop it.
void pushApart(const std::vector<Body>& bodies, std::vector<double>& x, int pinned) {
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
                const double shareP = static_cast<int>(i) == pinned   ? 0.0
                                      : static_cast<int>(j) == pinned ? 1.0
                                                                      : 0.5;
                xp -= u * (shareP * (need - len));
                xq += u * ((1.0 - shareP) * (need - len));
                pushed = true;
            }
        if (!pushed)
            return;
    }
}

/// Sets of robots that move in one step: all of them, all but one, or one
/// alone (every subset for up to three robots; linear in their number).
std::vector<std::vector<bool>> movingSets(int robots) {
    std::vector<std::vector<bool>> sets{std::vector<bool>(robots, true)};
    if (robots > 2)
        for (int i = 0; i < robots; ++i) {
            sets.emplace_back(robots, true);
            sets.back()[i] = false;
        }
    for (int i = 0; i < robots; ++i) {
        sets.emplace_back(robots, false);
        sets.back()[i] = true;
    }
    return sets;
}

/// The moves that waypoint \p from may make towards \p toward, nearest to
/// \p target first: some robots take their share of the step (every
/// coordinate, or one axis only, which slides a body along a wall it would
/// cut a corner of), the others wait, and robots that would touch are
/// pushed apart (evenly, or one of them pinned).
std::vector<std::vector<double>> moves(const LevelContext& context, const std::vector<Body>& bodies,
                                       const std::vector<double>& from,
                                       const std::vector<double>& toward,
                                       const std::vector<double>& target) {
    const int robots = static_cast<int>(bodies.size());
    int dims = 0;
    for (const Body& b : bodies)
        dims = std::max(dims, b.dims);
    std::vector<std::pair<double, std::vector<double>>> out;
    for (int axis = -1; axis < dims; ++axis)
        for (const std::vector<bool>& moving : movingSets(robots))
            for (int pinned = -1; pinned < robots; ++pinned) {
                std::vector<double> x = from;
                for (int i = 0; i < robots; ++i)
                    for (int c = 0; moving[i] && c < bodies[i].dims; ++c)
                        if (axis < 0 || axis == c)
                            x[bodies[i].offset + c] = toward[bodies[i].offset + c];
                pushApart(bodies, x, pinned);
                out.emplace_back(context.distance(x, target), std::move(x));
            }
    // Stable: among equally near moves the first kind tried wins, so the
    // answer does not depend on the sort's implementation.
    std::stable_sort(out.begin(), out.end(),
                     [](const auto& p, const auto& q) { return p.first < q.first; });
    std::vector<std::vector<double>> sorted;
    for (auto& m : out)
        sorted.push_back(std::move(m.second));
    return sorted;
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
        // One waypoint after the other (Gauss-Seidel): a move is taken when
        // it is a valid motion and keeps the motions from the waypoint before
        // (already moved) and to the one after (not yet) valid, so every
        // path of the chain is a valid path.
        for (size_t k = 1; k + 1 < n; ++k) {
            const double d = context.distance(path[k], to[k]);
            if (d <= 0.0)
                continue;
            const std::vector<double> toward =
                context.interpolate(path[k], to[k], std::min(1.0, std::max(kPull, step / d)));
            for (std::vector<double>& x : moves(context, bodies, path[k], toward, to[k])) {
                if (context.distance(x, to[k]) >= d)
                    break;
                // The first check checks x itself, the second need not.
                if (context.checkMotion(path[k], x, si) &&
                    context.checkBetween(path[k - 1], x, si) &&
                    context.checkMotion(x, path[k + 1], si)) {
                    path[k] = std::move(x);
                    break;
                }
            }
        }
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
    const auto [rp, rq] = canonicalResampled(context, a, b, maxPoints);
    const std::vector<Body> robots = bodies(context.level());
    return pullOnto(context, robots, rp, rq, si) || pullOnto(context, robots, rq, rp, si);
}

}  // namespace mex
