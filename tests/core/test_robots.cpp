// Third-party robots from ../shared load completely, and forward kinematics
// agrees with the URDF chain computed here independently (Qt's XML reader
// and matrix classes, not urdfdom and Eigen).
#include <QMatrix4x4>
#include <QXmlStreamReader>
#include <QtTest>
#include <map>
#include <random>

#include "TestUtil.h"
#include "geometry/RigidTransform.h"
#include "scene/UrdfLoader.h"

using namespace mex;

namespace {

struct XmlJoint {
    QString parent, child;
    QVector3D xyz, rpy, axis{0, 0, 1};
    bool moving = false;
};

QVector3D triple(const QString& s) {
    const QStringList p = s.simplified().split(' ');
    return QVector3D(p.value(0).toFloat(), p.value(1).toFloat(), p.value(2).toFloat());
}

std::map<QString, XmlJoint> readJoints(const QString& path) {
    QFile f(path);
    f.open(QIODevice::ReadOnly);
    QXmlStreamReader xml(&f);
    std::map<QString, XmlJoint> byChild;
    XmlJoint j;
    bool inJoint = false;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()) {
            const auto a = xml.attributes();
            if (xml.name() == QLatin1String("joint")) {
                inJoint = true;
                j = XmlJoint();
                j.moving = a.value("type") != QLatin1String("fixed");
            } else if (inJoint && xml.name() == QLatin1String("parent")) {
                j.parent = a.value("link").toString();
            } else if (inJoint && xml.name() == QLatin1String("child")) {
                j.child = a.value("link").toString();
            } else if (inJoint && xml.name() == QLatin1String("origin")) {
                j.xyz = triple(a.value("xyz").toString());
                j.rpy = triple(a.value("rpy").toString());
            } else if (inJoint && xml.name() == QLatin1String("axis")) {
                j.axis = triple(a.value("xyz").toString());
            }
        } else if (xml.isEndElement() && xml.name() == QLatin1String("joint")) {
            inJoint = false;
            byChild[j.child] = j;
        }
    }
    return byChild;
}

/// Pose of \p link by walking the chain from the root with joint values \p q
/// (given in root-to-tip order of the moving joints).
QMatrix4x4 chainPose(const std::map<QString, XmlJoint>& joints, const QString& link,
                     const std::vector<double>& q) {
    std::vector<const XmlJoint*> chain;
    for (QString l = link; joints.count(l); l = joints.at(l).parent)
        chain.insert(chain.begin(), &joints.at(l));
    QMatrix4x4 T;
    size_t k = 0;
    for (const XmlJoint* j : chain) {
        QMatrix4x4 O;
        O.translate(j->xyz);
        const float deg = 180.0f / float(M_PI);
        O.rotate(j->rpy.z() * deg, 0, 0, 1);
        O.rotate(j->rpy.y() * deg, 0, 1, 0);
        O.rotate(j->rpy.x() * deg, 1, 0, 0);
        T = T * O;
        if (j->moving)
            T.rotate(float(q[k++]) * deg, j->axis);
    }
    return T;
}

}  // namespace

class TestRobots : public QObject {
    Q_OBJECT
  private slots:
    void kukaForwardKinematics_data();
    void kukaForwardKinematics();
    void kukaMeshesLoaded();
    void baxterReportsMissingVisuals();
    void firstJointsSubModel();
    void rigidTransformsMatchEigen();
};

void TestRobots::kukaForwardKinematics_data() {
    QTest::addColumn<QVector<double>>("q");
    QTest::newRow("zero") << QVector<double>{0, 0, 0, 0, 0, 0, 0};
    QTest::newRow("bent") << QVector<double>{0.3, -0.7, 1.1, 1.4, -0.5, 0.9, 2.0};
}

void TestRobots::kukaForwardKinematics() {
    if (!test::haveShared())
        QSKIP("../shared is absent: no third-party robots to load");
    QFETCH(QVector<double>, q);
    const QString path = QString(MEX_SHARED_DIR) + "/robots/kuka_iiwa/model.urdf";
    Diagnostics d;
    auto model = loadUrdf(path.toStdString(), {"test", 0, 0}, d);
    QVERIFY2(model, d.format().c_str());
    QCOMPARE(model->dof(), 7);
    std::vector<double> qv(q.begin(), q.end());
    std::vector<Eigen::Isometry3d> poses;
    model->linkPoses(Eigen::Isometry3d::Identity(), qv.data(), poses);
    const int tip = model->linkIndex("lbr_iiwa_link_7");
    QVERIFY(tip >= 0);
    const QMatrix4x4 expected = chainPose(readJoints(path), "lbr_iiwa_link_7", qv);
    for (int r = 0; r < 3; ++r) {
        QVERIFY2(std::abs(poses[tip].translation()[r] - expected(r, 3)) < 1e-4,
                 qPrintable(QString("row %1: %2 vs %3")
                                .arg(r)
                                .arg(poses[tip].translation()[r])
                                .arg(expected(r, 3))));
        for (int c = 0; c < 3; ++c)
            QVERIFY(std::abs(poses[tip].linear()(r, c) - expected(r, c)) < 1e-4);
    }
    // The arm is about 1.3 m tall when stretched: a sanity bound on the numbers.
    if (q[1] == 0.0)
        QVERIFY(std::abs(poses[tip].translation().z() - 1.266) < 0.05);
}

void TestRobots::kukaMeshesLoaded() {
    if (!test::haveShared())
        QSKIP("../shared is absent: no third-party robots to load");
    Diagnostics d;
    auto model =
        loadUrdf(std::string(MEX_SHARED_DIR) + "/robots/kuka_iiwa/model.urdf", {"test", 0, 0}, d);
    QVERIFY(model);
    QVERIFY2(d.all().empty(), d.format().c_str());
    int meshes = 0;
    for (const Link& l : model->links())
        for (const Shape& s : l.visuals)
            if (s.type == ShapeType::Mesh) {
                QVERIFY(s.mesh && !s.mesh->faces.empty());
                ++meshes;
            }
    QCOMPARE(meshes, 8);  // link_0 ... link_7, OBJ visuals
}

void TestRobots::baxterReportsMissingVisuals() {
    if (!test::haveShared())
        QSKIP("../shared is absent: no third-party robots to load");
    Diagnostics d;
    auto model =
        loadUrdf(std::string(MEX_SHARED_DIR) + "/robots/baxter_description/baxter_14dof.urdf",
                 {"test", 0, 0}, d);
    QVERIFY2(model, d.format().c_str());
    QCOMPARE(model->dof(), 14);
    QCOMPARE(d.all().size(), size_t(2));
    const std::string all = d.format();
    QVERIFY(all.find("meshes/base/PEDESTAL.DAE") != std::string::npos);
    QVERIFY(all.find("meshes/torso/base_link.DAE") != std::string::npos);
    for (const auto& m : d.all())
        QCOMPARE(m.severity, Diagnostic::Severity::Warning);
    // Everything else is there: every other mesh visual and all collision geometry.
    int visuals = 0, collisions = 0;
    for (const Link& l : model->links()) {
        visuals += static_cast<int>(l.visuals.size());
        collisions += static_cast<int>(l.collisions.size());
    }
    QFile f(QString(MEX_SHARED_DIR) + "/robots/baxter_description/baxter_14dof.urdf");
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray xml = f.readAll();
    QCOMPARE(visuals, xml.count("<visual") - 2);
    QCOMPARE(collisions, xml.count("<collision"));
    const int torso = model->linkIndex("torso");
    QVERIFY(torso >= 0);
    QVERIFY(model->links()[torso].visuals.empty());
    QVERIFY(!model->links()[torso].collisions.empty());
}

void TestRobots::firstJointsSubModel() {
    Diagnostics d;
    auto model = loadUrdf(test::dataPath("two_link.urdf"), {"test", 0, 0}, d);
    QVERIFY(model);
    QCOMPARE(model->dof(), 2);
    const RobotModel one = model->firstJoints(1);
    QCOMPARE(one.dof(), 1);
    QCOMPARE(one.links().size(), size_t(2));
    std::vector<Eigen::Isometry3d> a, b;
    const double q[2] = {0.4, 0.9};
    model->linkPoses(Eigen::Isometry3d::Identity(), q, a);
    one.linkPoses(Eigen::Isometry3d::Identity(), q, b);
    QVERIFY((a[1].translation() - b[1].translation()).norm() < 1e-12);
    // Tip of l2 at (0.5 cos q1 + ...) : planar two-link arithmetic.
    QVERIFY(std::abs(a[2].translation().x() - 0.5 * std::cos(0.4)) < 1e-12);
    QVERIFY(std::abs(a[2].translation().y() - 0.5 * std::sin(0.4)) < 1e-12);
}

void TestRobots::rigidTransformsMatchEigen() {
    // The written-out products of forward kinematics against Eigen's, for
    // random transforms, coordinate axes of either sign and general axes.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto transform = [&] {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.linear() =
            Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized())
                .toRotationMatrix();
        t.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
        return t;
    };
    const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(),
                                    Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, 2, -2) / 3.0};
    for (int i = 0; i < 200; ++i) {
        const Eigen::Isometry3d a = transform(), b = transform();
        Eigen::Isometry3d c;
        composeRigid(a, b, c);
        QVERIFY(c.isApprox(a * b, 1e-12));
        Eigen::Isometry3d alias = a;
        composeRigid(alias, b, alias);
        QVERIFY(alias.isApprox(a * b, 1e-12));
        const Eigen::Vector3d& axis = axes[i % 4];
        const double angle = 3.0 * u(rng);
        Eigen::Isometry3d r = a;
        rotateLocal(r, axis, angle);
        QVERIFY(r.isApprox(a * Eigen::AngleAxisd(angle, axis), 1e-12));
        Eigen::Isometry3d m = a;
        translateLocal(m, angle * axis);
        QVERIFY(m.isApprox(a * Eigen::Translation3d(angle * axis), 1e-12));
        QCOMPARE(c.matrix().row(3), Eigen::RowVector4d(0, 0, 0, 1));
    }
}

QTEST_APPLESS_MAIN(TestRobots)
#include "test_robots.moc"
