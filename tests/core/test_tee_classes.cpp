// The Solovey tee's full level lists more minima than the pairwise windings
// tell apart (a median 5 of 2 over 10 seeds): are the extra ones variants?
// The tee's own oracle (bench/TeeClasses.h: the disks' order swaps,
// labelled by who passes above and whether the third waits higher in the
// stem, reduced by the relation a vertical stack of three gives) says they
// are classes; the bench counts them by it. Nothing here shares code with
// the explorer's class test, and nothing depends on machine speed.
#include <QtTest>

#include <algorithm>
#include <set>

#include "ExplorerFor.h"
#include "bench/Benchmark.h"
#include "bench/TeeClasses.h"
#include "explorer/Explorer.h"

using namespace mex;
using namespace mex::tee;

class TestTeeClasses : public QObject {
    Q_OBJECT
  private slots:
    void everyStackLoopIsTrivial() {
        // The oracle itself: each stack's loop, from any of its orders and
        // either way round, reduces to nothing; a swap and its reverse too.
        std::array<int, 3> d{1, 2, 3};
        do {
            const Word loop = stackLoop(d[0], d[1], d[2]);
            for (size_t k = 0; k < loop.size(); ++k) {
                Word turned(loop.begin() + static_cast<long>(k), loop.end());
                turned.insert(turned.end(), loop.begin(), loop.begin() + static_cast<long>(k));
                QCOMPARE(text(reduce(turned)), std::string("(empty)"));
                Word back;
                for (auto it = turned.rbegin(); it != turned.rend(); ++it)
                    back.push_back(it->reversed());
                QCOMPARE(text(reduce(back)), std::string("(empty)"));
            }
            QCOMPARE(text(reduce({loop[0], loop[0].reversed()})), std::string("(empty)"));
        } while (std::next_permutation(d.begin(), d.end()));
        // "1 over 2, 1 over 3, 2 over 3" with and without disk 1 waiting
        // higher in the stem during the last swap: two classes.
        const Word low{{{1, 2, 3}, {2, 1, 3}, 1, false},
                       {{2, 1, 3}, {2, 3, 1}, 1, false},
                       {{2, 3, 1}, {3, 2, 1}, 2, false}};
        Word high = low;
        high.back().third = true;
        QVERIFY(text(reduce(low)) != text(reduce(high)));
    }

    void everyListedMinimumIsItsOwnClass() {
        // Under the stopping rule (the tee has no sample budget since 24 Dec
        // 2026) seeds 1-3 list 5, 3 and 5 full-level minima under the
        // expanded second-level minimum with either bundle. With the
        // budgets it had (5000, 20000, 40000 samples) they listed 5, 3, 5
        // (123) and 4, 3, 5 (321), and the count per seed scattered from 1
        // to 5, so that any floor per seed is a seed's luck: seeds 1-60 of
        // 123 listed a mean 4.22, seeds 1-30 of 321 4.00. At least 3, so
        // that several are compared.
        for (const char* bundle : {"123", "321"})
            for (unsigned seed : {1u, 2u, 3u})
                ownClasses(bundle, seed);
    }

  private:
    /// Checks that the full-level minima of \p bundle with \p seed differ.
    void ownClasses(const char* bundle, unsigned seed) {
        const auto explorer = test::explorerFor("scenes/solovey_tee.yaml", bundle, seed);
        Explorer& ex = *explorer;
        const Scene& scene = ex.scene();
        int node = 0;
        for (int level = 0; level < 2; ++level) {
            ex.expand(node);
            node = ex.tree().cheapestChild(node);
            QVERIFY(node > 0);
        }
        ex.expand(node);
        const Level& level = ex.bundle().levels().back();
        QVERIFY(applies(scene, level));
        QVERIFY(!applies(scene, ex.bundle().levels().front()));
        // Not for another file, nor for a stem wide enough for two disks.
        Scene other = scene;
        other.path = "scenes/other.yaml";
        QVERIFY(!applies(other, level));
        Scene wide = scene;
        for (Obstacle& o : wide.obstacles)
            if (o.name == "stem_right")
                o.shape.origin.translation().x() += 0.1;
        QVERIFY(!applies(wide, level));
        std::set<std::string> words;
        std::vector<Path> minima;
        for (int id : ex.tree().node(node).children) {
            // Read clean at three directions off x, which agree.
            const std::string word = classWord(scene, level, ex.tree().node(id).path);
            QVERIFY2(!word.empty(), qPrintable(QString("seed %1, minimum %2").arg(seed).arg(id)));
            words.insert(word);
            minima.push_back(ex.tree().node(id).path);
        }
        const size_t listed = ex.tree().node(node).children.size();
        QVERIFY2(listed >= 3 && words.size() == listed,
                 qPrintable(QString("bundle %1, seed %2: %3 minima, %4 classes")
                                .arg(bundle)
                                .arg(seed)
                                .arg(listed)
                                .arg(words.size())));
        // The bench's oracle column counts by these words too.
        QCOMPARE(oracleClasses(scene, level, minima), static_cast<int>(words.size()));
    }
};

QTEST_GUILESS_MAIN(TestTeeClasses)
#include "test_tee_classes.moc"
