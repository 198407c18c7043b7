#include "bundle/FiberBundle.h"

#include <algorithm>
#include <cmath>

namespace mex {

int projectionPrefix(const SpaceSpec& base, const SpaceSpec& bundle) {
    if (base == bundle)
        return bundle.reals();
    const int m = base.joints;
    switch (bundle.kind) {
        case SpaceKind::Rn:
            return base.kind == SpaceKind::Rn && m >= 1 && m < bundle.joints ? m : -1;
        case SpaceKind::SO2n:
            return base.kind == SpaceKind::SO2n && m >= 1 && m < bundle.joints ? m : -1;
        case SpaceKind::SE2:
            return base.kind == SpaceKind::R2 ? 2 : -1;
        case SpaceKind::SE3:
            return base.kind == SpaceKind::R3 ? 3 : -1;
        case SpaceKind::SE2Rn:
            if (base.kind == SpaceKind::R2)
                return 2;
            if (base.kind == SpaceKind::SE2)
                return 3;
            if (base.kind == SpaceKind::SE2Rn && m < bundle.joints)
                return 3 + m;
            return -1;
        case SpaceKind::SE3Rn:
            if (base.kind == SpaceKind::R3)
                return 3;
            if (base.kind == SpaceKind::SE3)
                return 7;
            if (base.kind == SpaceKind::SE3Rn && m < bundle.joints)
                return 7 + m;
            return -1;
        default:
            return -1;
    }
}

int geometryJoints(const GeometrySpec& geometry, int dof) {
    switch (geometry.kind) {
        case GeometrySpec::Kind::Full:
            return dof;
        case GeometrySpec::Kind::Links:
            return geometry.links;
        case GeometrySpec::Kind::Sphere:
            return 0;
    }
    return 0;
}

bool spaceFitsGeometry(const SpaceSpec& space, const GeometrySpec& geometry, int dof,
                       std::string* error) {
    // A bare "Rn" has joints = -1 until the robot fills it in: it has none yet.
    const int spaceJoints = std::max(0, space.joints);
    const int joints = geometryJoints(geometry, dof);
    if (spaceJoints != joints) {
        if (error)
            *error = "space " + space.name() + " has " + std::to_string(spaceJoints) +
                     " joints but the geometry moves " + std::to_string(joints);
        return false;
    }
    if (geometry.kind == GeometrySpec::Kind::Sphere && !space.hasMovingBase()) {
        if (error)
            *error =
                "a sphere on a fixed base has no degrees of freedom; leave the robot out "
                "instead";
        return false;
    }
    return true;
}

std::string ComponentProjection::describe(const SpaceSpec& bundle, const SpaceSpec* base) const {
    switch (type) {
        case Type::Empty:
            return bundle.name() + "->{}";
        case Type::Identity:
            return "identity";
        case Type::Prefix:
            return bundle.name() + "->" + (base ? base->name() : "?");
    }
    return "?";
}

namespace {

/// Whether the root body is unchanged by rotating about the vertical axis
/// (planar) or about any axis through the root origin: then dropping the
/// rotation keeps the projection admissible.
bool rotationInvariant(const RobotModel& model, bool planarOnly) {
    if (model.links().size() != 1)
        return false;
    for (const Shape& s : model.links()[0].collisions) {
        const Eigen::Vector3d t = s.origin.translation();
        const bool centred = planarOnly ? std::hypot(t.x(), t.y()) < 1e-9 : t.norm() < 1e-9;
        if (!centred)
            return false;
        if (s.type == ShapeType::Sphere)
            continue;
        const bool vertical = (s.origin.linear().col(2) - Eigen::Vector3d::UnitZ()).norm() < 1e-9;
        if (planarOnly && vertical &&
            (s.type == ShapeType::Disk || s.type == ShapeType::Cylinder ||
             s.type == ShapeType::Capsule))
            continue;
        return false;
    }
    return true;
}

bool dropsRotation(const SpaceSpec& base, const SpaceSpec& bundle) {
    const bool baseHasRot = base.kind == SpaceKind::SE2 || base.kind == SpaceKind::SE3 ||
                            base.kind == SpaceKind::SE2Rn || base.kind == SpaceKind::SE3Rn;
    const bool bundleHasRot = bundle.kind == SpaceKind::SE2 || bundle.kind == SpaceKind::SE3 ||
                              bundle.kind == SpaceKind::SE2Rn || bundle.kind == SpaceKind::SE3Rn;
    return bundleHasRot && !baseHasRot;
}

/// Whether geometry \p inner (base) is contained in \p outer (bundle) for the same robot.
bool geometryContained(const GeometrySpec& inner, const GeometrySpec& outer,
                       const RobotModel& robot) {
    using K = GeometrySpec::Kind;
    switch (inner.kind) {
        case K::Full:
            return outer.kind == K::Full;
        case K::Links:
            return outer.kind == K::Full || (outer.kind == K::Links && outer.links >= inner.links);
        case K::Sphere:
            if (outer.kind != K::Sphere)
                return true;  // the sphere was checked against the robot
            {
                const double fits = inscribedSphereRadius(robot);
                const double ri = inner.radius > 0 ? inner.radius : fits;
                const double ro = outer.radius > 0 ? outer.radius : fits;
                return ri <= ro + 1e-12;
            }
    }
    return false;
}

std::string componentName(const Scene& scene, const ComponentSpec& c, int level) {
    return "level " + std::to_string(level + 1) + ", robot '" + scene.robots[c.robot].name + "'";
}

}  // namespace

std::shared_ptr<const FiberBundle> FiberBundle::build(const Scene& scene, const BundleSpec& spec,
                                                      Diagnostics& d) {
    auto fb = std::make_shared<FiberBundle>();
    fb->name_ = spec.name;
    fb->spec_ = spec;
    bool ok = true;
    const std::string where = "bundle '" + spec.name + "', ";
    if (spec.levels.empty()) {
        d.error(spec.where, where + "has no levels");
        return nullptr;
    }
    for (int k = 0; k < static_cast<int>(spec.levels.size()); ++k) {
        Level level;
        level.index = k;
        int offset = 0;
        for (const ComponentSpec& c : spec.levels[k].components) {
            const Robot& robot = scene.robots[c.robot];
            const std::string who = where + componentName(scene, c, k);
            std::string error;
            LevelComponent lc;
            lc.robot = c.robot;
            lc.geometry = c.geometry;
            lc.space = c.space;
            lc.model = componentModel(robot, c.geometry, &error);
            if (!lc.model) {
                d.error(c.where, who + ": " + error);
                ok = false;
                continue;
            }
            const int prefix = projectionPrefix(c.space, robot.space);
            if (prefix < 0) {
                d.error(c.where, who + ": space " + c.space.name() +
                                     " is not a projection of the robot's space " +
                                     robot.space.name());
                ok = false;
                continue;
            }
            if (!spaceFitsGeometry(c.space, c.geometry, robot.model->dof(), &error)) {
                d.error(c.where, who + ": " + error);
                ok = false;
                continue;
            }
            if (dropsRotation(c.space, robot.space) &&
                c.geometry.kind != GeometrySpec::Kind::Sphere &&
                !rotationInvariant(*lc.model, c.space.kind == SpaceKind::R2)) {
                d.error(c.where,
                        who + ": space " + c.space.name() + " drops the rotation of " +
                            robot.space.name() +
                            ", which is admissible only for a geometry symmetric about the root "
                            "(use geometry: sphere)");
                ok = false;
                continue;
            }
            lc.offset = offset;
            offset += c.space.reals();
            level.start.insert(level.start.end(), robot.start.begin(),
                               robot.start.begin() + prefix);
            level.goal.insert(level.goal.end(), robot.goal.begin(), robot.goal.begin() + prefix);
            level.components.push_back(lc);
        }
        fb->levels_.push_back(std::move(level));
    }
    if (!ok)
        return nullptr;

    // Projections between adjacent levels, component by component.
    for (int k = 0; k + 1 < fb->size(); ++k) {
        const Level& base = fb->levels_[k];
        const Level& bundle = fb->levels_[k + 1];
        std::vector<ComponentProjection> projs;
        for (const LevelComponent& b : base.components)
            if (!bundle.component(b.robot)) {
                d.error(spec.levels[k].where, where + "robot '" + scene.robots[b.robot].name +
                                                  "' is on level " + std::to_string(k + 1) +
                                                  " but not on level " + std::to_string(k + 2) +
                                                  "; a robot, once added, stays");
                ok = false;
            }
        for (size_t i = 0; i < bundle.components.size(); ++i) {
            const LevelComponent& c = bundle.components[i];
            ComponentProjection p;
            p.bundleOffset = c.offset;
            p.bundleReals = c.space.reals();
            const LevelComponent* a = base.component(c.robot);
            if (a) {
                const ComponentSpec& cs = spec.levels[k + 1].components[i];
                const std::string who = where + componentName(scene, cs, k + 1);
                p.baseOffset = a->offset;
                p.keep = projectionPrefix(a->space, c.space);
                p.type = p.keep == p.bundleReals ? ComponentProjection::Type::Identity
                                                 : ComponentProjection::Type::Prefix;
                if (p.keep < 0) {
                    d.error(cs.where, who + ": " + c.space.name() + " does not project onto " +
                                          a->space.name() + " of level " + std::to_string(k + 1));
                    ok = false;
                } else if (!geometryContained(a->geometry, c.geometry,
                                              *scene.robots[c.robot].model)) {
                    d.error(cs.where, who + ": its geometry on level " + std::to_string(k + 1) +
                                          " is not contained in its geometry here; the bundle "
                                          "would not be admissible");
                    ok = false;
                } else if (dropsRotation(a->space, c.space) &&
                           a->geometry.kind != GeometrySpec::Kind::Sphere &&
                           !rotationInvariant(*a->model, a->space.kind == SpaceKind::R2)) {
                    d.error(cs.where, who + ": projecting " + c.space.name() + " to " +
                                          a->space.name() +
                                          " drops a rotation the geometry depends on");
                    ok = false;
                }
            }
            projs.push_back(p);
        }
        fb->projections_.push_back(std::move(projs));
    }
    if (!ok)
        return nullptr;
    // A level that repeats the one below it simplifies nothing: same robots,
    // same spaces, same geometry. (The editor's Add copies a level, which
    // then must be changed before the sequence is admissible.)
    for (int k = 0; k + 1 < fb->size(); ++k) {
        const Level& base = fb->levels_[k];
        const Level& bundle = fb->levels_[k + 1];
        bool same = fb->fiberReals(k) == 0 && base.components.size() == bundle.components.size();
        for (const LevelComponent& c : bundle.components) {
            const LevelComponent* a = base.component(c.robot);
            same = same && a &&
                   geometryContained(c.geometry, a->geometry, *scene.robots[c.robot].model);
        }
        if (same) {
            d.error(spec.levels[k + 1].where,
                    where + "level " + std::to_string(k + 2) + " is the same as level " +
                        std::to_string(k + 1) +
                        ": each level must add a robot, a dimension or geometry");
            ok = false;
        }
    }
    if (!ok)
        return nullptr;
    return fb;
}

void FiberBundle::project(int k, const double* x, double* out) const {
    for (const auto& p : projections_[k])
        if (p.baseOffset >= 0)
            for (int i = 0; i < p.keep; ++i)
                out[p.baseOffset + i] = x[p.bundleOffset + i];
}

int FiberBundle::fiberReals(int k) const {
    int n = 0;
    for (const auto& p : projections_[k])
        n += p.bundleReals - (p.baseOffset >= 0 ? p.keep : 0);
    return n;
}

void FiberBundle::fiber(int k, const double* x, double* out) const {
    int f = 0;
    for (const auto& p : projections_[k]) {
        const int kept = p.baseOffset >= 0 ? p.keep : 0;
        for (int i = kept; i < p.bundleReals; ++i)
            out[f++] = x[p.bundleOffset + i];
    }
}

void FiberBundle::lift(int k, const double* base, const double* fib, double* out) const {
    int f = 0;
    for (const auto& p : projections_[k]) {
        const int kept = p.baseOffset >= 0 ? p.keep : 0;
        for (int i = 0; i < kept; ++i)
            out[p.bundleOffset + i] = base[p.baseOffset + i];
        for (int i = kept; i < p.bundleReals; ++i)
            out[p.bundleOffset + i] = fib[f++];
    }
}

bool validateBundle(const Scene& scene, const BundleSpec& spec, Diagnostics& diagnostics) {
    return FiberBundle::build(scene, spec, diagnostics) != nullptr;
}

}  // namespace mex
