#include "bundle/BundleCandidates.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>

#include "bundle/FiberBundle.h"

namespace mex {

namespace {

ComponentSpec full(const Scene& scene, int robot) {
    ComponentSpec c;
    c.robot = robot;
    c.space = scene.robots[robot].space;
    return c;
}

/// Radius of a sphere about the robot's root holding it at q = 0.
double robotSize(const Robot& r) {
    const RobotModel& m = *r.model;
    std::vector<double> q(m.dof(), 0.0);
    std::vector<Eigen::Isometry3d> poses;
    m.linkPoses(Eigen::Isometry3d::Identity(), q.data(), poses);
    double size = 0.0;
    for (std::size_t i = 0; i < m.links().size(); ++i)
        for (const Shape& s : m.links()[i].collisions)
            size = std::max(size, poses[i].translation().norm() + s.boundingRadius());
    return size;
}

/// Where robot \p r's root is at its start and at its goal.
std::pair<Eigen::Vector3d, Eigen::Vector3d> sweep(const Robot& r) {
    const auto at = [&r](const std::vector<double>& x) -> Eigen::Vector3d {
        return basePose(r.space, x.data(), r.base, r.lineFrom, r.lineTo).translation();
    };
    return {at(r.start), at(r.goal)};
}

/// Distance between segments [a0, a1] and [b0, b1], by sampling both (the
/// ranking of orders needs no more).
double segmentDistance(const std::pair<Eigen::Vector3d, Eigen::Vector3d>& a,
                       const std::pair<Eigen::Vector3d, Eigen::Vector3d>& b) {
    double d = std::numeric_limits<double>::infinity();
    constexpr int kSteps = 32;
    for (int i = 0; i <= kSteps; ++i)
        for (int j = 0; j <= kSteps; ++j) {
            const Eigen::Vector3d p = a.first + (a.second - a.first) * (double(i) / kSteps);
            const Eigen::Vector3d q = b.first + (b.second - b.first) * (double(j) / kSteps);
            d = std::min(d, (p - q).norm());
        }
    return d;
}

/// A key telling sequences with the same levels apart from others.
std::string levelsKey(const BundleSpec& b) {
    std::ostringstream k;
    for (const LevelSpec& l : b.levels) {
        k << '[';
        for (const ComponentSpec& c : l.components)
            k << c.robot << ':' << int(c.geometry.kind) << ':' << c.geometry.links << ':'
              << c.space.name() << ',';
        k << ']';
    }
    return k.str();
}

std::string names(const Scene& scene, const std::vector<int>& order) {
    std::string s;
    for (int r : order)
        s += (s.empty() ? "" : " ") + scene.robots[r].name;
    return s;
}

}  // namespace

bool coarsestProxy(const Scene& scene, int robot, ComponentSpec* out) {
    const SpaceSpec& space = scene.robots[robot].space;
    ComponentSpec c = full(scene, robot);
    switch (space.kind) {
        case SpaceKind::SE2:
        case SpaceKind::SE2Rn:
            c.geometry.kind = GeometrySpec::Kind::Sphere;
            c.space = SpaceSpec{SpaceKind::R2, 0};
            break;
        case SpaceKind::SE3:
        case SpaceKind::SE3Rn:
            c.geometry.kind = GeometrySpec::Kind::Sphere;
            c.space = SpaceSpec{SpaceKind::R3, 0};
            break;
        case SpaceKind::Rn:
        case SpaceKind::SO2n:
            if (space.joints <= 3)
                return false;
            c.geometry.kind = GeometrySpec::Kind::Links;
            c.geometry.links = 3;
            c.space = SpaceSpec{space.kind, 3};
            break;
        default:
            return false;
    }
    *out = c;
    return true;
}

std::vector<std::pair<std::string, std::vector<int>>> robotOrders(const Scene& scene) {
    const int n = static_cast<int>(scene.robots.size());
    std::vector<int> listed(n);
    std::iota(listed.begin(), listed.end(), 0);
    std::vector<double> size(n), interaction(n, 0.0);
    for (int i = 0; i < n; ++i)
        size[i] = robotSize(scene.robots[i]);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            if (i != j &&
                segmentDistance(sweep(scene.robots[i]), sweep(scene.robots[j])) < size[i] + size[j])
                interaction[i] += 1.0;
    const auto by = [&listed](const std::vector<double>& key) {
        std::vector<int> o = listed;
        std::stable_sort(o.begin(), o.end(), [&key](int a, int b) { return key[a] > key[b]; });
        return o;
    };
    std::vector<std::pair<std::string, std::vector<int>>> out{{"as listed", listed}};
    for (const auto& [name, order] : {std::pair<std::string, std::vector<int>>{"by size", by(size)},
                                      {"by interaction", by(interaction)}})
        if (std::none_of(out.begin(), out.end(),
                         [&o = order](const auto& e) { return e.second == o; }))
            out.emplace_back(name, order);
    return out;
}

std::vector<BundleCandidate> suggestBundles(const Scene& scene, int* rejected) {
    const int n = static_cast<int>(scene.robots.size());
    std::vector<ComponentSpec> proxy(n);
    std::vector<bool> hasProxy(n, false);
    for (int i = 0; i < n; ++i)
        hasProxy[i] = coarsestProxy(scene, i, &proxy[i]);
    const auto coarse = [&](int r) { return hasProxy[r] ? proxy[r] : full(scene, r); };
    const bool anyProxy = std::find(hasProxy.begin(), hasProxy.end(), true) != hasProxy.end();

    std::vector<BundleCandidate> raw;
    const auto add = [&raw](std::vector<LevelSpec> levels, const std::string& name,
                            const std::string& recipe) {
        BundleCandidate c;
        c.bundle.name = name;
        c.bundle.levels = std::move(levels);
        c.recipe = recipe;
        raw.push_back(std::move(c));
    };
    const LevelSpec fullLevel = scene.fullBundle().levels.front();
    // One level per robot of \p order, each adding that robot as \p as(r).
    const auto oneByOne = [](const std::vector<int>& order, const auto& as) {
        std::vector<LevelSpec> levels;
        LevelSpec l;
        for (int r : order) {
            l.components.push_back(as(r));
            levels.push_back(l);
        }
        return levels;
    };
    const auto whole = [&scene](int r) { return full(scene, r); };
    for (const auto& [orderName, order] : robotOrders(scene)) {
        const std::string who = " (" + orderName + ": " + names(scene, order) + ")";
        if (anyProxy) {
            // Proxies one at a time, then the full problem (the paper's drones).
            std::vector<LevelSpec> levels = oneByOne(order, coarse);
            levels.push_back(fullLevel);
            add(levels, "proxies one by one" + who,
                "each robot added as its proxy, in this order, then the full problem");
            // All proxies, then each robot lifted to its full self in turn.
            if (n > 1) {
                std::vector<LevelSpec> lifted;
                LevelSpec k;
                for (int r : order)
                    k.components.push_back(coarse(r));
                lifted.push_back(k);
                for (std::size_t i = 0; i + 1 < order.size(); ++i) {
                    if (!hasProxy[order[i]])
                        continue;  // nothing to lift
                    for (ComponentSpec& c : k.components)
                        if (c.robot == order[i])
                            c = full(scene, order[i]);
                    lifted.push_back(k);
                }
                lifted.push_back(fullLevel);
                add(lifted, "proxies lifted one by one" + who,
                    "every robot as its proxy, then lifted to itself one at a time");
            }
        }
        if (n > 1) {
            // Robots one at a time in full (the paper's disks and arms).
            add(oneByOne(order, whole), "robots one by one" + who,
                "each robot added in full, in this order");
        }
    }
    if (anyProxy && n > 1) {
        LevelSpec all;
        for (int r = 0; r < n; ++r)
            all.components.push_back(coarse(r));
        add({all, fullLevel}, "all proxies", "every robot as its proxy, then the full problem");
    }
    // A mobile manipulator alone: disk, base, all of it (SE2xRn -> SE2 -> R2).
    if (n == 1 && scene.robots[0].space.hasJoints() && scene.robots[0].space.hasMovingBase()) {
        ComponentSpec base = full(scene, 0);
        base.geometry.kind = GeometrySpec::Kind::Links;
        base.geometry.links = 0;
        base.space = SpaceSpec{
            scene.robots[0].space.kind == SpaceKind::SE2Rn ? SpaceKind::SE2 : SpaceKind::SE3, 0};
        add({LevelSpec{{coarse(0)}, {}}, LevelSpec{{base}, {}}, fullLevel}, "disk, base, all",
            "the robot as its inscribed sphere, then its base, then all of it");
    }

    std::set<std::string> seen;
    for (const BundleSpec& b : scene.bundles)
        seen.insert(levelsKey(b));
    std::vector<BundleCandidate> out;
    int bad = 0;
    for (BundleCandidate& c : raw) {
        if (c.bundle.levels.size() < 2 || !seen.insert(levelsKey(c.bundle)).second)
            continue;  // the trivial sequence, or one already listed
        Diagnostics d;
        if (!validateBundle(scene, c.bundle, d)) {
            ++bad;
            continue;
        }
        out.push_back(std::move(c));
    }
    if (rejected)
        *rejected = bad;
    return out;
}

}  // namespace mex
