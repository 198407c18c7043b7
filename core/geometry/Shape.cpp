#include "geometry/Shape.h"

#include <algorithm>
#include <cmath>

namespace mex {

const char* shapeTypeName(ShapeType type) {
    switch (type) {
        case ShapeType::Sphere:
            return "sphere";
        case ShapeType::Box:
            return "box";
        case ShapeType::Cylinder:
            return "cylinder";
        case ShapeType::Capsule:
            return "capsule";
        case ShapeType::Disk:
            return "disk";
        case ShapeType::Mesh:
            return "mesh";
    }
    return "?";
}

bool parseMeshAxes(const std::string& text, MeshAxes& out) {
    if (text == "file")
        out = MeshAxes::File;
    else if (text == "assimp")
        out = MeshAxes::Assimp;
    else
        return false;
    return true;
}

const char* meshAxesName(MeshAxes axes) {
    return axes == MeshAxes::Assimp ? "assimp" : "file";
}

double Shape::boundingRadius() const {
    const double t = origin.translation().norm();
    switch (type) {
        case ShapeType::Sphere:
            return t + radius;
        case ShapeType::Box:
            return t + 0.5 * size.norm();
        case ShapeType::Cylinder:
        case ShapeType::Disk:
            return t + std::hypot(radius, 0.5 * length);
        case ShapeType::Capsule:
            return t + radius + 0.5 * length;
        case ShapeType::Mesh: {
            double r = 0.0;
            if (mesh) {
                for (const auto& v : mesh->vertices)
                    r = std::max(r, v.norm());
            }
            return t + r;
        }
    }
    return t;
}

namespace {

/// Ray-parity test: a ray along +x crosses a closed mesh an odd number of times
/// exactly when the point is inside. The ray is tilted slightly so that it does
/// not run along edges of axis-aligned meshes.
bool meshContains(const TriangleMesh& m, const Eigen::Vector3d& p) {
    const Eigen::Vector3d dir = Eigen::Vector3d(1.0, 1e-3, 2e-3).normalized();
    int crossings = 0;
    for (const auto& f : m.faces) {
        const Eigen::Vector3d& a = m.vertices[f[0]];
        const Eigen::Vector3d e1 = m.vertices[f[1]] - a;
        const Eigen::Vector3d e2 = m.vertices[f[2]] - a;
        const Eigen::Vector3d h = dir.cross(e2);
        const double det = e1.dot(h);
        if (std::abs(det) < 1e-14)
            continue;
        const Eigen::Vector3d s = p - a;
        const double u = s.dot(h) / det;
        if (u < 0.0 || u > 1.0)
            continue;
        const Eigen::Vector3d q = s.cross(e1);
        const double v = dir.dot(q) / det;
        if (v < 0.0 || u + v > 1.0)
            continue;
        if (e2.dot(q) / det > 0.0)
            ++crossings;
    }
    return crossings % 2 == 1;
}

}  // namespace

bool Shape::contains(const Eigen::Vector3d& pOwner) const {
    const Eigen::Vector3d p = origin.inverse() * pOwner;
    switch (type) {
        case ShapeType::Sphere:
            return p.norm() <= radius;
        case ShapeType::Box:
            return std::abs(p.x()) <= 0.5 * size.x() && std::abs(p.y()) <= 0.5 * size.y() &&
                   std::abs(p.z()) <= 0.5 * size.z();
        case ShapeType::Cylinder:
        case ShapeType::Disk:
            return std::hypot(p.x(), p.y()) <= radius && std::abs(p.z()) <= 0.5 * length;
        case ShapeType::Capsule: {
            const double z = std::clamp(p.z(), -0.5 * length, 0.5 * length);
            return (p - Eigen::Vector3d(0, 0, z)).norm() <= radius;
        }
        case ShapeType::Mesh:
            return mesh && meshContains(*mesh, p);
    }
    return false;
}

Shape eroded(const Shape& shape, double fraction) {
    Shape out = shape;
    if (fraction <= 0.0)
        return out;
    switch (shape.type) {
        case ShapeType::Sphere:
        case ShapeType::Capsule:
            out.radius *= 1.0 - fraction;
            break;
        case ShapeType::Box: {
            const double depth = fraction * 0.5 * shape.size.minCoeff();
            out.size = (shape.size.array() - 2.0 * depth).matrix();
            break;
        }
        case ShapeType::Cylinder:
        case ShapeType::Disk: {
            // A disk moves in the plane of its robot: only its radius meets
            // anything, however flat it is drawn.
            const double thinnest = shape.type == ShapeType::Disk
                                        ? shape.radius
                                        : std::min(shape.radius, 0.5 * shape.length);
            const double depth = fraction * thinnest;
            out.radius -= depth;
            out.length = std::max(0.0, shape.length - 2.0 * depth);
            break;
        }
        case ShapeType::Mesh: {
            if (!shape.mesh || shape.mesh->vertices.empty())
                break;
            Eigen::Vector3d lo = shape.mesh->vertices.front(), hi = lo;
            for (const auto& v : shape.mesh->vertices) {
                lo = lo.cwiseMin(v);
                hi = hi.cwiseMax(v);
            }
            const Eigen::Vector3d centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
            // Flat meshes (a plate of zero thickness) erode along their other axes.
            double thinnest = 0.0;
            for (int i = 0; i < 3; ++i)
                if (half[i] > 0.0 && (thinnest == 0.0 || half[i] < thinnest))
                    thinnest = half[i];
            const double depth = fraction * thinnest;
            Eigen::Vector3d scale = Eigen::Vector3d::Ones();
            for (int i = 0; i < 3; ++i)
                if (half[i] > 0.0)
                    scale[i] = (half[i] - depth) / half[i];
            auto mesh = std::make_shared<TriangleMesh>(*shape.mesh);
            for (auto& v : mesh->vertices)
                v = centre + (v - centre).cwiseProduct(scale);
            mesh->scale = shape.mesh->scale.cwiseProduct(scale);
            out.mesh = std::move(mesh);
            break;
        }
    }
    return out;
}

}  // namespace mex
