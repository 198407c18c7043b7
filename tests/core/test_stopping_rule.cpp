// The stopping rule (issue #14 item 3): with no sample budget an expansion
// ends by itself once the sparse roadmap saturates or rounds of new samples
// give no new minimum; caps end the rest; a sample budget still overrides
// it. Every check is on samples and outcomes, none on machine speed.
#include <QtTest>

#include "ExplorerFor.h"
#include "bench/Fidelity.h"
#include "explorer/Explorer.h"

using namespace mex;

namespace {

/// The scene's default bundle (test::explorerFor).
std::unique_ptr<Explorer> explorerFor(const std::string& rel, unsigned seed,
                                      const std::function<void(ExplorerParams&)>& adjust = {}) {
    return test::explorerFor(rel, "", seed, adjust);
}

bool endedByTheRule(ExpansionResult::Stop s) {
    using Stop = ExpansionResult::Stop;
    return s == Stop::Saturated || s == Stop::Settled || s == Stop::Enough;
}

}  // namespace

class TestStoppingRule : public QObject {
    Q_OBJECT
  private slots:
    void crossingDisksEndByThemselvesWithBothMinima() {
        for (unsigned seed : {1u, 2u, 3u}) {
            auto ex = explorerFor("scenes/crossing_disks.yaml", seed);
            QCOMPARE(ex->params().budgetSamples, 0);  // the scene sets no budget
            const ExpansionResult r = ex->expand(0);
            const QString what = QString("seed %1: %2").arg(seed).arg(stopName(r.stop));
            QVERIFY2(endedByTheRule(r.stop), qPrintable(what));
            QCOMPARE(r.status, ExpansionResult::Status::Found);
            QCOMPARE(ex->tree().node(0).children.size(), size_t(2));
            // Far below the cap: the rule, not the cap, ended it.
            QVERIFY2(r.samples < ex->params().sampleCap / 10, qPrintable(what));
        }
    }

    void theRuleIsReproducible() {
        // Same seed, same samples and same minima: no clock in the rule.
        auto a = explorerFor("scenes/fidelity/pillars_gap.yaml", 4);
        auto b = explorerFor("scenes/fidelity/pillars_gap.yaml", 4);
        const ExpansionResult ra = a->expand(0), rb = b->expand(0);
        QCOMPARE(ra.samples, rb.samples);
        QCOMPARE(ra.stop, rb.stop);
        QCOMPARE(a->tree().size(), b->tree().size());
        for (int i = 1; i < a->tree().size(); ++i)
            QCOMPARE(a->tree().node(i).cost, b->tree().node(i).cost);
    }

    void aSampleBudgetOverridesTheRule() {
        auto ex = explorerFor("scenes/crossing_disks.yaml", 1,
                              [](ExplorerParams& p) { p.budgetSamples = 300; });
        const ExpansionResult r = ex->expand(0);
        QCOMPARE(r.stop, ExpansionResult::Stop::Budget);
        QCOMPARE(r.samples, 300L);
    }

    void capsEndALevelThatNeverConnects() {
        // Two disks that cannot pass each other: the roadmap never joins
        // start and goal, so only the sample cap ends the expansion.
        const Scene s = test::corridorTooNarrow();
        auto scene = std::make_shared<Scene>(s);
        Diagnostics d;
        auto bundle = FiberBundle::build(*scene, *scene->bundle(""), d);
        QVERIFY(bundle);
        ExplorerParams p = scene->params;
        p.sampleCap = 4000;
        p.budgetSeconds = 0;  // no time cap: the result must not depend on speed
        Explorer ex(scene, bundle, p);
        const ExpansionResult r = ex.expand(0);
        QCOMPARE(r.stop, ExpansionResult::Stop::SampleCap);
        QCOMPARE(r.samples, 4000L);
        QCOMPARE(r.status, ExpansionResult::Status::Infeasible);
    }

    void progressShowsTheRulesState() {
        auto ex = explorerFor("scenes/fidelity/two_disks_swap.yaml", 1);
        std::vector<ExplorerProgress> seen;
        ex->expand(0, ompl::base::plannerNonTerminatingCondition(),
                   [&](const ExplorerProgress& p) { seen.push_back(p); });
        QVERIFY(!seen.empty());
        long quietMax = 0;
        for (const ExplorerProgress& p : seen) {
            QCOMPARE(p.saturation, long(ex->params().saturation));
            QCOMPARE(p.sampleCap, long(ex->params().sampleCap));
            QVERIFY(p.settleRounds > 0);
            QVERIFY(p.idleRounds <= p.settleRounds);
            QVERIFY(p.quietSamples <= p.saturation);
            quietMax = std::max(quietMax, p.quietSamples);
        }
        QVERIFY(quietMax > 0);
    }

    void narrowCorridorBothClassesOverThreeSeeds() {
        // A corridor one disk wide with a pocket: the classes are found
        // without a budget guessed for the passage.
        const FidelityCase* c = findFidelityCase("fidelity/corridor_pocket.yaml");
        QVERIFY(c);
        for (unsigned seed : {1u, 2u, 3u}) {
            const FidelityRun r = runFidelity(*c, test::sourcePath("scenes"), seed);
            QVERIFY2(r.found == 2, qPrintable(QString("seed %1: %2 of 2").arg(seed).arg(r.found)));
            QCOMPARE(r.cycling, 0);
        }
    }
};

QTEST_APPLESS_MAIN(TestStoppingRule)
#include "test_stopping_rule.moc"
