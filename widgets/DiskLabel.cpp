#include "DiskLabel.h"

#include <osg/MatrixTransform>
#include <osgText/Text>

#include <cctype>

#include "ShapeNode.h"

namespace mex {

std::string robotLabel(const Robot& robot, int index) {
    size_t digits = robot.name.size();
    while (digits > 0 && std::isdigit(static_cast<unsigned char>(robot.name[digits - 1])))
        --digits;
    if (digits < robot.name.size())
        return robot.name.substr(digits);
    return std::to_string(index + 1);
}

const Shape* diskShape(const RobotModel& model) {
    if (model.links().size() != 1)
        return nullptr;
    const auto& shapes = drawnShapes(model.links().front());
    if (shapes.size() != 1 || shapes.front().type != ShapeType::Disk)
        return nullptr;
    return &shapes.front();
}

osg::ref_ptr<osg::Node> diskLabel(const Shape& disk, const std::string& text,
                                  const osg::Vec4f& diskColor) {
    osg::ref_ptr<osgText::Text> label = new osgText::Text;
    label->setText(text);
    // OSG's built-in font: no font file to find at run time.
    label->setCharacterSizeMode(osgText::Text::OBJECT_COORDS);
    label->setCharacterSize(static_cast<float>(1.1 * disk.radius));
    label->setAxisAlignment(osgText::Text::XY_PLANE);
    label->setAlignment(osgText::Text::CENTER_CENTER);
    // Just above the top face, so that the depth test keeps it in front of it.
    label->setPosition(osg::Vec3(0.0f, 0.0f, static_cast<float>(0.5 * disk.length + 1e-3)));
    const float luminance =
        0.299f * diskColor.r() + 0.587f * diskColor.g() + 0.114f * diskColor.b();
    label->setColor(luminance > 0.45f ? osg::Vec4f(0.08f, 0.08f, 0.1f, 1.0f)
                                      : osg::Vec4f(1.0f, 1.0f, 1.0f, 1.0f));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName("label " + text);
    geode->addDrawable(label);
    osg::ref_ptr<osg::MatrixTransform> node = new osg::MatrixTransform(toOsg(disk.origin));
    node->addChild(geode);
    return node;
}

osg::ref_ptr<osg::Node> robotTag(const std::string& text, const osg::Vec4f& color,
                                 const osg::BoundingSphere& body) {
    osg::ref_ptr<osgText::Text> tag = new osgText::Text;
    tag->setText(text);
    tag->setCharacterSizeMode(osgText::Text::SCREEN_COORDS);
    tag->setCharacterSize(15.0f);
    tag->setAxisAlignment(osgText::Text::SCREEN);
    tag->setAlignment(osgText::Text::CENTER_BOTTOM);
    tag->setColor(osg::Vec4f(color.r(), color.g(), color.b(), 1.0f));
    tag->setBackdropType(osgText::Text::OUTLINE);
    tag->setBackdropColor(osg::Vec4f(0.0f, 0.0f, 0.0f, 1.0f));
    const osg::Vec3 above =
        body.valid() ? body.center() + osg::Vec3(0, 0, body.radius()) : osg::Vec3();
    tag->setPosition(above);
    // Always readable: drawn last, over whatever stands in front of it.
    osg::StateSet* state = tag->getOrCreateStateSet();
    state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
    state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    state->setRenderBinDetails(100, "RenderBin");
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName("tag " + text);
    geode->addDrawable(tag);
    return geode;
}

}  // namespace mex
