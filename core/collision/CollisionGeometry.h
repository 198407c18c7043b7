#pragma once
/// \file CollisionGeometry.h
/// One shape prepared for checking: its FCL geometry and what the analytic
/// fast path needs. Internal to collision/.

#include <fcl/fcl.h>

#include <memory>

#include "geometry/Shape.h"

namespace mex {

/// A shape ready for collision queries.
struct CollisionGeometry {
    Shape shape;                                   ///< The source shape (origin = local pose).
    std::shared_ptr<fcl::CollisionGeometryd> fcl;  ///< Geometry in its own frame.
    double boundingRadius = 0.0;                   ///< About the shape's own frame origin.
    /// Bounding box in the shape's own frame (centre and half extents): the
    /// separating-axis pre-test that spares most narrow-phase calls between
    /// long thin shapes whose bounding spheres overlap.
    Eigen::Vector3d boxCenter = Eigen::Vector3d::Zero();
    Eigen::Vector3d boxHalf = Eigen::Vector3d::Zero();

    /// Prepares \p shape; mesh bounding-volume trees are shared per mesh.
    static std::shared_ptr<const CollisionGeometry> make(const Shape& shape);
};

/// Whether the boxes (centre \p ca, half extents \p ha) at \p ta and (\p cb,
/// \p hb) at \p tb are disjoint, by the 15 separating axes of two oriented
/// boxes (Gottschalk et al. 1996). Exact for boxes; for other shapes a
/// conservative "surely apart".
bool boxesSeparated(const Eigen::Vector3d& ca, const Eigen::Vector3d& ha,
                    const Eigen::Isometry3d& ta, const Eigen::Vector3d& cb,
                    const Eigen::Vector3d& hb, const Eigen::Isometry3d& tb);

/// Whether a sphere (\p centre, \p radius) may touch \p g at \p pose: false
/// only when it surely does not. Exact distances for boxes, cylinders, disks,
/// capsules and spheres; bounding spheres for meshes. The broad phase of the
/// checker and the first test of shapesCollide().
bool sphereMayTouch(const Eigen::Vector3d& centre, double radius, const CollisionGeometry& g,
                    const Eigen::Isometry3d& pose);

/// Whether \p a at pose \p ta and \p b at pose \p tb overlap.
bool shapesCollide(const CollisionGeometry& a, const Eigen::Isometry3d& ta,
                   const CollisionGeometry& b, const Eigen::Isometry3d& tb);

}  // namespace mex
