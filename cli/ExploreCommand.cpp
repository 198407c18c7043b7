// `motion-explorer-cli explore SCENE [options]`
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli/Commands.h"
#include "cli/Options.h"
#include "explorer/Explorer.h"
#include "io/JsonExport.h"
#include "io/Session.h"
#include "scene/SceneLoader.h"

namespace mex::cli {

namespace {

const char* kUsage =
    "usage: motion-explorer-cli explore SCENE [--bundle NAME] [--select I/J/...] [--auto]\n"
    "                                  [--budget SECONDS] [--samples N] [--seed N] [--minima N]\n"
    "                                  [--visibility F] [--bias F] [--perturbation F] "
    "[--resolution F]\n"
    "                                  [--json FILE] [--session FILE] [--quiet]\n"
    "  expands the root (or the node reached by --select, child indices from the root);\n"
    "  --auto expands the cheapest minimum level by level up to the full problem.\n"
    "  --samples N spends N samples on every expansion, in place of the scene's budgets\n"
    "  (its explorer 'samples' and the bundle's per-level 'samples').\n"
    "  --session FILE continues the session in FILE (SCENE may then be left out) and saves\n"
    "  it back after every new minimum; a missing FILE starts a new session.\n";

std::vector<int> parseSelection(const std::string& s, bool& ok) {
    std::vector<int> out;
    std::stringstream ss(s);
    std::string part;
    ok = true;
    while (std::getline(ss, part, '/')) {
        try {
            size_t used = 0;
            out.push_back(std::stoi(part, &used));
            ok = ok && used == part.size() && out.back() >= 0;
        } catch (const std::exception&) {
            ok = false;
        }
    }
    return out;
}

}  // namespace

int explore(const std::vector<std::string>& args) {
    Options opt(args, {"--auto", "--quiet"},
                {"--bundle", "--select", "--budget", "--samples", "--seed", "--minima", "--json",
                 "--session", "--visibility", "--bias", "--perturbation", "--resolution"});
    const std::string sessionFile = opt.value("--session");
    std::optional<Session> session;
    if (!sessionFile.empty() && std::filesystem::exists(sessionFile)) {
        try {
            session = loadSession(sessionFile);
        } catch (const LoadError& e) {
            std::cerr << e.diagnostics().format();
            return 1;
        }
    }
    if (!opt.ok() || opt.positional().size() > 1 || (opt.positional().empty() && !session)) {
        std::cerr << opt.error() << kUsage;
        return 2;
    }
    const std::string scenePath =
        opt.positional().empty() ? session->scenePath : opt.positional()[0];
    Diagnostics diagnostics;
    auto scene = std::make_shared<Scene>();
    try {
        *scene = loadScene(scenePath, diagnostics);
    } catch (const LoadError& e) {
        std::cerr << e.diagnostics().format();
        return 1;
    }
    std::cerr << diagnostics.format();
    if (session && !session->sceneHash.empty() && session->sceneHash != scene->contentHash)
        std::cerr << scenePath << ": warning: the scene file changed since the session "
                  << sessionFile
                  << " was saved; its minima are checked against the scene as it is now\n";
    BundleSpec sessionSpec;
    const BundleSpec* spec = nullptr;
    if (session && !opt.has("--bundle")) {
        // The session's own levels, even when the scene file never had them.
        Diagnostics sd;
        if (!sessionBundle(*session, *scene, sessionFile, &sessionSpec, sd)) {
            std::cerr << sd.format();
            return 1;
        }
        spec = &sessionSpec;
    } else {
        spec = scene->bundle(opt.value("--bundle"));
        if (!spec) {
            std::cerr << scene->path << ": error: no bundle named '" << opt.value("--bundle")
                      << "'\n";
            return 1;
        }
    }
    Diagnostics bd;
    auto bundle = FiberBundle::build(*scene, *spec, bd);
    if (!bundle) {
        std::cerr << bd.format();
        return 1;
    }
    ExplorerParams params = session ? session->params : scene->params;
    if (!opt.number("--budget", params.budgetSeconds, 0.0) ||
        !opt.integer("--samples", params.budgetSamples, 0) ||
        !opt.unsignedInteger("--seed", params.seed) ||
        !opt.integer("--minima", params.minimaPerExpansion, 1) ||
        !opt.number("--visibility", params.visibilityFactor, 1e-6) ||
        !opt.number("--bias", params.biasFactor, 1e-9) ||
        !opt.number("--perturbation", params.perturbationFactor, 1e-12) ||
        !opt.number("--resolution", params.resolution, 1e-6)) {
        std::cerr << opt.error() << kUsage;
        return 2;
    }
    if (opt.has("--budget") && !opt.has("--samples"))
        params.budgetSamples = 0;  // seconds asked for
    if (opt.has("--samples"))
        params.levelSamples = false;  // the budget asked for, on every level
    if (params.budgetSamples == 0 && params.budgetSeconds <= 0.0) {
        std::cerr << "motion-explorer-cli: a headless run needs a budget: --budget SECONDS > 0 or "
                     "--samples N > 0\n";
        return 2;
    }
    Explorer explorer(scene, bundle, params);
    if (session) {
        std::string error;
        int invalid = 0;
        if (!explorer.restoreTree(session->nodes, &error, &invalid)) {
            std::cerr << sessionFile << ": error: " << error << "\n";
            return 1;
        }
        if (invalid > 0)
            std::cerr << sessionFile << ": warning: " << invalid
                      << " minima collide in the current scene (marked invalid)\n";
    }
    auto save = [&] {
        if (sessionFile.empty())
            return true;
        std::string error;
        if (saveSession(sessionOf(explorer, session ? session->selected : -1,
                                  session ? session->camera : std::vector<double>{}),
                        sessionFile, &error))
            return true;
        std::cerr << "motion-explorer-cli: " << error << "\n";
        return false;
    };
    if (!save())
        return 1;
    const bool quiet = opt.has("--quiet");
    auto run = [&](int node) {
        // Saved after every new minimum: a crash loses at most the expansion in flight.
        const auto r = explorer.expand(node, ompl::base::plannerNonTerminatingCondition(), {},
                                       [&](int) { save(); });
        if (!quiet)
            std::cout << "expand node " << node << " (level "
                      << explorer.tree().node(node).level + 2 << "): " << statusName(r.status)
                      << ", " << r.message << ", " << r.samples << " samples, " << r.candidates
                      << " paths optimized, " << r.collisionChecks << " collision checks, "
                      << r.seconds << " s (sampling " << r.samplingSeconds << " s)\n";
        return r;
    };
    int exitCode = 0;
    if (opt.has("--select")) {
        bool ok = false;
        const auto path = parseSelection(opt.value("--select"), ok);
        int node = ok ? 0 : -1;
        // Expand along the selection so the nodes it names exist.
        for (size_t i = 0; ok && i < path.size(); ++i) {
            if (explorer.tree().node(node).children.empty())
                run(node);
            const auto& ch = explorer.tree().node(node).children;
            if (path[i] >= static_cast<int>(ch.size())) {
                ok = false;
                break;
            }
            node = ch[path[i]];
        }
        if (!ok) {
            std::cerr << "motion-explorer-cli: --select " << opt.value("--select")
                      << " names no node of the tree\n";
            return 1;
        }
        const auto r = run(node);
        if (r.status == ExpansionResult::Status::Invalid)
            exitCode = 1;
    } else if (opt.has("--auto")) {
        int node = 0;
        for (;;) {
            const auto r = run(node);
            if (r.status == ExpansionResult::Status::Invalid)
                exitCode = 1;
            const int next = explorer.tree().cheapestChild(node);
            if (next < 0 || explorer.tree().node(next).level + 1 >= explorer.bundle().size())
                break;
            node = next;
        }
    } else {
        if (run(0).status == ExpansionResult::Status::Invalid)
            exitCode = 1;
    }
    std::cout << explorer.tree().format();
    if (!save())
        return 1;
    if (opt.has("--json")) {
        std::string error;
        if (!writeTreeJson(explorer, opt.value("--json"), &error)) {
            std::cerr << "motion-explorer-cli: " << error << "\n";
            return 1;
        }
    }
    return exitCode;
}

}  // namespace mex::cli
