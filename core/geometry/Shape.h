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

/// How a mesh file's coordinates become the mesh's own frame.
enum class MeshAxes {
    /// As written in the file, the convention of URDF meshes (z up): a COLLADA
    /// file's <up_axis> is ignored, its <unit> applied.
    File,
    /// As assimp imports a file by default, which is how OMPL.app reads its
    /// problems: a COLLADA file's <up_axis> is turned to +y and its <unit>
    /// applied (OMPL.app's Z_UP files are authored with the plane in x-z so
    /// that the turn lays them in x-y).
    Assimp,
};

/// A triangle mesh in its own frame, loaded once and shared by every user.
struct TriangleMesh {
    std::string path;                                 ///< File it was loaded from.
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();  ///< Scale it was loaded with.
    MeshAxes axes = MeshAxes::File;                   ///< Axes it was loaded with.
    std::vector<Eigen::Vector3d> vertices;            ///< Vertex positions (scaled).
    std::vector<std::array<std::uint32_t, 3>> faces;  ///< Vertex indices per triangle.
};

/// Parses a `mesh_axes` value of a scene file ("file" or "assimp"); false if it is neither.
bool parseMeshAxes(const std::string& text, MeshAxes& out);
/// The `mesh_axes` value naming \p axes.
const char* meshAxesName(MeshAxes axes);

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

/// \p shape eroded by \p fraction (in [0, 1)) of its thinnest half extent
/// (a disk's radius: it moves in its plane): each dimension shrinks by the same depth,
/// so a thin part thins as much as a thick one and none vanishes. A mesh is
/// scaled about its bounding box centre, axis by axis, by that depth.
Shape eroded(const Shape& shape, double fraction);

}  // namespace mex
