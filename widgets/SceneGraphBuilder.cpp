#include "SceneGraphBuilder.h"

#include <osg/ComputeBoundsVisitor>
#include <osg/Geode>
#include <osg/LightModel>
#include <osg/LightSource>
#include <osg/LineStipple>
#include <osg/LineWidth>
#include <osg/PolygonOffset>

#include <algorithm>
#include <cmath>
#include <limits>

#include "DiskLabel.h"
#include "ShapeNode.h"
#include "spaces/LevelSpace.h"
#include "spaces/PathInterpolator.h"

namespace mex {

const osg::Vec4f SceneGraphBuilder::kRibbonColor(0.55f, 0.1f, 0.75f, 1.0f);

/// The nodes of one robot on the drawn level.
struct SceneGraphBuilder::RobotNodes {
    int robot = -1;
    osg::ref_ptr<osg::MatrixTransform> base;                ///< Root link pose in the world.
    std::vector<osg::ref_ptr<osg::MatrixTransform>> links;  ///< Link poses relative to the root.
};

namespace {

/// A step of 1, 2 or 5 times a power of ten giving about ten cells over \p extent.
double gridStep(double extent) {
    const double raw = extent / 10.0;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * p >= raw)
            return m * p;
    return 10.0 * p;
}

/// An unlit line geometry in one colour.
osg::ref_ptr<osg::Geometry> lines(osg::Vec3Array* points, GLenum mode, const osg::Vec4f& color) {
    osg::ref_ptr<osg::Geometry> geom = new osg::Geometry;
    geom->setVertexArray(points);
    osg::ref_ptr<osg::Vec4Array> colors = new osg::Vec4Array;
    colors->push_back(color);
    geom->setColorArray(colors, osg::Array::BIND_OVERALL);
    geom->addPrimitiveSet(new osg::DrawArrays(mode, 0, static_cast<GLsizei>(points->size())));
    geom->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    return geom;
}

}  // namespace

SceneGraphBuilder::SceneGraphBuilder() : root_(new osg::Group) {
    root_->setName("scene");
    osg::StateSet* state = root_->getOrCreateStateSet();
    state->setMode(GL_LIGHTING, osg::StateAttribute::ON);
    osg::ref_ptr<osg::LightModel> model = new osg::LightModel;
    // Mesh files do not always agree on winding; light both sides.
    model->setTwoSided(true);
    model->setAmbientIntensity(osg::Vec4f(0.25f, 0.25f, 0.27f, 1.0f));
    state->setAttributeAndModes(model);

    // A sun from above, on the side of the default viewpoint: the viewer's
    // own headlight alone lights every face the camera sees alike, which
    // makes the tops and sides of bodies indistinguishable.
    osg::ref_ptr<osg::Light> sun = new osg::Light(1);
    osg::Vec3f dir(-0.4f, -0.6f, 1.0f);
    dir.normalize();
    sun->setPosition(osg::Vec4f(dir, 0.0f));
    sun->setAmbient(osg::Vec4f(0, 0, 0, 1));
    sun->setDiffuse(osg::Vec4f(0.6f, 0.6f, 0.58f, 1));
    sun->setSpecular(osg::Vec4f(0.5f, 0.5f, 0.5f, 1));
    osg::ref_ptr<osg::LightSource> sunSource = new osg::LightSource;
    sunSource->setLight(sun);
    sunSource->setStateSetModes(*state, osg::StateAttribute::ON);
    root_->addChild(sunSource);

    grid_ = new osg::Group;
    grid_->setName("grid");
    obstacles_ = new osg::Group;
    obstacles_->setName("obstacles");
    robots_ = new osg::Group;
    robots_->setName("robots");
    ghosts_ = new osg::Group;
    ghosts_->setName("ghosts");
    ribbons_ = new osg::Group;
    ribbons_->setName("ribbons");
    for (osg::Group* g :
         {grid_.get(), obstacles_.get(), robots_.get(), ghosts_.get(), ribbons_.get()})
        root_->addChild(g);
}

SceneGraphBuilder::~SceneGraphBuilder() = default;

void SceneGraphBuilder::clear() {
    for (osg::Group* g :
         {grid_.get(), obstacles_.get(), robots_.get(), ghosts_.get(), ribbons_.get()})
        g->removeChildren(0, g->getNumChildren());
    robotNodes_.clear();
    full_.reset();
    level_ = Level();
    config_.clear();
    scene_ = Scene();
    factory_ = ShapeNodeFactory();
    groundZ_ = 0.0;
    frame_ = osg::BoundingBox();
}

bool SceneGraphBuilder::build(const Scene& scene, std::string* error) {
    clear();
    scene_ = scene;
    Diagnostics diagnostics;
    full_ = FiberBundle::build(scene_, scene_.fullBundle(), diagnostics);
    if (!full_ || full_->levels().empty()) {
        if (error)
            *error = diagnostics.format();
        clear();
        return false;
    }
    level_ = full_->levels().back();
    config_ = level_.start;

    obstacles_->addChild(buildObstacles());
    osg::ref_ptr<osg::Node> start = buildGhosts(fullLevel(), level_.start, GhostRole::Start);
    start->setName("start");
    osg::ref_ptr<osg::Node> goal = buildGhosts(fullLevel(), level_.goal, GhostRole::Goal);
    goal->setName("goal");
    ghosts_->addChild(start);
    ghosts_->addChild(goal);
    buildRobots();

    // The ground goes under the lowest body, but never below the workspace
    // and never above z = 0: planar robots are centred on z = 0 and should
    // stand on the grid, while a flying robot's ground is still the floor.
    const double low = lowestGeometry();
    groundZ_ = std::max(scene_.workspace.min().z(), std::min(0.0, low));
    grid_->addChild(buildGrid());

    const Eigen::AlignedBox3d& ws = scene_.workspace;
    frame_ = osg::BoundingBox();
    frame_.expandBy(osg::Vec3d(ws.min().x(), ws.min().y(), groundZ_));
    frame_.expandBy(osg::Vec3d(ws.max().x(), ws.max().y(), groundZ_));
    // Without the labels: a name tag keeps its size on the screen, so its
    // bound is in pixels, not metres, and framed it shrank a scene of
    // tagged robots (the mobile manipulators) to a speck.
    const bool labels = labelsVisible_;
    setLabelsVisible(false);
    osg::ComputeBoundsVisitor bodies;
    obstacles_->accept(bodies);
    ghosts_->accept(bodies);
    robots_->accept(bodies);
    setLabelsVisible(labels);
    if (bodies.getBoundingBox().valid())
        frame_.expandBy(bodies.getBoundingBox());
    return true;
}

const Level& SceneGraphBuilder::fullLevel() const {
    return full_->levels().back();
}

double SceneGraphBuilder::lowestGeometry() const {
    osg::ComputeBoundsVisitor bounds;
    obstacles_->accept(bounds);
    ghosts_->accept(bounds);
    robots_->accept(bounds);
    const osg::BoundingBox& box = bounds.getBoundingBox();
    return box.valid() ? box.zMin() : std::numeric_limits<double>::infinity();
}

osg::ref_ptr<osg::Node> SceneGraphBuilder::buildObstacles() {
    osg::ref_ptr<osg::Group> group = new osg::Group;
    for (const Obstacle& o : scene_.obstacles) {
        osg::ref_ptr<osg::Node> node = factory_.make(o.shape, toOsg(o.shape.color));
        if (!node)
            continue;
        node->setName(o.name);
        group->addChild(node);
    }
    return group;
}

void SceneGraphBuilder::buildRobots() {
    robots_->removeChildren(0, robots_->getNumChildren());
    robotNodes_.clear();
    for (const LevelComponent& c : level_.components) {
        const Robot& robot = scene_.robots[c.robot];
        RobotNodes nodes;
        nodes.robot = c.robot;
        nodes.base = new osg::MatrixTransform;
        nodes.base->setName(robot.name);
        // Only the transforms change while a robot moves.
        nodes.base->setDataVariance(osg::Object::DYNAMIC);
        for (const Link& link : c.model->links()) {
            osg::ref_ptr<osg::MatrixTransform> t = new osg::MatrixTransform;
            t->setName(link.name);
            t->setDataVariance(osg::Object::DYNAMIC);
            for (const Shape& s : drawnShapes(link)) {
                const osg::Vec4f color = toOsg(s.hasColor ? s.color : robot.color);
                if (osg::ref_ptr<osg::Node> n = factory_.make(s, color))
                    t->addChild(n);
            }
            nodes.base->addChild(t);
            nodes.links.push_back(t);
        }
        if (!nodes.links.empty())
            addLabel(*nodes.links.front(), *c.model, c.robot, toOsg(robot.color));
        robots_->addChild(nodes.base);
        robotNodes_.push_back(std::move(nodes));
    }
    setConfiguration(config_);
}

bool SceneGraphBuilder::setLevel(const Level& level, const std::vector<double>& x) {
    if (!hasScene() || static_cast<int>(x.size()) != level.reals())
        return false;
    level_ = level;
    config_ = x;
    buildRobots();
    return true;
}

bool SceneGraphBuilder::setConfiguration(const std::vector<double>& x) {
    if (!hasScene() || static_cast<int>(x.size()) != level_.reals())
        return false;
    config_ = x;
    std::vector<Eigen::Isometry3d> poses;
    for (size_t i = 0; i < level_.components.size(); ++i) {
        const Eigen::Isometry3d base = level_.components[i].linkPoses(scene_, x.data(), poses);
        RobotNodes& nodes = robotNodes_[i];
        nodes.base->setMatrix(toOsg(base));
        const Eigen::Isometry3d inv = base.inverse();
        for (size_t l = 0; l < nodes.links.size(); ++l)
            nodes.links[l]->setMatrix(toOsg(inv * poses[l]));
    }
    return true;
}

osg::MatrixTransform* SceneGraphBuilder::robotNode(int robot) const {
    for (const RobotNodes& n : robotNodes_)
        if (n.robot == robot)
            return n.base.get();
    return nullptr;
}

osg::MatrixTransform* SceneGraphBuilder::linkNode(int robot, int link) const {
    for (const RobotNodes& n : robotNodes_)
        if (n.robot == robot)
            return link >= 0 && link < static_cast<int>(n.links.size()) ? n.links[link].get()
                                                                        : nullptr;
    return nullptr;
}

osg::Vec3d SceneGraphBuilder::tracePoint(const Scene& scene, const LevelComponent& c,
                                         const double* x, bool tip) {
    std::vector<Eigen::Isometry3d> poses;
    c.linkPoses(scene, x, poses);
    const int link = c.space.hasMovingBase() && !tip ? 0 : c.model->tipLink();
    return toOsg(Eigen::Vector3d(poses[link].translation()));
}

bool SceneGraphBuilder::hasTipTrace(const LevelComponent& c) {
    return c.model && c.space.hasMovingBase() && c.space.hasJoints() && c.model->tipLink() > 0;
}

std::vector<osg::Vec3d> SceneGraphBuilder::trace(const Scene& scene, const Level& level,
                                                 const LevelComponent& c,
                                                 const std::vector<std::vector<double>>& path,
                                                 bool tip) {
    std::vector<osg::Vec3d> points;
    const size_t n = static_cast<size_t>(level.reals());
    for (const auto& x : path)
        if (x.size() != n)
            return points;
    if (path.empty())
        return points;
    // Interpolated as the planner does (angles wrap, rotations slerp), so the
    // trace is the motion the robot really makes between waypoints.
    for (const auto& x : PathInterpolator(scene, level, path).densified(0.004, 250))
        points.push_back(tracePoint(scene, c, x.data(), tip));
    return points;
}

osg::Node* SceneGraphBuilder::addRibbon(const Level& level,
                                        const std::vector<std::vector<double>>& path,
                                        const osg::Vec4f& color, float width) {
    return ribbon(
        level, path, [&color](const LevelComponent&) { return color; }, width);
}

osg::Node* SceneGraphBuilder::addRobotRibbons(const Level& level,
                                              const std::vector<std::vector<double>>& path,
                                              float width) {
    return ribbon(
        level, path,
        [this](const LevelComponent& c) {
            const osg::Vec4f own = toOsg(scene_.robots[c.robot].color);
            return osg::Vec4f(own.r() * kRobotRibbonShade, own.g() * kRobotRibbonShade,
                              own.b() * kRobotRibbonShade, 1.0f);
        },
        width);
}

osg::Node* SceneGraphBuilder::ribbon(
    const Level& level, const std::vector<std::vector<double>>& path,
    const std::function<osg::Vec4f(const LevelComponent&)>& colorOf, float width) {
    if (!hasScene() || path.empty())
        return nullptr;
    for (const auto& x : path)
        if (static_cast<int>(x.size()) != level.reals())
            return nullptr;
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName("ribbon");
    for (const LevelComponent& c : level.components) {
        osg::ref_ptr<osg::Vec3Array> points = new osg::Vec3Array;
        for (const osg::Vec3d& p : trace(scene_, level, c, path))
            points->push_back(p);
        osg::ref_ptr<osg::Geometry> strip = lines(points, GL_LINE_STRIP, colorOf(c));
        strip->setName(scene_.robots[c.robot].name);
        geode->addDrawable(strip);
        if (!hasTipTrace(c))
            continue;
        // The hand of a mobile manipulator, dashed: the base's line alone
        // does not tell two ways of reaching past another robot apart.
        osg::ref_ptr<osg::Vec3Array> tip = new osg::Vec3Array;
        for (const osg::Vec3d& p : trace(scene_, level, c, path, true))
            tip->push_back(p);
        osg::ref_ptr<osg::Geometry> hand = lines(tip, GL_LINE_STRIP, colorOf(c));
        hand->setName(scene_.robots[c.robot].name + " tip");
        hand->getOrCreateStateSet()->setAttributeAndModes(new osg::LineStipple(2, 0x0F0F));
        geode->addDrawable(hand);
    }
    osg::StateSet* state = geode->getOrCreateStateSet();
    state->setAttributeAndModes(new osg::LineWidth(width));
    state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    ribbons_->addChild(geode);
    return geode.get();
}

void SceneGraphBuilder::clearRibbons() {
    ribbons_->removeChildren(0, ribbons_->getNumChildren());
}

int SceneGraphBuilder::ribbonCount() const {
    int n = 0;  // ticks and snapshots live beside the ribbons
    for (unsigned i = 0; i < ribbons_->getNumChildren(); ++i)
        n += ribbons_->getChild(i)->getName() == "ribbon" ? 1 : 0;
    return n;
}

void SceneGraphBuilder::setGridVisible(bool visible) {
    grid_->setNodeMask(visible ? ~0u : 0u);
}

osg::ref_ptr<osg::Node> SceneGraphBuilder::buildGrid() {
    const Eigen::AlignedBox3d& ws = scene_.workspace;
    const double x0 = ws.min().x(), x1 = ws.max().x(), y0 = ws.min().y(), y1 = ws.max().y();
    const float z = static_cast<float>(groundZ_);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName("ground");
    if (!(x1 > x0) || !(y1 > y0))
        return geode;

    osg::ref_ptr<osg::Vec3Array> quad = new osg::Vec3Array;
    quad->push_back(osg::Vec3(x0, y0, z));
    quad->push_back(osg::Vec3(x1, y0, z));
    quad->push_back(osg::Vec3(x1, y1, z));
    quad->push_back(osg::Vec3(x0, y1, z));
    osg::ref_ptr<osg::Geometry> plane =
        lines(quad, GL_TRIANGLE_FAN, osg::Vec4f(0.86f, 0.87f, 0.89f, 1));
    // Pushed back behind the grid lines in its plane, and further than the
    // ghosts are (ShapeNode.cpp), whose bottoms often lie in it as well.
    plane->getOrCreateStateSet()->setAttributeAndModes(new osg::PolygonOffset(2.0f, 2.0f));
    geode->addDrawable(plane);

    const double step = gridStep(std::max(x1 - x0, y1 - y0));
    osg::ref_ptr<osg::Vec3Array> cells = new osg::Vec3Array;
    for (double x = std::ceil(x0 / step) * step; x <= x1 + 1e-9; x += step) {
        cells->push_back(osg::Vec3(x, y0, z));
        cells->push_back(osg::Vec3(x, y1, z));
    }
    for (double y = std::ceil(y0 / step) * step; y <= y1 + 1e-9; y += step) {
        cells->push_back(osg::Vec3(x0, y, z));
        cells->push_back(osg::Vec3(x1, y, z));
    }
    geode->addDrawable(lines(cells, GL_LINES, osg::Vec4f(0.68f, 0.7f, 0.74f, 1)));

    osg::ref_ptr<osg::Vec3Array> border = new osg::Vec3Array(*quad);
    osg::ref_ptr<osg::Geometry> outline =
        lines(border, GL_LINE_LOOP, osg::Vec4f(0.42f, 0.46f, 0.54f, 1));
    outline->getOrCreateStateSet()->setAttributeAndModes(new osg::LineWidth(2.0f));
    geode->addDrawable(outline);
    return geode;
}

}  // namespace mex
