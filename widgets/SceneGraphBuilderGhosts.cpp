/// \file SceneGraphBuilderGhosts.cpp
/// SceneGraphBuilder's ghosts (start, goal, a path's snapshot), time ticks
/// and the robots' labels: apart from SceneGraphBuilder.cpp so that each
/// file reads in one sitting.
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/MatrixTransform>
#include <osg/NodeVisitor>
#include <osg/Point>
#include <osg/PolygonStipple>

#include "DiskLabel.h"
#include "SceneGraphBuilder.h"
#include "ShapeNode.h"
#include "spaces/PathInterpolator.h"

namespace mex {

namespace {
/// Name of every label's root node, by which the toggle finds them.
const char* const kLabelName = "robot label";

/// Diagonal stripes, 4 pixels on and 4 off: the goal ghost's hatching, which
/// tells it from the start ghost without a colour of its own.
osg::ref_ptr<osg::PolygonStipple> hatch() {
    static osg::ref_ptr<osg::PolygonStipple> stipple = [] {
        GLubyte mask[128];
        for (int y = 0; y < 32; ++y)
            for (int byte = 0; byte < 4; ++byte) {
                GLubyte bits = 0;
                for (int bit = 0; bit < 8; ++bit)
                    if (((byte * 8 + bit + y) / 4) % 2 == 0)
                        bits |= static_cast<GLubyte>(0x80 >> bit);
                mask[y * 4 + byte] = bits;
            }
        return osg::ref_ptr<osg::PolygonStipple>(new osg::PolygonStipple(mask));
    }();
    return stipple;
}
}  // namespace

osg::ref_ptr<osg::Node> SceneGraphBuilder::buildGhosts(const Level& level,
                                                       const std::vector<double>& x, GhostRole role,
                                                       const osg::Vec4f* tint) {
    osg::ref_ptr<osg::Group> group = new osg::Group;
    std::vector<Eigen::Isometry3d> poses;
    for (const LevelComponent& c : level.components) {
        const Robot& r = scene_.robots[c.robot];
        c.linkPoses(scene_, x.data(), poses);
        osg::ref_ptr<osg::Group> robot = new osg::Group;
        robot->setName(r.name);
        const auto& links = c.model->links();
        for (size_t l = 0; l < links.size(); ++l) {
            osg::ref_ptr<osg::MatrixTransform> link = new osg::MatrixTransform(toOsg(poses[l]));
            for (const Shape& s : drawnShapes(links[l])) {
                osg::Vec4f color = toOsg(s.hasColor ? s.color : r.color);
                color.a() = role == GhostRole::Start  ? kStartAlpha
                            : role == GhostRole::Goal ? kGoalAlpha
                                                      : kSnapshotAlpha;
                if (tint)
                    color = *tint;
                osg::ref_ptr<osg::Node> n = factory_.make(s, color);
                if (!n)
                    continue;
                if (role == GhostRole::Goal)
                    n->getOrCreateStateSet()->setAttributeAndModes(hatch());
                link->addChild(n);
            }
            robot->addChild(link);
        }
        if (!links.empty() && role != GhostRole::Snapshot)  // the robots' own labels suffice
            addLabel(*robot->getChild(0)->asGroup(), *c.model, c.robot, toOsg(r.color));
        group->addChild(robot);
    }
    return group;
}

osg::Node* SceneGraphBuilder::addSnapshot(const Level& level, const std::vector<double>& x) {
    if (!hasScene() || static_cast<int>(x.size()) != level.reals())
        return nullptr;
    osg::ref_ptr<osg::Node> node = buildGhosts(level, x, GhostRole::Snapshot);
    node->setName("snapshot");
    ribbons_->addChild(node);
    return node.get();
}

osg::Node* SceneGraphBuilder::addTintedBodies(const Level& level, const std::vector<double>& x,
                                              const osg::Vec4f& tint) {
    if (!hasScene() || static_cast<int>(x.size()) != level.reals())
        return nullptr;
    osg::ref_ptr<osg::Node> node = buildGhosts(level, x, GhostRole::Snapshot, &tint);
    node->setName("tinted bodies");
    ribbons_->addChild(node);
    return node.get();
}

void SceneGraphBuilder::removeRibbonNode(osg::Node* node) {
    if (node)
        ribbons_->removeChild(node);
}

osg::Node* SceneGraphBuilder::addTimeTicks(const Level& level,
                                           const std::vector<std::vector<double>>& path,
                                           const osg::Vec4f& color) {
    if (!hasScene() || path.empty() || static_cast<int>(path.front().size()) != level.reals())
        return nullptr;
    const PathInterpolator along(scene_, level, path);
    std::vector<std::vector<double>> moments;
    for (int i = 0; i <= 10; ++i)
        moments.push_back(along.at(i / 10.0));
    osg::ref_ptr<osg::Vec3Array> points = new osg::Vec3Array;
    for (const LevelComponent& c : level.components)
        for (const auto& x : moments)
            points->push_back(tracePoint(scene_, c, x.data()));
    osg::ref_ptr<osg::Geometry> dots = new osg::Geometry;
    dots->setVertexArray(points);
    osg::ref_ptr<osg::Vec4Array> colors = new osg::Vec4Array;
    colors->push_back(color);
    dots->setColorArray(colors, osg::Array::BIND_OVERALL);
    dots->addPrimitiveSet(new osg::DrawArrays(GL_POINTS, 0, static_cast<int>(points->size())));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName("time ticks");
    geode->addDrawable(dots);
    osg::StateSet* state = geode->getOrCreateStateSet();
    state->setAttributeAndModes(new osg::Point(9.0f));
    state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    ribbons_->addChild(geode);
    return geode.get();
}

osg::Node* SceneGraphBuilder::addRibbonTag(const osg::Vec3d& at, const std::string& text,
                                           const osg::Vec4f& color) {
    osg::ref_ptr<osg::Node> tag = robotTag(text, color, osg::BoundingSphere(at, 0.0f));
    tag->setName("ribbon tag");
    ribbons_->addChild(tag);
    return tag.get();
}

void SceneGraphBuilder::addLabel(osg::Group& link, const RobotModel& model, int index,
                                 const osg::Vec4f& color) {
    const Robot& robot = scene_.robots[index];
    osg::ref_ptr<osg::Node> label;
    if (const Shape* disk = diskShape(model))
        label = diskLabel(*disk, robotLabel(robot, index),
                          toOsg(disk->hasColor ? disk->color : robot.color));
    else {
        // Above the link's shapes in the link's own frame, where the tag
        // goes: link.getBound() is in its parent's frame, so a ghost's tag
        // (its links already posed) landed at twice its offset.
        osg::BoundingSphere body;
        for (unsigned i = 0; i < link.getNumChildren(); ++i)
            body.expandBy(link.getChild(i)->getBound());
        label = robotTag(robot.name, color, body);
    }
    label->setName(kLabelName);
    label->setNodeMask(labelsVisible_ ? ~0u : 0u);
    link.addChild(label);
}

void SceneGraphBuilder::setLabelsVisible(bool visible) {
    labelsVisible_ = visible;
    // Found by name, so that robots rebuilt for another level need no list.
    struct Toggle : osg::NodeVisitor {
        unsigned mask;
        explicit Toggle(unsigned m) : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN), mask(m) {
            setNodeMaskOverride(~0u);  // hidden labels are visited too
        }
        void apply(osg::Node& node) override {
            if (node.getName() == kLabelName)
                node.setNodeMask(mask);
            traverse(node);
        }
    } toggle(visible ? ~0u : 0u);
    root_->accept(toggle);
}

void SceneGraphBuilder::setGhostsVisible(bool visible) {
    ghosts_->setNodeMask(visible ? ~0u : 0u);
}

}  // namespace mex
