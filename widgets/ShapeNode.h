#pragma once
/// \file ShapeNode.h
/// OpenSceneGraph nodes for mex::Shape (primitives and triangle meshes) and
/// the conversions between Eigen and OSG types that every node needs.

#include <osg/Geometry>
#include <osg/Matrixd>
#include <osg/Node>
#include <osg/StateSet>
#include <osg/Vec3d>
#include <osg/Vec4f>

#include <Eigen/Geometry>
#include <map>

#include "geometry/Shape.h"
#include "kinematics/RobotModel.h"

namespace mex {

/// The OSG matrix of an isometry (OSG multiplies row vectors, hence the transpose).
osg::Matrixd toOsg(const Eigen::Isometry3d& pose);
/// The OSG vector of an Eigen point.
inline osg::Vec3d toOsg(const Eigen::Vector3d& p) {
    return osg::Vec3d(p.x(), p.y(), p.z());
}
/// The OSG colour of a mex colour.
inline osg::Vec4f toOsg(const Color& c) {
    return osg::Vec4f(c.r, c.g, c.b, c.a);
}

/// Makes shape nodes, sharing one geometry per triangle mesh between every
/// node built by the same factory (robots and their ghosts use the same meshes).
class ShapeNodeFactory {
  public:
    /// A node drawing \p shape at its origin, lit, in \p color. A colour with
    /// alpha below 1 is drawn translucent (sorted, no depth writes).
    osg::ref_ptr<osg::Node> make(const Shape& shape, const osg::Vec4f& color);

  private:
    osg::ref_ptr<osg::Geometry> meshGeometry(const TriangleMesh& mesh);

    std::map<const TriangleMesh*, osg::ref_ptr<osg::Geometry>> meshes_;
};

/// Shapes drawn for a link: what it shows, else what it collides with, so that
/// a URDF without visuals (or a proxy model) is still visible.
inline const std::vector<Shape>& drawnShapes(const Link& link) {
    return link.visuals.empty() ? link.collisions : link.visuals;
}

/// Sets a lit material of \p color on \p state; translucent if alpha < 1.
void setMaterial(osg::StateSet& state, const osg::Vec4f& color);

}  // namespace mex
