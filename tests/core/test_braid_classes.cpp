// The Bhattacharya square's own oracle (bench/BraidClasses.h): the braids
// three disks trace, told apart by their reduced Burau matrices. Checked on
// the braid group's relations, on recorded minima of one class that wind
// alike in different words, and on two that wind alike and are two
// classes. Nothing here shares code with the explorer's class test, and
// nothing depends on machine speed.
#include <QtTest>

#include "RecordedPaths.h"
#include "bench/BraidClasses.h"
#include "bench/ClassCount.h"
#include "bench/Fidelity.h"
#include "bundle/FiberBundle.h"
#include "scene/SceneLoader.h"

using namespace mex;
using namespace mex::braids;

class TestBraidClasses : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        Diagnostics d;
        scene_ = loadScene(test::sourcePath("scenes/bhattacharya_square.yaml"), d);
        full_ = FiberBundle::build(scene_, scene_.fullBundle(), d);
        QVERIFY2(full_, d.format().c_str());
    }

    void burauKeepsTheBraidRelations() {
        QCOMPARE(burau({1, 2, 1}), burau({2, 1, 2}));  // s1 s2 s1 = s2 s1 s2
        QCOMPARE(burau({1, -1, 2, -2}), burau({}));
        QCOMPARE(burau({-2, 1, 2}), burau({1, 2, -1}));  // conjugates by the relation
        QVERIFY(burau({1, 1}) != burau({}));             // a full twist of two is not trivial
        QVERIFY(burau({1, 2}) != burau({2, 1}));
        // A commutator winds as the empty word does, and is no trivial braid.
        QVERIFY(burau({1, 1, 2, 2, -1, -1, -2, -2}) != burau({}));
    }

    void readsOnlyTheSquare() {
        const Level& level = full_->levels().back();
        QVERIFY(applies(scene_, level));
        Scene other = scene_;
        other.path = "scenes/other.yaml";
        QVERIFY(!applies(other, level));
        Scene pillar = scene_;
        pillar.obstacles.push_back(pillar.obstacles.front());
        pillar.obstacles.back().name = "pillar";
        QVERIFY(!applies(pillar, level));
    }

    void joinsTheBraidRelationsPairs() {
        // Two pairs the explorer once listed as four (tests/data, its note):
        // each pair in other words of one braid.
        const Level& level = full_->levels().back();
        const char* file = "tests/data/bhattacharya_braid.json";
        const Path pinwheel = test::recordedPath(file, "pinwheel"),
                   passing = test::recordedPath(file, "passing");
        const Path shorter = test::recordedPath(file, "short"),
                   longer = test::recordedPath(file, "long");
        QVERIFY(braidWord(scene_, level, pinwheel) != braidWord(scene_, level, passing));
        QCOMPARE(classWord(scene_, level, pinwheel), classWord(scene_, level, passing));
        QCOMPARE(classWord(scene_, level, shorter), classWord(scene_, level, longer));
        QVERIFY(classWord(scene_, level, pinwheel) != classWord(scene_, level, shorter));
        // Waypoints added on the motions change nothing.
        Path dense;
        for (size_t i = 0; i + 1 < passing.size(); ++i)
            for (double t : {0.0, 0.5}) {
                std::vector<double> x(passing[i].size());
                for (size_t r = 0; r < x.size(); ++r)
                    x[r] = passing[i][r] + t * (passing[i + 1][r] - passing[i][r]);
                dense.push_back(x);
            }
        dense.push_back(passing.back());
        QCOMPARE(braidWord(scene_, level, dense), braidWord(scene_, level, passing));
    }

    void tellsApartMinimaThatWindAlike() {
        const Level& level = full_->levels().back();
        const char* file = "tests/data/bhattacharya_winding_alike.json";
        const Path fourth = test::recordedPath(file, "fourth"),
                   fifth = test::recordedPath(file, "fifth");
        QCOMPARE(windingClass(scene_, level, fourth).signature,
                 windingClass(scene_, level, fifth).signature);
        QVERIFY(classWord(scene_, level, fourth) != classWord(scene_, level, fifth));
        // The bench counts them as two now.
        QCOMPARE(oracleClasses(scene_, level, {fourth, fifth}), 2);
    }

  private:
    Scene scene_;
    std::shared_ptr<const FiberBundle> full_;
};

QTEST_GUILESS_MAIN(TestBraidClasses)
#include "test_braid_classes.moc"
