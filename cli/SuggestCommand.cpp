// `motion-explorer-cli suggest SCENE [--top K] [--samples N] [--seed N]`
#include <iomanip>
#include <iostream>

#include "bench/BundleRanking.h"
#include "bundle/FiberBundle.h"
#include "cli/Commands.h"
#include "cli/Options.h"
#include "exploration/Exploration.h"
#include "io/SceneWriter.h"

namespace mex::cli {

namespace {

const char* const kUsage =
    "usage: motion-explorer-cli suggest SCENE [--top K] [--samples N] [--seed N]\n"
    "  proposes fiber-bundle sequences from the scene's structure, runs a short trial\n"
    "  exploration of each and of the scene's own (N samples per expansion, default 1000;\n"
    "  seed 1), and lists the best K (default 5) with the YAML to paste under 'bundles:'.\n";

}  // namespace

int suggest(const std::vector<std::string>& args) {
    Options opt(args, {"--help"}, {"--top", "--samples", "--seed"});
    if (opt.has("--help")) {
        std::cout << kUsage;
        return 0;
    }
    int top = 5;
    TrialSettings settings;
    if (!opt.ok() || opt.positional().size() != 1 || !opt.integer("--top", top, 1) ||
        !opt.integer("--samples", settings.samples, 1) ||
        !opt.unsignedInteger("--seed", settings.seed)) {
        std::cerr << opt.error() << kUsage;
        return 2;
    }
    Diagnostics diagnostics;
    const std::shared_ptr<const Scene> scene = loadSceneFile(opt.positional()[0], diagnostics);
    std::cerr << diagnostics.format();
    if (!scene)
        return 1;
    int rejected = 0;
    const std::vector<BundleCandidate> candidates = suggestBundles(*scene, &rejected);
    std::cout << "scene: " << scene->name << "\n"
              << candidates.size() << " sequences proposed (" << rejected
              << " not admissible, left out), " << scene->bundles.size()
              << " of the scene's own; trials of " << settings.samples
              << " samples per expansion, seed " << settings.seed << "\n";
    const auto trials = rankBundles(scene, candidates, settings, [](int i, int n) {
        std::cerr << "\rtrial " << i << " of " << n << std::flush;
    });
    std::cerr << "\n";
    std::cout << "rank | sequence | levels | full-level minima | first full minimum (s) | "
                 "collision checks | trial (s)\n";
    for (std::size_t i = 0; i < trials.size() && int(i) < top; ++i) {
        const BundleTrial& t = trials[i];
        std::cout << i + 1 << " | " << t.candidate.bundle.name
                  << (t.sceneOwn ? " (scene's own)" : "") << " | "
                  << t.candidate.bundle.levels.size() << " | " << t.fullMinima << " | ";
        if (t.secondsToFull >= 0)
            std::cout << std::fixed << std::setprecision(2) << t.secondsToFull;
        else
            std::cout << "-";
        std::cout << " | " << t.checks << " | " << std::fixed << std::setprecision(2)
                  << t.run.seconds << "\n";
        std::cout.unsetf(std::ios::floatfield);
    }
    std::cout << "\nbest sequences as scene YAML:\n";
    for (std::size_t i = 0; i < trials.size() && int(i) < top; ++i) {
        if (trials[i].sceneOwn)
            continue;
        std::string error;
        std::cout << "  # " << trials[i].candidate.recipe << "\n"
                  << bundleToYaml(trials[i].candidate.bundle, *scene, &error);
    }
    return 0;
}

}  // namespace mex::cli
