#include "bench/BundleRanking.h"

#include <algorithm>

namespace mex {

std::vector<BundleTrial> rankBundles(std::shared_ptr<const Scene> scene,
                                     const std::vector<BundleCandidate>& candidates,
                                     const TrialSettings& settings,
                                     const std::function<void(int, int)>& progress,
                                     const std::function<bool()>& cancelled) {
    std::vector<BundleTrial> trials;
    for (const BundleSpec& own : scene->bundles)
        trials.push_back({{own, "the scene's own sequence"}, true, {}, false, 0, 0, -1});
    for (const BundleCandidate& c : candidates)
        trials.push_back({c, false, {}, false, 0, 0, -1});
    ExplorerParams params = scene->params;
    params.budgetSamples = settings.samples;
    params.levelSamples = false;  // one budget for all, so that sequences compare
    params.budgetSeconds = 0.0;
    params.saturation = 0;
    const int count = static_cast<int>(trials.size());
    int done = 0;
    for (; done < count && !(cancelled && cancelled()); ++done) {
        const int i = done;
        BundleTrial& t = trials[i];
        t.run = runExplorer(scene, t.candidate.bundle, params, settings.seed);
        double elapsed = 0.0;
        for (const LevelStats& l : t.run.levels) {
            t.checks += l.collisionChecks;
            const bool fullLevel =
                l.level + 1 == static_cast<int>(t.candidate.bundle.levels.size());
            if (fullLevel) {
                t.fullMinima = l.minima;
                t.reachedFull = l.minima > 0;
                if (l.timeToFirst >= 0)
                    t.secondsToFull = elapsed + l.timeToFirst;
            }
            elapsed += l.seconds;
        }
        if (progress)
            progress(i + 1, count);
    }
    trials.resize(done);
    std::stable_sort(trials.begin(), trials.end(), [](const BundleTrial& a, const BundleTrial& b) {
        if (a.reachedFull != b.reachedFull)
            return a.reachedFull;
        if (a.fullMinima != b.fullMinima)
            return a.fullMinima > b.fullMinima;
        return a.checks < b.checks;
    });
    return trials;
}

}  // namespace mex
