#include "ExplorationOverlay.h"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LineWidth>
#include <osg/Point>

#include <algorithm>
#include <limits>

#include "spaces/PathInterpolator.h"

namespace mex {

const osg::Vec4f ExplorationOverlay::kSiblingColor(0.1f, 0.65f, 0.6f, 1.0f);
const osg::Vec4f ExplorationOverlay::kRoadmapColor(0.2f, 0.3f, 0.55f, 0.75f);
const osg::Vec4f ExplorationOverlay::kTickColor(0.25f, 0.02f, 0.35f, 1.0f);
const osg::Vec4f ExplorationOverlay::kHighlightColor(1.0f, 0.97f, 0.45f, 1.0f);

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
                                     const std::vector<Path>& siblings,
                                     const std::vector<std::string>& siblingNames) {
    if (!builder_.hasScene() || path.empty() || !builder_.setLevel(level, path.front()))
        return false;
    level_ = level;
    path_ = path;
    siblings_ = siblings;
    siblingNames_ =
        siblingNames.size() == siblings.size() ? siblingNames : std::vector<std::string>{};
    compared_.clear();
    highlighted_.clear();
    halo_ = nullptr;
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
    siblingNames_.clear();
    compared_.clear();
    comparedBodies_.clear();
    pickable_.clear();
    highlighted_.clear();
    halo_ = nullptr;
    builder_.clearRibbons();
    roadmap_->removeChildren(0, roadmap_->getNumChildren());
    if (builder_.hasScene())
        builder_.setLevel(builder_.fullLevel(), builder_.fullLevel().start);
}

void ExplorationOverlay::redrawRibbons() {
    builder_.clearRibbons();
    comparedBodies_.clear();
    pickable_.clear();
    if (path_.empty())
        return;
    halo_ = nullptr;  // cleared with the ribbons
    drawHalo();
    using Kind = RibbonHit::Kind;
    auto pickable = [this](osg::Node* node, Kind kind, const Path& p) {
        if (node)
            pickable_.push_back({node, RibbonHit{kind, p, 0.0}});
    };
    std::vector<std::pair<osg::ref_ptr<osg::Node>, RibbonHit>> siblingsDrawn;
    // Siblings first, so the selected ribbon is drawn over them.
    // A compared sibling is drawn once, in its compare colour: drawn twice
    // at one depth, the first line would win the depth test.
    auto compared = [this](const Path& p) {
        for (const PathInterpolator& c : compared_)
            if (c.path() == p)
                return true;
        return false;
    };
    // Siblings are told apart by name, at the middle of their first robot's line.
    auto tag = [this](osg::Node* ribbon, const std::string& name, const osg::Vec4f& color) {
        const osg::Geode* g = ribbon && !name.empty() ? ribbon->asGeode() : nullptr;
        const osg::Geometry* line =
            g && g->getNumDrawables() ? g->getDrawable(0)->asGeometry() : nullptr;
        const auto* v =
            line ? dynamic_cast<const osg::Vec3Array*>(line->getVertexArray()) : nullptr;
        if (v && !v->empty())
            builder_.addRibbonTag(osg::Vec3d((*v)[v->size() / 2]), name, color);
    };
    if (siblingsVisible_)
        for (size_t i = 0; i < siblings_.size(); ++i) {
            const Path& s = siblings_[i];
            if (compared(s))
                continue;
            osg::Node* n = builder_.addRibbon(level_, s, kSiblingColor, kSiblingWidth);
            siblingsDrawn.push_back({n, RibbonHit{Kind::Sibling, s, 0.0}});
            if (!siblingNames_.empty())
                tag(n, siblingNames_[i], kSiblingColor);
        }
    std::vector<std::pair<osg::ref_ptr<osg::Node>, RibbonHit>> comparedDrawn;
    for (size_t i = 0; i < compared_.size(); ++i) {
        const osg::Vec4f color = compareColor(static_cast<int>(i));
        osg::Node* n = builder_.addRibbon(level_, compared_[i].path(), color, kComparedWidth);
        comparedDrawn.push_back({n, RibbonHit{Kind::Compared, compared_[i].path(), 0.0}});
        for (size_t j = 0; j < siblings_.size() && !siblingNames_.empty(); ++j)
            if (siblings_[j] == compared_[i].path())
                tag(n, siblingNames_[j], color);
    }
    placeComparedBodies();
    if (ribbonVisible_)
        pickable(builder_.addRobotRibbons(level_, path_, kRibbonWidth), Kind::Selected, path_);
    for (auto& d : comparedDrawn)
        pickable(d.first.get(), d.second.kind, d.second.path);
    for (auto& d : siblingsDrawn)
        pickable(d.first.get(), d.second.kind, d.second.path);
    if (!ribbonVisible_)
        return;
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

ExplorationOverlay::RibbonHit ExplorationOverlay::ribbonAt(const ScreenProjection& toScreen,
                                                           const osg::Vec2d& at,
                                                           double radius) const {
    RibbonHit best;
    double nearest = radius;
    for (const auto& [node, hit] : pickable_) {
        const osg::Geode* geode = node->asGeode();
        if (!geode)
            continue;
        double d = std::numeric_limits<double>::infinity();
        for (unsigned k = 0; k < geode->getNumDrawables(); ++k) {
            const osg::Geometry* g = geode->getDrawable(k)->asGeometry();
            const auto* v = g ? dynamic_cast<const osg::Vec3Array*>(g->getVertexArray()) : nullptr;
            if (!v || v->empty())
                continue;
            osg::Vec2d a = toScreen(osg::Vec3d((*v)[0]));
            for (size_t i = 1; i <= v->size(); ++i) {
                const osg::Vec2d b = i < v->size() ? toScreen(osg::Vec3d((*v)[i])) : a;
                // Distance from `at` to the segment a-b on the screen.
                const osg::Vec2d ab = b - a;
                const double len2 = ab.length2();
                const double t = len2 > 0 ? std::clamp((at - a) * ab / len2, 0.0, 1.0) : 0.0;
                d = std::min(d, (a + ab * t - at).length());
                a = b;
            }
        }
        // Strictly nearer by half a pixel: coinciding ribbons keep the tie order.
        if (d <= radius && (best.kind == RibbonHit::Kind::None || d < nearest - 0.5)) {
            best = hit;
            best.distance = d;
            nearest = d;
        }
    }
    return best;
}

void ExplorationOverlay::setHighlighted(const Path& path) {
    if (path == highlighted_)
        return;
    highlighted_ = path;
    // Only the halo changes: hovering must not redraw every ribbon.
    if (halo_)
        builder_.removeRibbonNode(halo_);
    halo_ = nullptr;
    if (!path_.empty())
        drawHalo();
}

void ExplorationOverlay::drawHalo() {
    if (highlighted_.empty())
        return;
    // Drawn after everything opaque (its own render bin, so its place in the
    // graph does not matter), through the depth test: at the ribbon's own
    // pixels it meets the ribbon's depth and loses (the first line drawn at
    // a depth wins), so only its edges show around the ribbon, and what
    // stands in front of the ribbon still hides it.
    halo_ = builder_.addRibbon(level_, highlighted_, kHighlightColor, kHighlightWidth);
    if (!halo_)
        return;
    halo_->setName("halo");
    halo_->getOrCreateStateSet()->setRenderBinDetails(11, "RenderBin");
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
