#pragma once
/// \file Shape.h
/// Geometric primitives and triangle meshes shared by robots and obstacles.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mex {

/// RGBA colour, components in [0, 1].
struct Color {
    float r = 0.7f, g = 0.7f, b = 0.7f, a = 1.0f;
};

/// A triangle mesh in its own frame, loaded once and shared by every user.
struct TriangleMesh {
    std::string path;                                 ///< File it was loaded from.
    std::vector<Eigen::Vector3d> vertices;            ///< Vertex positions (scaled).
    std::vector<std::array<std::uint32_t, 3>> faces;  ///< Vertex indices per triangle.
};

/// Kinds of geometry. A disk is a vertical cylinder that planar robots use.
enum class ShapeType { Sphere, Box, Cylinder, Capsule, Disk, Mesh };

/// Lower-case name of a shape type as written in scene files ("sphere", ...).
const char* shapeTypeName(ShapeType type);

/// One piece of geometry with its pose relative to the frame that owns it.
struct Shape {
    ShapeType type = ShapeType::Sphere;
    double radius = 0.0;                             ///< Sphere, cylinder, capsule, disk.
    double length = 0.0;                             ///< Cylinder, capsule, disk: extent along z.
    Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< Box: full edge lengths.
    std::shared_ptr<const TriangleMesh> mesh;        ///< Mesh: the triangles (scale applied).
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< Pose in the owner's frame.
    Color color;                                               ///< Display colour.
    bool hasColor = false;  ///< Whether color was given explicitly.

    /// Radius of a sphere about the shape's origin that contains the shape.
    double boundingRadius() const;
    /// Whether point p (in the owner's frame) lies inside the shape.
    bool contains(const Eigen::Vector3d& p) const;
};

}  // namespace mex
