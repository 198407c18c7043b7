#include "collision/CollisionGeometry.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

namespace mex {

namespace {

std::shared_ptr<fcl::CollisionGeometryd> meshGeometry(
    const std::shared_ptr<const TriangleMesh>& mesh) {
    static std::mutex mutex;
    static std::map<const TriangleMesh*, std::weak_ptr<fcl::CollisionGeometryd>> cache;
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(mesh.get()); it != cache.end())
        if (auto g = it->second.lock())
            return g;
    auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<fcl::Triangle> tris;
    tris.reserve(mesh->faces.size());
    for (const auto& f : mesh->faces)
        tris.emplace_back(f[0], f[1], f[2]);
    model->beginModel();
    model->addSubModel(mesh->vertices, tris);
    model->endModel();
    model->computeLocalAABB();
    // Keep the mesh alive as long as its tree: the cache is keyed by its address.
    std::shared_ptr<fcl::CollisionGeometryd> g(model.get(),
                                               [model, mesh](fcl::CollisionGeometryd*) {});
    cache[mesh.get()] = g;
    return g;
}

bool vertical(const Eigen::Isometry3d& t) {
    return std::abs(t.linear()(2, 2)) > 1.0 - 1e-9;
}

/// \p p in the frame of \p t (cheaper than forming t.inverse()).
Eigen::Vector3d toLocal(const Eigen::Isometry3d& t, const Eigen::Vector3d& p) {
    return t.linear().transpose() * (p - t.translation());
}

/// Disk or box footprint against a disk: both extruded along world z.
bool planarOverlapZ(double az, double ah, double bz, double bh) {
    return std::abs(az - bz) <= 0.5 * (ah + bh);
}

/// Whether \p t is a cylinder, disk or capsule: round about its z axis.
bool roundShape(ShapeType t) {
    return t == ShapeType::Cylinder || t == ShapeType::Disk || t == ShapeType::Capsule;
}

/// Squared distance between the segments \p p + s \p u and \p q + t \p v,
/// s, t in [-1, 1] (closest points clamped in turn, Ericson 2005, 5.1.9).
double segmentDistanceSquared(const Eigen::Vector3d& p, const Eigen::Vector3d& u,
                              const Eigen::Vector3d& q, const Eigen::Vector3d& v) {
    const Eigen::Vector3d r = p - q;
    const double a = u.squaredNorm(), e = v.squaredNorm(), f = v.dot(r);
    double s = 0.0, t = 0.0;
    if (a <= 1e-18 && e <= 1e-18)
        return r.squaredNorm();
    if (a <= 1e-18) {
        t = std::clamp(f / e, -1.0, 1.0);
    } else {
        const double c = u.dot(r);
        if (e <= 1e-18) {
            s = std::clamp(-c / a, -1.0, 1.0);
        } else {
            const double b = u.dot(v), den = a * e - b * b;
            s = den > 1e-12 * a * e ? std::clamp((b * f - c * e) / den, -1.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < -1.0 || t > 1.0) {
                t = std::clamp(t, -1.0, 1.0);
                s = std::clamp((t * b - c) / a, -1.0, 1.0);
            }
        }
    }
    return (r + s * u - t * v).squaredNorm();
}

/// Whether two round shapes (cylinder, disk, capsule) are surely apart: each
/// lies in the capsule of its radius about its axis, so axes farther apart
/// than the two radii keep them apart.
bool capsulesApart(const CollisionGeometry& a, const Eigen::Isometry3d& ta,
                   const CollisionGeometry& b, const Eigen::Isometry3d& tb) {
    const double r = a.shape.radius + b.shape.radius;
    return segmentDistanceSquared(ta.translation(), 0.5 * a.shape.length * ta.linear().col(2),
                                  tb.translation(),
                                  0.5 * b.shape.length * tb.linear().col(2)) > r * r;
}

/// Analytic test; returns -1 when the pair has no closed form here.
int analytic(const CollisionGeometry& a, const Eigen::Isometry3d& ta, const CollisionGeometry& b,
             const Eigen::Isometry3d& tb) {
    const ShapeType A = a.shape.type, B = b.shape.type;
    if (A == ShapeType::Sphere && B == ShapeType::Sphere) {
        const double r = a.shape.radius + b.shape.radius;
        return (ta.translation() - tb.translation()).squaredNorm() < r * r;
    }
    if (A == ShapeType::Sphere && B == ShapeType::Box) {
        const Eigen::Vector3d p = toLocal(tb, ta.translation());
        const Eigen::Vector3d h = 0.5 * b.shape.size;
        const Eigen::Vector3d c = p.cwiseMax(-h).cwiseMin(h);
        return (p - c).squaredNorm() < a.shape.radius * a.shape.radius;
    }
    if (A == ShapeType::Box && B == ShapeType::Sphere)
        return analytic(b, tb, a, ta);
    if (A == ShapeType::Disk && B == ShapeType::Disk && vertical(ta) && vertical(tb)) {
        if (!planarOverlapZ(ta.translation().z(), a.shape.length, tb.translation().z(),
                            b.shape.length))
            return 0;
        const double r = a.shape.radius + b.shape.radius;
        return (ta.translation().head<2>() - tb.translation().head<2>()).squaredNorm() < r * r;
    }
    if (A == ShapeType::Disk && B == ShapeType::Box && vertical(ta) && vertical(tb)) {
        const Eigen::Vector3d p = toLocal(tb, ta.translation());
        const Eigen::Vector3d h = 0.5 * b.shape.size;
        if (std::abs(p.z()) > h.z() + 0.5 * a.shape.length)
            return 0;
        const Eigen::Vector2d q = p.head<2>();
        const Eigen::Vector2d c = q.cwiseMax(-h.head<2>()).cwiseMin(h.head<2>());
        return (q - c).squaredNorm() < a.shape.radius * a.shape.radius;
    }
    if (A == ShapeType::Box && B == ShapeType::Disk)
        return analytic(b, tb, a, ta);
    // A sphere against a round shape: sphereMayTouch() measures the centre's
    // distance to it exactly (the drone's sphere against arm links).
    if (A == ShapeType::Sphere && roundShape(B))
        return sphereMayTouch(ta.translation(), a.shape.radius, b, tb) ? 1 : 0;
    if (B == ShapeType::Sphere && roundShape(A))
        return analytic(b, tb, a, ta);
    // Two links of arms that pass each other, or of one arm: on a valid path
    // most such pairs are apart, and their axes' distance says so before two
    // sphere tests and the separating axes.
    if (roundShape(A) && roundShape(B) && capsulesApart(a, ta, b, tb))
        return 0;
    return -1;
}

}  // namespace

bool boxesSeparated(const Eigen::Vector3d& ca, const Eigen::Vector3d& ha,
                    const Eigen::Isometry3d& ta, const Eigen::Vector3d& cb,
                    const Eigen::Vector3d& hb, const Eigen::Isometry3d& tb) {
    // B in A's frame: rotation R, centre offset t.
    const Eigen::Matrix3d R = ta.linear().transpose() * tb.linear();
    const Eigen::Vector3d t = ta.linear().transpose() * (tb * cb - ta * ca);
    // A small epsilon keeps parallel edges (zero cross products) from
    // declaring a false separation by rounding.
    const Eigen::Matrix3d A = R.cwiseAbs().array() + 1e-9;
    for (int i = 0; i < 3; ++i)  // A's face normals
        if (std::abs(t[i]) > ha[i] + hb.dot(A.row(i)))
            return true;
    for (int j = 0; j < 3; ++j)  // B's face normals
        if (std::abs(t.dot(R.col(j))) > ha.dot(A.col(j)) + hb[j])
            return true;
    for (int i = 0; i < 3; ++i) {  // edge-edge cross products
        const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
        for (int j = 0; j < 3; ++j) {
            const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            const double ra = ha[i1] * A(i2, j) + ha[i2] * A(i1, j);
            const double rb = hb[j1] * A(i, j2) + hb[j2] * A(i, j1);
            if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb)
                return true;
        }
    }
    return false;
}

std::shared_ptr<const CollisionGeometry> CollisionGeometry::make(const Shape& shape) {
    auto g = std::make_shared<CollisionGeometry>();
    g->shape = shape;
    Shape local = shape;
    local.origin = Eigen::Isometry3d::Identity();
    g->boundingRadius = local.boundingRadius();
    const double r = shape.radius;
    switch (shape.type) {
        case ShapeType::Sphere:
            g->fcl = std::make_shared<fcl::Sphered>(r);
            g->boxHalf = Eigen::Vector3d::Constant(r);
            break;
        case ShapeType::Box:
            g->fcl = std::make_shared<fcl::Boxd>(shape.size.x(), shape.size.y(), shape.size.z());
            g->boxHalf = 0.5 * shape.size;
            break;
        case ShapeType::Cylinder:
        case ShapeType::Disk:
            g->fcl = std::make_shared<fcl::Cylinderd>(r, shape.length);
            g->boxHalf = Eigen::Vector3d(r, r, 0.5 * shape.length);
            break;
        case ShapeType::Capsule:
            g->fcl = std::make_shared<fcl::Capsuled>(r, shape.length);
            g->boxHalf = Eigen::Vector3d(r, r, 0.5 * shape.length + r);
            break;
        case ShapeType::Mesh: {
            g->fcl = meshGeometry(shape.mesh);
            Eigen::AlignedBox3d box;
            for (const auto& v : shape.mesh->vertices)
                box.extend(v);
            if (!box.isEmpty()) {
                g->boxCenter = box.center();
                g->boxHalf = 0.5 * box.sizes();
            }
            break;
        }
    }
    return g;
}

bool sphereMayTouch(const Eigen::Vector3d& centre, double radius, const CollisionGeometry& g,
                    const Eigen::Isometry3d& pose) {
    const double r2 = radius * radius;
    switch (g.shape.type) {
        case ShapeType::Box: {
            const Eigen::Vector3d p = toLocal(pose, centre);
            const Eigen::Vector3d h = 0.5 * g.shape.size;
            return (p - p.cwiseMax(-h).cwiseMin(h)).squaredNorm() <= r2;
        }
        case ShapeType::Cylinder:
        case ShapeType::Disk: {
            const Eigen::Vector3d p = toLocal(pose, centre);
            const double dr = std::max(p.head<2>().norm() - g.shape.radius, 0.0);
            const double dz = std::max(std::abs(p.z()) - 0.5 * g.shape.length, 0.0);
            return dr * dr + dz * dz <= r2;
        }
        case ShapeType::Capsule: {
            const Eigen::Vector3d p = toLocal(pose, centre);
            const double half = 0.5 * g.shape.length;
            const Eigen::Vector3d axis(0.0, 0.0, std::clamp(p.z(), -half, half));
            const double d = std::max((p - axis).norm() - g.shape.radius, 0.0);
            return d * d <= r2;
        }
        case ShapeType::Sphere:
        case ShapeType::Mesh:
            break;
    }
    const double r = radius + g.boundingRadius;
    return (centre - pose.translation()).squaredNorm() <= r * r;
}

bool shapesCollide(const CollisionGeometry& a, const Eigen::Isometry3d& ta,
                   const CollisionGeometry& b, const Eigen::Isometry3d& tb) {
    const double r = a.boundingRadius + b.boundingRadius;
    if ((ta.translation() - tb.translation()).squaredNorm() > r * r)
        return false;
    const int fast = analytic(a, ta, b, tb);
    if (fast >= 0)
        return fast == 1;
    // Each shape's bounding sphere against the other shape itself: spares
    // the separating axes and FCL where a long or flat shape's own sphere is much
    // larger than the shape (the ground, a trunk, a link).
    if (!sphereMayTouch(ta.translation(), a.boundingRadius, b, tb) ||
        !sphereMayTouch(tb.translation(), b.boundingRadius, a, ta))
        return false;
    const bool apart = boxesSeparated(a.boxCenter, a.boxHalf, ta, b.boxCenter, b.boxHalf, tb);
    if (apart || (a.shape.type == ShapeType::Box && b.shape.type == ShapeType::Box))
        return !apart;  // two boxes: the separating axes decide exactly
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(a.fcl.get(), ta, b.fcl.get(), tb, request, result);
    return result.isCollision();
}

}  // namespace mex
