#pragma once
/// \file CollisionGeometry.h
/// One shape prepared for checking: its FCL geometry and what the analytic
/// fast path needs. Internal to collision/.

#include <fcl/fcl.h>

#include <memory>

#include "scene/Shape.h"

namespace mex {

/// A shape ready for collision queries.
struct CollisionGeometry {
    Shape shape;                                   ///< The source shape (origin = local pose).
    std::shared_ptr<fcl::CollisionGeometryd> fcl;  ///< Geometry in its own frame.
    double boundingRadius = 0.0;                   ///< About the shape's own frame origin.

    /// Prepares \p shape; mesh bounding-volume trees are shared per mesh.
    static std::shared_ptr<const CollisionGeometry> make(const Shape& shape);
};

/// Whether \p a at pose \p ta and \p b at pose \p tb overlap.
bool shapesCollide(const CollisionGeometry& a, const Eigen::Isometry3d& ta,
                   const CollisionGeometry& b, const Eigen::Isometry3d& tb);

}  // namespace mex
