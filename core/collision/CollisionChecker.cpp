#include "collision/CollisionChecker.h"

#include "collision/CollisionGeometry.h"
#include "geometry/RigidTransform.h"

namespace mex {

/// One link's collision shapes with their poses in the link frame.
struct CollisionChecker::Placed {
    int link = 0;
    std::shared_ptr<const CollisionGeometry> geometry;
    bool atLinkOrigin = false;  ///< Origin is the identity: no product needed.
};

/// One robot on the level: its shapes and the link pairs that may self-collide.
struct CollisionChecker::Body {
    const LevelComponent* component = nullptr;
    const Scene* scene = nullptr;
    const Robot* robot = nullptr;
    std::vector<Placed> shapes;
    std::vector<std::pair<int, int>> selfPairs;  ///< Indices into shapes.
    /// Rigid bodies of several shapes only: radius of a sphere about the root
    /// that holds every shape, so that one test can spare all of a body's
    /// shape pairs with an obstacle or another body far away. 0 for chains
    /// and single shapes (their own bounding sphere does the same).
    double radius = 0.0;

    /// Whether the body is one rigid link, whose shapes follow its root pose.
    bool rigid() const { return component->model->links().size() == 1; }
    /// The root pose for level configuration x; for a chain, also its link
    /// poses in \p links and the world position of every shape in \p out,
    /// whose rotation completeShape() adds when a test needs it (a rigid
    /// body's shapes come from placeRigid(), when a test needs them).
    Eigen::Isometry3d root(const double* x, std::vector<Eigen::Isometry3d>& links,
                           std::vector<Eigen::Isometry3d>& out) const {
        if (rigid())
            return component->rootPose(*scene, x);
        const Eigen::Isometry3d r = component->linkPoses(*scene, x, links);
        out.resize(shapes.size());
        for (size_t i = 0; i < shapes.size(); ++i)
            composeTranslation(links[shapes[i].link], shapes[i].geometry->shape.origin, out[i]);
        return r;
    }
    /// Adds chain shape \p i's rotation to its position from root().
    void completeShape(const std::vector<Eigen::Isometry3d>& links, size_t i,
                       Eigen::Isometry3d& out) const {
        composeRotation(links[shapes[i].link], shapes[i].geometry->shape.origin, out);
    }
    /// The world pose of every shape of a rigid body at root pose \p b.
    void placeRigid(const Eigen::Isometry3d& b, std::vector<Eigen::Isometry3d>& out) const {
        out.resize(shapes.size());
        for (size_t i = 0; i < shapes.size(); ++i)
            if (shapes[i].atLinkOrigin)
                out[i] = b;
            else
                composeRigid(b, shapes[i].geometry->shape.origin, out[i]);
    }
    /// World pose of every shape for level configuration x.
    void place(const double* x, std::vector<Eigen::Isometry3d>& links,
               std::vector<Eigen::Isometry3d>& out) const {
        const Eigen::Isometry3d b = root(x, links, out);
        if (rigid())
            placeRigid(b, out);
        else
            for (size_t i = 0; i < shapes.size(); ++i)
                completeShape(links, i, out[i]);
    }
};

CollisionChecker::CollisionChecker(const Scene& scene, const Level& level, double erosion)
    : scene_(scene) {
    for (const Obstacle& o : scene.obstacles)
        obstacles_.push_back(CollisionGeometry::make(o.shape));
    for (const LevelComponent& c : level.components) {
        auto body = std::make_unique<Body>();
        body->component = &c;
        body->scene = &scene;
        body->robot = &scene.robots[c.robot];
        const RobotModel& m = *c.model;
        for (size_t l = 0; l < m.links().size(); ++l)
            for (const Shape& s : m.links()[l].collisions)
                body->shapes.push_back({static_cast<int>(l), CollisionGeometry::make(s),
                                        s.origin.matrix().isIdentity(0.0)});
        // Self-collision pairs: skip links that are joined, and pairs that
        // already touch at the zero configuration (they are designed to).
        std::vector<double> zero(static_cast<size_t>(level.reals()), 0.0);
        for (int i = 0; i < c.space.reals(); ++i)
            zero[c.offset + i] = 0.0;
        if (c.space.kind == SpaceKind::SE3 || c.space.kind == SpaceKind::SE3Rn)
            zero[c.offset + 6] = 1.0;
        std::vector<Eigen::Isometry3d> links, poses;
        body->place(zero.data(), links, poses);
        for (size_t i = 0; i < body->shapes.size(); ++i)
            for (size_t j = i + 1; j < body->shapes.size(); ++j) {
                const int a = body->shapes[i].link, b = body->shapes[j].link;
                if (a == b || m.adjacent(a, b))
                    continue;
                if (shapesCollide(*body->shapes[i].geometry, poses[i], *body->shapes[j].geometry,
                                  poses[j]))
                    continue;
                body->selfPairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
            }
        if (erosion > 0.0) {
            size_t k = 0;
            for (size_t l = 0; l < m.links().size(); ++l)
                for (const Shape& s : m.links()[l].collisions)
                    body->shapes[k++].geometry = CollisionGeometry::make(eroded(s, erosion));
        }
        if (m.links().size() == 1 && body->shapes.size() > 1)
            for (const Placed& p : body->shapes)
                body->radius =
                    std::max(body->radius, p.geometry->shape.origin.translation().norm() +
                                               p.geometry->boundingRadius);
        bodies_.push_back(std::move(body));
    }
}

CollisionChecker::~CollisionChecker() = default;

int CollisionChecker::selfPairs(int robot) const {
    for (const auto& b : bodies_)
        if (b->component->robot == robot)
            return static_cast<int>(b->selfPairs.size());
    return 0;
}

std::uint64_t CollisionChecker::checks() const {
    std::uint64_t total = 0;
    for (const Slot& s : checks_)
        total += s.n.load(std::memory_order_relaxed);
    return total;
}

bool CollisionChecker::isValid(const double* x) const {
    static std::atomic<unsigned> threads{0};
    thread_local const unsigned slot = threads.fetch_add(1) % kSlots;
    checks_[slot].n.fetch_add(1, std::memory_order_relaxed);
    return !collide(x, nullptr);
}

std::string CollisionChecker::firstCollision(const double* x) const {
    std::string who;
    collide(x, &who);
    return who;
}

bool CollisionChecker::collide(const double* x, std::string* who) const {
    // Per-thread scratch space: no allocation after the first call.
    thread_local std::vector<std::vector<Eigen::Isometry3d>> poses, links;
    thread_local std::vector<std::vector<char>> rotated;  // per chain shape
    thread_local std::vector<Eigen::Isometry3d> roots;
    thread_local std::vector<char> near, placed;
    thread_local std::vector<Eigen::AlignedBox3d> boxes;
    if (poses.size() < bodies_.size()) {
        poses.resize(bodies_.size());
        links.resize(bodies_.size());
        rotated.resize(bodies_.size());
    }
    roots.resize(bodies_.size());
    boxes.resize(bodies_.size());
    placed.assign(bodies_.size(), 0);
    near.resize(obstacles_.size());
    auto linkName = [&](const Body& b, int shape) {
        const auto& m = *b.component->model;
        return b.robot->name +
               (m.links().size() > 1 ? "." + m.links()[b.shapes[shape].link].name : "");
    };
    // A rigid body's shapes are placed only once a test needs them: the
    // body's sphere spares most (a drone far from the tree and the other
    // drone), and placing them was the checker's largest cost there.
    auto shapesOf = [&](size_t i) -> const std::vector<Eigen::Isometry3d>& {
        if (!placed[i]) {
            bodies_[i]->placeRigid(roots[i], poses[i]);
            placed[i] = 1;
        }
        return poses[i];
    };
    // A chain's shapes have their positions from the start, their rotations
    // only once a test gets past the bounding spheres: most never do (the
    // drone scene's 17-dof level), and composing them was a seventh of its
    // checks' time.
    auto poseOf = [&](size_t i, size_t s) -> const Eigen::Isometry3d& {
        if (!rotated[i][s]) {
            bodies_[i]->completeShape(links[i], s, poses[i][s]);
            rotated[i][s] = 1;
        }
        return poses[i][s];
    };
    // shapesCollide()'s first test, on positions alone.
    auto spheresApart = [](const CollisionGeometry& a, const Eigen::Isometry3d& ta,
                           const CollisionGeometry& b, const Eigen::Isometry3d& tb) {
        const double r = a.boundingRadius + b.boundingRadius;
        return (ta.translation() - tb.translation()).squaredNorm() > r * r;
    };
    // Before a chain shape's rotation, its bounding sphere against the
    // obstacle itself, as shapesCollide() tests it: an obstacle whose own
    // sphere holds every shape (the floor under the arms) passes the first
    // test with every link.
    auto mayTouch = [&](const Body& b, const Eigen::Isometry3d& placed, size_t s,
                        const CollisionGeometry& o) {
        const CollisionGeometry& g = *b.shapes[s].geometry;
        if (b.rigid())
            return !spheresApart(g, placed, o, o.shape.origin);
        return sphereMayTouch(placed.translation(), g.boundingRadius, o, o.shape.origin);
    };
    for (size_t bi = 0; bi < bodies_.size(); ++bi) {
        const Body& b = *bodies_[bi];
        roots[bi] = b.root(x, links[bi], poses[bi]);
        placed[bi] = b.rigid() ? 0 : 1;
        // A rigid body's shapes are placed whole (shapesOf).
        rotated[bi].assign(b.shapes.size(), b.rigid() ? 1 : 0);
        // A chain's box about its shapes' bounding spheres: a shape of
        // another body outside it needs none of its pairs with the chain
        // tested (two arms side by side, most of their 81 link pairs).
        if (!b.rigid()) {
            Eigen::AlignedBox3d& box = boxes[bi];
            box.setEmpty();
            for (size_t s = 0; s < b.shapes.size(); ++s) {
                const Eigen::Vector3d r =
                    Eigen::Vector3d::Constant(b.shapes[s].geometry->boundingRadius);
                box.extend(poses[bi][s].translation() - r);
                box.extend(poses[bi][s].translation() + r);
            }
        }
        const Eigen::Vector3d centre = roots[bi].translation();
        // Broad phase for rigid bodies: obstacles out of the body's sphere
        // need none of its shape pairs tested.
        const bool sphered = b.radius > 0.0;
        bool anyNear = false;
        for (size_t o = 0; o < obstacles_.size(); ++o) {
            const CollisionGeometry& g = *obstacles_[o];
            // Two spheres first: most obstacles are far from the body, and
            // that spares the exact test's change of frame.
            const double reach = b.radius + g.boundingRadius;
            if (!b.rigid())
                near[o] =
                    boxes[bi].exteriorDistance(g.shape.origin.translation()) <= g.boundingRadius;
            else
                near[o] = !sphered ||
                          ((centre - g.shape.origin.translation()).squaredNorm() <= reach * reach &&
                           sphereMayTouch(centre, b.radius, g, g.shape.origin));
            anyNear = anyNear || near[o];
        }
        const auto& P = anyNear || !b.selfPairs.empty() ? shapesOf(bi) : poses[bi];
        for (size_t s = 0; s < b.shapes.size(); ++s)
            for (size_t o = 0; o < obstacles_.size(); ++o)
                if (near[o] && mayTouch(b, P[s], s, *obstacles_[o]) &&
                    shapesCollide(*b.shapes[s].geometry, poseOf(bi, s), *obstacles_[o],
                                  obstacles_[o]->shape.origin)) {
                    if (who)
                        *who = linkName(b, static_cast<int>(s)) + " / " + scene_.obstacles[o].name;
                    return true;
                }
        for (const auto& [i, j] : b.selfPairs)
            if (!spheresApart(*b.shapes[i].geometry, P[i], *b.shapes[j].geometry, P[j]) &&
                shapesCollide(*b.shapes[i].geometry, poseOf(bi, i), *b.shapes[j].geometry,
                              poseOf(bi, j))) {
                if (who)
                    *who = linkName(b, i) + " / " + linkName(b, j);
                return true;
            }
        for (size_t ci = 0; ci < bi; ++ci) {
            const Body& c = *bodies_[ci];
            if (sphered && c.radius > 0.0 &&
                (centre - roots[ci].translation()).squaredNorm() >
                    (b.radius + c.radius) * (b.radius + c.radius))
                continue;
            shapesOf(bi);
            const auto& Q = shapesOf(ci);
            const bool chains = !b.rigid() && !c.rigid();
            if (chains && !boxes[bi].intersects(boxes[ci]))
                continue;
            for (size_t s = 0; s < b.shapes.size(); ++s) {
                if (!c.rigid() && boxes[ci].exteriorDistance(P[s].translation()) >
                                      b.shapes[s].geometry->boundingRadius)
                    continue;
                for (size_t t = 0; t < c.shapes.size(); ++t)
                    if (!spheresApart(*b.shapes[s].geometry, P[s], *c.shapes[t].geometry, Q[t]) &&
                        shapesCollide(*b.shapes[s].geometry, poseOf(bi, s), *c.shapes[t].geometry,
                                      poseOf(ci, t))) {
                        if (who)
                            *who = linkName(b, static_cast<int>(s)) + " / " +
                                   linkName(c, static_cast<int>(t));
                        return true;
                    }
            }
        }
    }
    return false;
}

}  // namespace mex
