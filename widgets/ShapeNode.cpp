#include "ShapeNode.h"

#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Geode>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/PolygonOffset>
#include <osg/ShapeDrawable>
#include <osgUtil/SmoothingVisitor>

#include <cmath>

namespace mex {

osg::Matrixd toOsg(const Eigen::Isometry3d& pose) {
    const Eigen::Matrix4d& m = pose.matrix();
    return osg::Matrixd(m(0, 0), m(1, 0), m(2, 0), m(3, 0),  //
                        m(0, 1), m(1, 1), m(2, 1), m(3, 1),  //
                        m(0, 2), m(1, 2), m(2, 2), m(3, 2),  //
                        m(0, 3), m(1, 3), m(2, 3), m(3, 3));
}

void setMaterial(osg::StateSet& state, const osg::Vec4f& color) {
    osg::ref_ptr<osg::Material> material = new osg::Material;
    // Colour comes from the material, not from vertex colours, so that meshes
    // can be shared between a robot and its differently coloured ghosts.
    material->setColorMode(osg::Material::OFF);
    const osg::Vec4f ambient(color.r() * 0.35f, color.g() * 0.35f, color.b() * 0.35f, color.a());
    material->setAmbient(osg::Material::FRONT_AND_BACK, ambient);
    material->setDiffuse(osg::Material::FRONT_AND_BACK, color);
    const float spec = color.a() < 1.0f ? 0.1f : 0.25f;
    material->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4f(spec, spec, spec, color.a()));
    material->setShininess(osg::Material::FRONT_AND_BACK, 40.0f);
    state.setAttributeAndModes(material, osg::StateAttribute::ON);
    if (color.a() < 1.0f) {
        state.setMode(GL_BLEND, osg::StateAttribute::ON);
        // Blend colour only: the framebuffer's alpha must stay 1, or Qt
        // composes the widget's picture as if it were partly transparent.
        state.setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                                                      GL_ONE_MINUS_SRC_ALPHA));
        state.setAttributeAndModes(new osg::Depth(osg::Depth::LEQUAL, 0.0, 1.0, false));
        // A ghost often sits exactly where its robot is (at the start).
        // Pushed back a little, it hides behind the robot there instead of
        // tinting it.
        state.setAttributeAndModes(new osg::PolygonOffset(1.0f, 1.0f));
        state.setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
    }
}

osg::ref_ptr<osg::Geometry> ShapeNodeFactory::meshGeometry(const TriangleMesh& mesh) {
    auto it = meshes_.find(&mesh);
    if (it != meshes_.end())
        return it->second;
    osg::ref_ptr<osg::Geometry> geom = new osg::Geometry;
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    vertices->reserve(mesh.vertices.size());
    for (const auto& v : mesh.vertices)
        vertices->push_back(osg::Vec3(v.x(), v.y(), v.z()));
    osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);
    triangles->reserve(mesh.faces.size() * 3);
    for (const auto& f : mesh.faces)
        for (std::uint32_t i : f)
            triangles->push_back(i);
    geom->setVertexArray(vertices);
    geom->addPrimitiveSet(triangles);
    geom->setUseDisplayList(false);
    geom->setUseVertexBufferObjects(true);
    // CAD meshes mix smooth surfaces with sharp edges; a crease angle keeps
    // both (smoothing across a 90 degree edge makes boxes look like blobs).
    osgUtil::SmoothingVisitor::smooth(*geom, osg::DegreesToRadians(40.0));
    meshes_.emplace(&mesh, geom);
    return geom;
}

osg::ref_ptr<osg::Node> ShapeNodeFactory::make(const Shape& shape, const osg::Vec4f& color) {
    osg::ref_ptr<osg::TessellationHints> hints = new osg::TessellationHints;
    hints->setDetailRatio(1.5f);
    osg::ref_ptr<osg::Drawable> drawable;
    const osg::Vec3 centre(0, 0, 0);
    const float r = static_cast<float>(shape.radius), len = static_cast<float>(shape.length);
    switch (shape.type) {
        case ShapeType::Sphere:
            drawable = new osg::ShapeDrawable(new osg::Sphere(centre, r), hints);
            break;
        case ShapeType::Box:
            drawable = new osg::ShapeDrawable(
                new osg::Box(centre, shape.size.x(), shape.size.y(), shape.size.z()), hints);
            break;
        case ShapeType::Cylinder:
        case ShapeType::Disk:
            // Both are about the z axis and centred, as in URDF and collision.
            drawable = new osg::ShapeDrawable(new osg::Cylinder(centre, r, len), hints);
            break;
        case ShapeType::Capsule:
            drawable = new osg::ShapeDrawable(new osg::Capsule(centre, r, len), hints);
            break;
        case ShapeType::Mesh:
            if (!shape.mesh || shape.mesh->faces.empty())
                return nullptr;
            drawable = meshGeometry(*shape.mesh);
            break;
    }
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(drawable);
    osg::ref_ptr<osg::MatrixTransform> node = new osg::MatrixTransform(toOsg(shape.origin));
    node->addChild(geode);
    setMaterial(*node->getOrCreateStateSet(), color);
    return node;
}

}  // namespace mex
