// SceneGraphBuilder without a window: the graph's structure, its transforms
// against the core's kinematics, and path ribbons.
#include <QtTest>

#include <osg/Geode>
#include <osg/Geometry>
#include <osgText/Text>

#include "DiskLabel.h"
#include "SceneGraphBuilder.h"
#include "TestUtil.h"
#include "bundle/FiberBundle.h"
#include "scene/SceneLoader.h"

using namespace mex;

namespace {

Scene load(const QString& relative) {
    Diagnostics d;
    return loadScene(QStringLiteral(MEX_SOURCE_DIR "/%1").arg(relative).toStdString(), d);
}

osg::Group* child(osg::Group* g, const std::string& name) {
    for (unsigned i = 0; i < g->getNumChildren(); ++i)
        if (g->getChild(i)->getName() == name)
            return g->getChild(i)->asGroup();
    return nullptr;
}

bool near(const osg::Vec3d& a, const osg::Vec3d& b, double tol = 1e-9) {
    return (a - b).length() < tol;
}

/// The text of the first label drawn below \p node, or empty.
std::string labelBelow(osg::Node* node) {
    struct Find : osg::NodeVisitor {
        Find() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
        std::string text;
        void apply(osg::Geode& g) override {
            for (unsigned i = 0; i < g.getNumDrawables() && text.empty(); ++i)
                if (auto* t = dynamic_cast<osgText::Text*>(g.getDrawable(i)))
                    text = t->getText().createUTF8EncodedString();
        }
    } find;
    node->accept(find);
    return find.text;
}

osg::Vec3d translation(const osg::MatrixTransform* t) {
    return t->getMatrix().getTrans();
}

}  // namespace

class TestSceneGraph : public QObject {
    Q_OBJECT
  private slots:
    void buildsObstaclesRobotsGhostsAndGrid() {
        const Scene scene = load("scenes/crossing_disks.yaml");
        SceneGraphBuilder b;
        QVERIFY(!b.hasScene());
        std::string error;
        QVERIFY2(b.build(scene, &error), error.c_str());
        QVERIFY(b.hasScene());
        osg::Group* robots = child(b.root(), "robots");
        osg::Group* ghosts = child(b.root(), "ghosts");
        QVERIFY(robots && ghosts && child(b.root(), "grid") && child(b.root(), "obstacles"));
        QCOMPARE(robots->getNumChildren(), 2u);
        QCOMPARE(child(ghosts, "start")->getNumChildren(), 2u);
        QCOMPARE(child(ghosts, "goal")->getNumChildren(), 2u);
        // Robots start at their start; ghosts sit at start and goal.
        QVERIFY(near(translation(b.robotNode(0)), osg::Vec3d(-0.8, 0, 0)));
        QVERIFY(near(translation(b.robotNode(1)), osg::Vec3d(0, -0.8, 0)));
        auto ghostLink = [&](const char* which, int robot) {
            return static_cast<osg::MatrixTransform*>(
                child(child(ghosts, which), scene.robots[robot].name)->getChild(0));
        };
        QVERIFY(near(translation(ghostLink("goal", 0)), osg::Vec3d(0.8, 0, 0)));
        QVERIFY(near(translation(ghostLink("start", 1)), osg::Vec3d(0, -0.8, 0)));
        // Disks are 0.1 high and centred on z = 0: they stand on the ground.
        QVERIFY(std::abs(b.groundHeight() + 0.05) < 1e-6);
        QVERIFY(b.robotNode(2) == nullptr);
    }

    void disksCarryTheirLabels() {
        // Bhattacharya: disks named disk1..disk3 show 1..3 on their top face.
        const Scene scene = load("scenes/bhattacharya_square.yaml");
        SceneGraphBuilder b;
        QVERIFY(b.build(scene));
        for (int r = 0; r < 3; ++r)
            QCOMPARE(labelBelow(b.robotNode(r)), std::to_string(r + 1));
        // Their start and goal ghosts carry the same numbers.
        osg::Group* ghosts = child(b.root(), "ghosts");
        for (const char* which : {"start", "goal"})
            for (int r = 0; r < 3; ++r)
                QCOMPARE(labelBelow(child(child(ghosts, which), scene.robots[r].name)),
                         std::to_string(r + 1));
        // A robot drawn from a URDF is no disk: a tag with its name instead.
        const Scene tree = load("scenes/drones_tree.yaml");
        SceneGraphBuilder drones;
        QVERIFY(drones.build(tree));
        QCOMPARE(labelBelow(drones.robotNode(0)), tree.robots[0].name);
        // Names without a number are counted from 1.
        Robot named = scene.robots[0];
        named.name = "left";
        QCOMPARE(robotLabel(named, 4), std::string("5"));
        named.name = "robot12";
        QCOMPARE(robotLabel(named, 0), std::string("12"));
        QVERIFY(diskShape(*scene.robots[0].model) != nullptr);
        QVERIFY(diskShape(*tree.robots[0].model) == nullptr);
    }

    // Tags of robots that are not disks stand over their bodies, ghosts'
    // too (a ghost's tag was placed at twice its link's offset, away from
    // any body), and framing the scene leaves them out (a tag's size is in
    // pixels: framed, the mobile manipulators shrank to a speck).
    void tagsStandOverTheirBodiesAndStayOutOfTheFrame() {
        const Scene scene = load("scenes/manipulators_crossing.yaml");
        SceneGraphBuilder b;
        QVERIFY(b.build(scene));
        struct Tags : osg::NodeVisitor {
            Tags() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
            std::vector<std::pair<std::string, osg::Vec3d>> found;  // name, world position
            void apply(osg::Geode& g) override {
                for (unsigned i = 0; i < g.getNumDrawables(); ++i)
                    if (auto* t = dynamic_cast<osgText::Text*>(g.getDrawable(i)))
                        found.emplace_back(
                            t->getText().createUTF8EncodedString(),
                            osg::Vec3d(t->getPosition()) * osg::computeLocalToWorld(getNodePath()));
            }
        };
        osg::Group* ghosts = child(b.root(), "ghosts");
        for (const char* which : {"start", "goal"})
            for (int r = 0; r < 2; ++r) {
                Tags tags;
                child(child(ghosts, which), scene.robots[r].name)->accept(tags);
                QCOMPARE(tags.found.size(), size_t(1));
                const std::vector<double>& q =
                    std::string(which) == "start" ? scene.robots[r].start : scene.robots[r].goal;
                const osg::Vec3d at = tags.found[0].second;
                QVERIFY2(std::hypot(at.x() - q[0], at.y() - q[1]) < 0.3,
                         qPrintable(QString("%1 tag of %2 at %3, %4; base at %5, %6")
                                        .arg(which)
                                        .arg(QString::fromStdString(scene.robots[r].name))
                                        .arg(at.x())
                                        .arg(at.y())
                                        .arg(q[0])
                                        .arg(q[1])));
                QVERIFY(at.z() > 0.1 && at.z() < 1.5);
            }
        const osg::BoundingBox& frame = b.frameBounds();
        QVERIFY(frame.valid());
        QVERIFY2(frame.xMax() - frame.xMin() < 4.0 && frame.zMax() < 2.5,
                 qPrintable(QString("frame %1..%2, top %3")
                                .arg(frame.xMin())
                                .arg(frame.xMax())
                                .arg(frame.zMax())));
    }

    void setConfigurationMovesTransformsOnly() {
        SceneGraphBuilder b;
        QVERIFY(b.build(load("scenes/crossing_disks.yaml")));
        osg::Node* before = b.robotNode(0)->getChild(0);
        QVERIFY(b.setConfiguration({0.5, 0.25}));
        QVERIFY(near(translation(b.robotNode(0)), osg::Vec3d(0, 0, 0)));
        QVERIFY(near(translation(b.robotNode(1)), osg::Vec3d(0, -0.4, 0)));
        QCOMPARE(b.robotNode(0)->getChild(0), before);  // not rebuilt
        QVERIFY(!b.setConfiguration({0.1}));            // wrong size: refused
        QVERIFY(near(translation(b.robotNode(1)), osg::Vec3d(0, -0.4, 0)));
        QCOMPARE(b.configuration(), (std::vector<double>{0.5, 0.25}));
    }

    void chainLinksFollowKinematics() {
        if (!test::haveShared())
            QSKIP("../shared is absent: no KUKA iiwa to build a 7-link chain from");
        const Scene scene = load("tests/data/shared_kuka.yaml");
        SceneGraphBuilder b;
        QVERIFY(b.build(scene));
        const Level& full = b.fullLevel();
        const std::vector<double> q{0.3, -0.4, 0.2, -1.2, 0.5, 0.6, -0.7};
        QVERIFY(b.setConfiguration(q));
        std::vector<Eigen::Isometry3d> poses;
        full.components[0].model->linkPoses(scene.robots[0].base, q.data(), poses);
        const osg::Matrixd base = b.robotNode(0)->getMatrix();
        QCOMPARE(static_cast<size_t>(b.robotNode(0)->getNumChildren()), poses.size());
        for (size_t l = 0; l < poses.size(); ++l) {
            const osg::Vec3d world =
                (b.linkNode(0, static_cast<int>(l))->getMatrix() * base).getTrans();
            QVERIFY2(near(world, toOsg(Eigen::Vector3d(poses[l].translation())), 1e-9),
                     qPrintable(QStringLiteral("link %1").arg(l)));
        }
        QVERIFY(b.linkNode(0, static_cast<int>(poses.size())) == nullptr);

        // A level that keeps only the first three joints draws fewer links.
        Diagnostics d;
        auto bundle = FiberBundle::build(scene, *scene.bundle("first-three"), d);
        QVERIFY(bundle);
        const Level& low = bundle->levels().front();
        QVERIFY(b.setLevel(low, low.start));
        QVERIFY(b.robotNode(0)->getNumChildren() < poses.size());
        QCOMPARE(static_cast<int>(b.robotNode(0)->getNumChildren()),
                 static_cast<int>(low.components[0].model->links().size()));
        QVERIFY(!b.setLevel(low, q));  // a full-level configuration does not fit
    }

    void ribbonTracesLineRobots() {
        SceneGraphBuilder b;
        QVERIFY(b.build(load("scenes/crossing_disks.yaml")));
        const Level& full = b.fullLevel();
        QVERIFY(b.addRibbon(full, {{0.0}}) == nullptr);  // wrong size
        QVERIFY(b.addRibbon(full, {}) == nullptr);
        QCOMPARE(b.ribbonCount(), 0);
        osg::Node* node = b.addRibbon(full, {{0.0, 0.0}, {0.5, 1.0}, {1.0, 1.0}});
        QVERIFY(node);
        QCOMPARE(b.ribbonCount(), 1);
        osg::Geode* geode = node->asGeode();
        QVERIFY(geode);
        QCOMPARE(geode->getNumDrawables(), 2u);
        auto* strip = geode->getDrawable(0)->asGeometry();
        auto* v = static_cast<osg::Vec3Array*>(strip->getVertexArray());
        QVERIFY(v->size() > 3);  // segments subdivided
        QVERIFY(near(osg::Vec3d(v->front()), osg::Vec3d(-0.8, 0, 0), 1e-6));
        QVERIFY(near(osg::Vec3d(v->back()), osg::Vec3d(0.8, 0, 0), 1e-6));
        for (size_t i = 1; i < v->size(); ++i) {
            QCOMPARE((*v)[i].y(), 0.0f);
            QVERIFY((*v)[i].x() >= (*v)[i - 1].x());
        }
        // disk2 reached its goal in the first segment and stayed there.
        auto* v2 =
            static_cast<osg::Vec3Array*>(geode->getDrawable(1)->asGeometry()->getVertexArray());
        QVERIFY(near(osg::Vec3d(v2->back()), osg::Vec3d(0, 0.8, 0), 1e-6));
        b.clearRibbons();
        QCOMPARE(b.ribbonCount(), 0);
    }

    // #16: a mobile manipulator's ribbon showed only where its base went.
    // Each one now draws a dashed second strip where its tip goes: from the
    // tip link's pose at the start to the one at the goal, off the base's
    // line. Disks and fixed-base chains keep one strip each.
    void mobileManipulatorsTraceTheirTips() {
        const Scene scene = load("scenes/manipulators_crossing.yaml");
        SceneGraphBuilder b;
        QVERIFY(b.build(scene));
        const Level& full = b.fullLevel();
        QCOMPARE(full.components.size(), size_t(2));
        osg::Node* node = b.addRibbon(full, {full.start, full.goal});
        QVERIFY(node);
        osg::Geode* geode = node->asGeode();
        QCOMPARE(geode->getNumDrawables(), 4u);  // base and tip of each
        QCOMPARE(b.ribbonCount(), 1);
        std::vector<Eigen::Isometry3d> poses;
        for (unsigned k = 0; k < 2; ++k) {
            const LevelComponent& c = full.components[k];
            QVERIFY(SceneGraphBuilder::hasTipTrace(c));
            auto* base = geode->getDrawable(2 * k)->asGeometry();
            auto* tip = geode->getDrawable(2 * k + 1)->asGeometry();
            QCOMPARE(QString::fromStdString(tip->getName()),
                     QString::fromStdString(scene.robots[c.robot].name + " tip"));
            QVERIFY(tip->getStateSet() &&
                    tip->getStateSet()->getAttribute(osg::StateAttribute::LINESTIPPLE));
            auto* bv = static_cast<osg::Vec3Array*>(base->getVertexArray());
            auto* tv = static_cast<osg::Vec3Array*>(tip->getVertexArray());
            QVERIFY(tv->size() > 3);
            c.linkPoses(scene, full.start.data(), poses);
            const Eigen::Vector3d t0 = poses[c.model->tipLink()].translation();
            QVERIFY(near(osg::Vec3d(tv->front()), osg::Vec3d(t0.x(), t0.y(), t0.z()), 1e-5));
            c.linkPoses(scene, full.goal.data(), poses);
            const Eigen::Vector3d t1 = poses[c.model->tipLink()].translation();
            QVERIFY(near(osg::Vec3d(tv->back()), osg::Vec3d(t1.x(), t1.y(), t1.z()), 1e-5));
            QVERIFY((osg::Vec3d(tv->front()) - osg::Vec3d(bv->front())).length() > 0.1);
        }
        // A disk has no tip.
        SceneGraphBuilder disks;
        QVERIFY(disks.build(load("scenes/crossing_disks.yaml")));
        QVERIFY(!SceneGraphBuilder::hasTipTrace(disks.fullLevel().components[0]));
    }

    void ribbonTracesChainTipAlongItsArc() {
        if (!test::haveShared())
            QSKIP("../shared is absent: no KUKA iiwa to build a 7-link chain from");
        const Scene scene = load("tests/data/shared_kuka.yaml");
        SceneGraphBuilder b;
        QVERIFY(b.build(scene));
        const Level& full = b.fullLevel();
        const LevelComponent& c = full.components[0];
        std::vector<double> a = full.start, g = full.start;
        g[0] += 1.2;  // only the base joint turns
        const std::vector<osg::Vec3d> pts = SceneGraphBuilder::trace(scene, full, c, {a, g});
        QVERIFY(pts.size() > 10);
        std::vector<Eigen::Isometry3d> poses;
        c.model->linkPoses(scene.robots[0].base, a.data(), poses);
        const osg::Vec3d tip = toOsg(Eigen::Vector3d(poses[c.model->tipLink()].translation()));
        QVERIFY(near(pts.front(), tip, 1e-9));
        // Turning about the vertical base axis keeps the tip at one height and
        // one distance from the axis; a chord between the ends would not.
        const osg::Vec3d axis = toOsg(Eigen::Vector3d(scene.robots[0].base.translation()));
        auto radius = [&](const osg::Vec3d& p) {
            return std::hypot(p.x() - axis.x(), p.y() - axis.y());
        };
        const double r = radius(tip);
        QVERIFY(r > 0.05);
        for (const osg::Vec3d& p : pts) {
            QVERIFY(std::abs(p.z() - tip.z()) < 1e-6);
            QVERIFY(std::abs(radius(p) - r) < 1e-6);
        }
        QVERIFY(std::abs(std::atan2(pts.back().y(), pts.back().x()) - std::atan2(tip.y(), tip.x()) -
                         1.2) < 1e-6);
    }
};

QTEST_GUILESS_MAIN(TestSceneGraph)
#include "test_scene_graph.moc"
