#include "ExplorationOverlay.h"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LineWidth>
#include <osg/Point>

#include <limits>

#include "spaces/PathInterpolator.h"

namespace mex {

const osg::Vec4f ExplorationOverlay::kSiblingColor(0.1f, 0.65f, 0.6f, 1.0f);
const osg::Vec4f ExplorationOverlay::kRoadmapColor(0.2f, 0.3f, 0.55f, 0.75f);
const osg::Vec4f ExplorationOverlay::kTickColor(0.25f, 0.02f, 0.35f, 1.0f);

osg::Vec4f ExplorationOverlay::compareColor(int i) {
    static const osg::Vec4f palette[] = {{0.95f, 0.2f, 0.6f, 1.0f}, {0.85f, 0.72f, 0.0f, 1.0f},
                                         {0.3f, 0.85f, 1.0f, 1.0f}, {0.55f, 0.25f, 0.1f, 1.0f},
                                         {0.2f, 0.2f, 0.2f, 1.0f},  {0.6f, 0.9f, 0.2f, 1.0f}};
    const int n = static_cast<int>(sizeof(palette) / sizeof(palette[0]));
    return palette[((i % n) + n) % n];
}

ExplorationOverlay::ExplorationOverlay(SceneGraphBuilder& builder)
    : builder_(builder), roadmap_(new osg::Group) {
    roadmap_->setName("roadmap");
    roadmap_->setNodeMask(0u);
    builder_.root()->addChild(roadmap_);
}

ExplorationOverlay::~ExplorationOverlay() {
    builder_.root()->removeChild(roadmap_);
}

bool ExplorationOverlay::showMinimum(const Level& level, const Path& path,
                                     const std::vector<Path>& siblings) {
    if (!builder_.hasScene() || path.empty() || !builder_.setLevel(level, path.front()))
        return false;
    level_ = level;
    path_ = path;
    siblings_ = siblings;
    compared_.clear();
    redrawRibbons();
    return true;
}

void ExplorationOverlay::setCompared(const std::vector<Path>& paths) {
    compared_.clear();
    if (!path_.empty())
        for (const Path& p : paths)
            if (!p.empty() && static_cast<int>(p.front().size()) == level_.reals())
                compared_.emplace_back(builder_.scene(), level_, p);
    redrawRibbons();
}

void ExplorationOverlay::setMoment(double s) {
    moment_ = s;
    placeComparedBodies();
}

void ExplorationOverlay::placeComparedBodies() {
    for (osg::Node* n : comparedBodies_)
        builder_.removeRibbonNode(n);
    comparedBodies_.clear();
    for (size_t i = 0; i < compared_.size(); ++i) {
        osg::Vec4f tint = compareColor(static_cast<int>(i));
        tint.a() = kComparedAlpha;
        comparedBodies_.push_back(builder_.addTintedBodies(level_, compared_[i].at(moment_), tint));
    }
}

void ExplorationOverlay::clear() {
    path_.clear();
    siblings_.clear();
    compared_.clear();
    comparedBodies_.clear();
    builder_.clearRibbons();
    roadmap_->removeChildren(0, roadmap_->getNumChildren());
    if (builder_.hasScene())
        builder_.setLevel(builder_.fullLevel(), builder_.fullLevel().start);
}

void ExplorationOverlay::redrawRibbons() {
    builder_.clearRibbons();
    comparedBodies_.clear();
    if (path_.empty())
        return;
    // Siblings first, so the selected ribbon is drawn over them.
    // A compared sibling is drawn once, in its compare colour: drawn twice
    // at one depth, the first line would win the depth test.
    auto compared = [this](const Path& p) {
        for (const PathInterpolator& c : compared_)
            if (c.path() == p)
                return true;
        return false;
    };
    if (siblingsVisible_)
        for (const Path& s : siblings_)
            if (!compared(s))
                builder_.addRibbon(level_, s, kSiblingColor, kSiblingWidth);
    for (size_t i = 0; i < compared_.size(); ++i)
        builder_.addRibbon(level_, compared_[i].path(), compareColor(static_cast<int>(i)),
                           kComparedWidth);
    placeComparedBodies();
    if (!ribbonVisible_)
        return;
    builder_.addRobotRibbons(level_, path_, kRibbonWidth);
    builder_.addTimeTicks(level_, path_, kTickColor);
    const std::vector<double> closest = closestApproach(builder_.scene(), level_, path_);
    if (!closest.empty())
        builder_.addSnapshot(level_, closest);
}

std::vector<double> ExplorationOverlay::closestApproach(const Scene& scene, const Level& level,
                                                        const Path& path) {
    if (level.components.size() < 2 || path.empty())
        return {};
    const PathInterpolator along(scene, level, path);
    std::vector<double> best;
    double nearest = std::numeric_limits<double>::infinity();
    const int samples = 200;
    for (int i = 0; i <= samples; ++i) {
        std::vector<double> x = along.at(static_cast<double>(i) / samples);
        std::vector<osg::Vec3d> points;
        for (const LevelComponent& c : level.components)
            points.push_back(SceneGraphBuilder::tracePoint(scene, c, x.data()));
        for (size_t a = 0; a < points.size(); ++a)
            for (size_t b = a + 1; b < points.size(); ++b) {
                const double d = (points[a] - points[b]).length();
                if (d < nearest - 1e-9) {  // the first of equally close moments
                    nearest = d;
                    best = x;
                }
            }
    }
    return best;
}

void ExplorationOverlay::setRoadmap(const Level& level, const RoadmapSnapshot& roadmap) {
    roadmap_->removeChildren(0, roadmap_->getNumChildren());
    if (!builder_.hasScene() || roadmap.vertices.empty())
        return;
    for (const auto& x : roadmap.vertices)
        if (static_cast<int>(x.size()) != level.reals())
            return;
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    for (const LevelComponent& c : level.components) {
        osg::ref_ptr<osg::Vec3Array> points = new osg::Vec3Array;
        for (const auto& x : roadmap.vertices)
            points->push_back(SceneGraphBuilder::tracePoint(builder_.scene(), c, x.data()));
        osg::ref_ptr<osg::DrawElementsUInt> lines = new osg::DrawElementsUInt(GL_LINES);
        for (const auto& [a, b] : roadmap.edges) {
            lines->push_back(static_cast<unsigned>(a));
            lines->push_back(static_cast<unsigned>(b));
        }
        osg::ref_ptr<osg::Geometry> geom = new osg::Geometry;
        geom->setVertexArray(points);
        osg::ref_ptr<osg::Vec4Array> colors = new osg::Vec4Array;
        colors->push_back(kRoadmapColor);
        geom->setColorArray(colors, osg::Array::BIND_OVERALL);
        geom->addPrimitiveSet(lines);
        geom->addPrimitiveSet(
            new osg::DrawArrays(GL_POINTS, 0, static_cast<GLsizei>(points->size())));
        geode->addDrawable(geom);
    }
    osg::StateSet* state = geode->getOrCreateStateSet();
    state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    state->setMode(GL_BLEND, osg::StateAttribute::ON);
    state->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
    state->setAttributeAndModes(new osg::LineWidth(1.0f));
    state->setAttributeAndModes(new osg::Point(4.0f));
    roadmap_->addChild(geode);
}

void ExplorationOverlay::setRibbonVisible(bool visible) {
    ribbonVisible_ = visible;
    redrawRibbons();
}

void ExplorationOverlay::setSiblingsVisible(bool visible) {
    siblingsVisible_ = visible;
    redrawRibbons();
}

void ExplorationOverlay::setRoadmapVisible(bool visible) {
    roadmapVisible_ = visible;
    roadmap_->setNodeMask(visible ? ~0u : 0u);
}

bool ExplorationOverlay::roadmapShown() const {
    return roadmapVisible_ && roadmap_->getNumChildren() > 0;
}

}  // namespace mex
