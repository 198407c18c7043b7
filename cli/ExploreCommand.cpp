// `motion-explorer-cli explore SCENE [options]`
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include "cli/Commands.h"
#include "cli/Options.h"
#include "exploration/Exploration.h"
#include "io/JsonExport.h"

namespace mex::cli {

namespace {

std::string usage() {
    return "usage: motion-explorer-cli explore SCENE [--bundle NAME] [--select I/J/...] [--auto]\n"
           "                                  [PARAMETER OPTIONS] [--json FILE] [--session FILE]\n"
           "                                  [--quiet]\n"
           "  expands the root (or the node reached by --select, child indices from the root);\n"
           "  --auto expands the cheapest minimum level by level up to the full problem.\n"
           "  By default an expansion samples until the stopping rule says more stops paying\n"
           "  (--saturation quiet samples; capped by --sample-cap and --budget seconds).\n"
           "  --samples N spends N samples on every expansion, in place of the rule and of the\n"
           "  scene's budgets (its explorer 'samples' and the bundle's per-level 'samples')\n"
           "  unless --level-samples on is given too; --budget alone (without --saturation)\n"
           "  runs by time.\n"
           "  --session FILE continues the session in FILE (SCENE may then be left out) and saves\n"
           "  it back after every new minimum; a missing FILE starts a new session.\n"
           "parameter options (defaults from the scene's 'explorer' section or the session):\n" +
           Options::parameterHelp();
}

}  // namespace

int explore(const std::vector<std::string>& args) {
    std::set<std::string> valued = Options::parameterFlags();
    valued.insert({"--bundle", "--select", "--json", "--session"});
    Options opt(args, {"--auto", "--quiet", "--help"}, valued);
    if (opt.has("--help")) {
        std::cout << usage();
        return 0;
    }
    if (!opt.ok() || opt.positional().size() > 1) {
        std::cerr << opt.error() << usage();
        return 2;
    }
    const std::string sessionFile = opt.value("--session");
    const bool resume = !sessionFile.empty() && std::filesystem::exists(sessionFile);
    if (opt.positional().empty() && !resume) {
        std::cerr << usage();
        return 2;
    }
    // A session continues where it stopped (on SCENE, when given, in place
    // of the scene file it names).
    Exploration exploration;
    Diagnostics diagnostics;
    bool opened = false;
    if (resume) {
        try {
            Session session = loadSession(sessionFile);
            if (!opt.positional().empty())
                session.scenePath = std::filesystem::absolute(opt.positional()[0]).string();
            opened =
                openSession(session, sessionFile, &exploration, diagnostics, opt.value("--bundle"));
        } catch (const LoadError& e) {
            diagnostics = e.diagnostics();
        }
    } else {
        opened = openScene(opt.positional()[0], opt.value("--bundle"), &exploration, diagnostics);
    }
    std::cerr << diagnostics.format();
    if (!opened)
        return 1;
    ExplorerParams params = exploration.params;
    if (!opt.parameters(params)) {
        std::cerr << opt.error() << usage();
        return 2;
    }
    if (opt.has("--budget") && !opt.has("--samples")) {
        params.budgetSamples = 0;  // seconds asked for
        if (!opt.has("--saturation"))
            params.saturation = 0;  // as the budget, not as the stopping rule's cap
    }
    if (opt.has("--samples") && !opt.has("--level-samples"))
        params.levelSamples = false;  // the budget asked for, on every level
    if (params.budgetSamples == 0 && params.budgetSeconds <= 0.0 &&
        (params.saturation == 0 || params.sampleCap == 0)) {
        std::cerr << "motion-explorer-cli: a headless run needs an end: --budget SECONDS > 0, "
                     "--samples N > 0, or --saturation M > 0 with a --sample-cap\n";
        return 2;
    }
    // The levels are built at the resolution the run asks for.
    exploration.params = params;
    std::string error;
    int invalid = 0;
    std::unique_ptr<Explorer> made = exploration.makeExplorer(&error, &invalid);
    if (!made) {
        std::cerr << error << "\n";
        return 1;
    }
    Explorer& explorer = *made;
    if (invalid > 0)
        std::cerr << sessionFile << ": warning: " << invalid
                  << " minima collide in the current scene (marked invalid)\n";
    auto save = [&] {
        if (sessionFile.empty())
            return true;
        std::string error;
        if (saveSession(sessionOf(explorer, exploration.selected, exploration.camera), sessionFile,
                        &error))
            return true;
        std::cerr << "motion-explorer-cli: " << error << "\n";
        return false;
    };
    if (!save())
        return 1;
    const bool quiet = opt.has("--quiet");
    auto report = [&](int node, const ExpansionResult& r) {
        if (!quiet)
            std::cout << "expand node " << node << " (level "
                      << explorer.tree().node(node).level + 2 << "): " << statusName(r.status)
                      << ", " << r.message << ", " << r.samples << " samples (" << stopName(r.stop)
                      << "), " << r.candidates << " paths optimized, " << r.improved.size()
                      << " minima shortened, " << r.collisionChecks << " collision checks, "
                      << r.seconds << " s (sampling " << r.samplingSeconds << " s)\n";
    };
    auto run = [&](int node) {
        // Saved after every new minimum: a crash loses at most the expansion in flight.
        const auto r = explorer.expand(node, params, ompl::base::plannerNonTerminatingCondition(),
                                       {}, [&](int) { save(); });
        if (!r.improved.empty() || !r.joined.empty())
            save();  // shorter minima replaced or joined listed ones after the last new one
        report(node, r);
        return r;
    };
    int exitCode = 0;
    if (opt.has("--select")) {
        std::vector<int> path;
        std::string why = "child indices look like 0/1/2";
        const int node = parseChildPath(opt.value("--select"), &path)
                             ? expandAlong(explorer, path, params, &why,
                                           [&](int id, const ExpansionResult& r) { report(id, r); })
                             : -1;
        if (node < 0) {
            std::cerr << "motion-explorer-cli: --select " << opt.value("--select")
                      << " names no node of the tree: " << why << "\n";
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
