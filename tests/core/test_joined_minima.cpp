// Minima that converge after they were listed (issue #14): a first search
// lists two minima of one class as a pair, too far apart for the class test
// then; later members and the end-of-expansion polish shorten one until the
// test joins them. The expansion takes the one out (Explorer::joinConverged),
// and the tree, its exports and sessions agree on it. Real explorations of
// the crossing manipulators, whose full level does this with some seeds
// (the drones' did too, before KnownClasses re-timed rigid bodies).
#include <QtTest>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "ExplorerFor.h"
#include "bench/Benchmark.h"
#include "explorer/Snapshots.h"
#include "io/JsonExport.h"
#include "io/Session.h"
#include "minima/KnownClasses.h"

using namespace mex;

namespace {

const char* const kScene = "scenes/manipulators_crossing.yaml";
const char* const kBundle = "bases";

/// Explores the manipulators as `explore --auto` does, cheapest minimum
/// first; the results of every expansion in \p results.
std::unique_ptr<Explorer> explore(unsigned seed, std::vector<ExpansionResult>* results) {
    auto ex = test::explorerFor(kScene, kBundle, seed);
    for (int node = 0;;) {
        results->push_back(ex->expand(node));
        const int next = ex->tree().cheapestChild(node);
        if (next < 0 || ex->tree().node(next).level + 1 >= ex->bundle().size())
            return ex;
        node = next;
    }
}

bool contains(const std::vector<int>& ids, int id) {
    return std::find(ids.begin(), ids.end(), id) != ids.end();
}

}  // namespace

class TestJoinedMinima : public QObject {
    Q_OBJECT
  private slots:
    void convergedMinimaAreTakenOut();
    void aNodeWithChildrenCannotBeTakenOut();
};

void TestJoinedMinima::convergedMinimaAreTakenOut() {
    int joined = 0;
    for (unsigned seed : {1u, 2u, 3u}) {
        std::vector<ExpansionResult> results;
        const auto ex = explore(seed, &results);
        const LocalMinimaTree& tree = ex->tree();
        const QString s = QString("seed %1: ").arg(seed);
        // No two listed siblings are one class by the explorer's own test.
        for (const MinimumNode& n : tree.nodes()) {
            if (n.children.empty())
                continue;
            std::vector<Path> paths;
            for (int c : n.children)
                paths.push_back(tree.node(c).path);
            const LevelContext& c = ex->level(n.level + 1);
            QVERIFY2(joinedByOwnTest(ex->scene(), c, paths) == 0,
                     qPrintable(s + QString("under node %1").arg(n.id)));
        }
        for (const ExpansionResult& r : results)
            for (const ExpansionResult::Joined& j : r.joined) {
                ++joined;
                const MinimumNode& out = tree.node(j.id);
                const MinimumNode& kept = tree.node(j.into);
                QCOMPARE(out.joined, j.into);
                QCOMPARE(kept.joined, -1);
                QCOMPARE(kept.parent, out.parent);
                QVERIFY(!contains(tree.node(out.parent).children, j.id));
                QVERIFY(contains(tree.node(out.parent).children, j.into));
                QVERIFY(!contains(r.added, j.id) && !contains(r.improved, j.id));
                QVERIFY(!contains(tree.onLevel(out.level), j.id));
                // The class keeps its shorter member (neither has children).
                QVERIFY2(kept.cost <= out.cost || !kept.children.empty(), qPrintable(s));
                // The two are one class by the test that took it out.
                KnownClasses known(ex->scene(), ex->level(out.level),
                                   kSameMinimumTube * ex->level(out.level).measure());
                known.add(kept.path);
                QCOMPARE(known.find(out.path), 0);
                // The export lists it apart, by the id it was reported with.
                const auto doc = nlohmann::json::parse(treeToJson(*ex));
                for (const auto& node : doc["nodes"])
                    QVERIFY(node["id"].get<int>() != j.id);
                bool named = false;
                for (const auto& entry : doc["joined"])
                    named = named || (entry["id"] == j.id && entry["into"] == j.into);
                QVERIFY(named);
                // Front ends' records and sessions keep it, taken out.
                QCOMPARE(nodeOf(recordOf(*ex, j.id)).joined, j.into);
                const Session back = sessionFromJson(sessionToJson(sessionOf(*ex)), "s.json");
                QCOMPARE(back.nodes[j.id].joined, j.into);
                QCOMPARE(back.nodes[out.parent].children, tree.node(out.parent).children);
                auto fresh = test::explorerFor(kScene, kBundle, seed);
                std::string error;
                QVERIFY2(fresh->restoreTree(back.nodes, &error), error.c_str());
                QCOMPARE(fresh->tree().format(), tree.format());
            }
        // Minima taken out are no longer printed among the ways.
        int printed = 0;
        const std::string text = tree.format();
        printed = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
        int listed = 0;
        for (const MinimumNode& n : tree.nodes())
            listed += n.joined < 0 ? 1 : 0;
        QCOMPARE(printed, listed);
    }
    // Seeds 1 and 2 each took one out when this test was written.
    QVERIFY2(joined >= 1, "no minimum was taken out over seeds 1-3: the test tests nothing");
}

void TestJoinedMinima::aNodeWithChildrenCannotBeTakenOut() {
    LocalMinimaTree tree;
    const Path p = {{0.0, 0.0}, {1.0, 1.0}};
    const int a = tree.add(0, 0, p, 1.0, 0.0, 0);
    const int b = tree.add(0, 0, p, 1.1, 0.0, 0);
    const int child = tree.add(a, 1, p, 2.0, 0.0, 0);
    QVERIFY_EXCEPTION_THROWN(tree.takeOut(a, b), std::logic_error);      // has a child
    QVERIFY_EXCEPTION_THROWN(tree.takeOut(child, b), std::logic_error);  // not a sibling
    QVERIFY_EXCEPTION_THROWN(tree.takeOut(b, b), std::logic_error);
    tree.takeOut(b, a);
    QCOMPARE(tree.node(0).children, std::vector<int>{a});
    QCOMPARE(tree.onLevel(0), std::vector<int>{a});
    QCOMPARE(tree.node(b).joined, a);
    QVERIFY_EXCEPTION_THROWN(tree.takeOut(b, a), std::logic_error);  // taken out already
    QCOMPARE(tree.add(0, 0, p, 1.2, 0.0, 0), 4);                     // ids stay indices
}

QTEST_APPLESS_MAIN(TestJoinedMinima)
#include "test_joined_minima.moc"
