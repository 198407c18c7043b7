// `motion-explorer-cli bench [SCENE...] [options]`: the explorer against
// OMPL restarts (baseline A) and against itself on the trivial bundle
// (baseline B), over several seeds, in one run on one machine.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "GitRevision.h"
#include "bench/Benchmark.h"
#include "cli/BenchPlot.h"
#include "cli/Commands.h"
#include "cli/Options.h"
#include "exploration/Exploration.h"
#include "io/JsonExport.h"

namespace fs = std::filesystem;

namespace mex::cli {

namespace {

const char* kUsage =
    "usage: motion-explorer-cli bench [SCENE...] [--bundle NAME] [--seeds K] [--budget S]\n"
    "                                [--json FILE] [--markdown FILE] [--csv DIR] [--plot DIR]\n"
    "       motion-explorer-cli bench --collision SCENE [--configs N]\n"
    "       motion-explorer-cli bench --fidelity [--seeds K] [--json FILE] [--markdown FILE]\n"
    "  runs the explorer (auto-expansion) and the baselines on each scene (default: every\n"
    "  scene in the scenes folder) for K seeds (default 1, so that all scenes take under 15\n"
    "  minutes on 2 cores) and reports medians with min-max. --plot writes one convergence\n"
    "  chart (PNG) per scene for the first seed. --fidelity judges the minima of constructed\n"
    "  problems against their known classes (default 20 seeds).\n";

struct Summary {
    double median = 0, lo = 0, hi = 0;
    int n = 0;  ///< Values that were defined (>= 0).
};

Summary summarize(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return x < 0; }), v.end());
    Summary s;
    s.n = static_cast<int>(v.size());
    if (v.empty())
        return s;
    std::sort(v.begin(), v.end());
    s.lo = v.front();
    s.hi = v.back();
    s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    return s;
}

std::string fmt(const Summary& s, int prec = 2, const char* unit = "") {
    if (s.n == 0)
        return "-";
    std::ostringstream o;
    o << std::fixed << std::setprecision(prec) << s.median << unit;
    if (s.hi > s.lo)
        o << " (" << s.lo << "–" << s.hi << ")";
    return o.str();
}

std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0)
            return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

}  // namespace

std::string scenesDir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    const fs::path installed = exe.parent_path().parent_path() / "share/motion-explorer/scenes";
    if (!ec && fs::is_directory(installed))
        return installed.string();
    return std::string(MEX_SOURCE_DIR) + "/scenes";
}

int bench(const std::vector<std::string>& args) {
    if (std::find(args.begin(), args.end(), "--fidelity") != args.end())
        return benchFidelity(args);
    Options opt(args, {},
                {"--bundle", "--seeds", "--budget", "--json", "--markdown", "--csv", "--plot",
                 "--collision", "--configs"});
    int seeds = 1, configs = 200000;
    double budget = -1;
    if (!opt.ok() || !opt.integer("--seeds", seeds, 1) || !opt.number("--budget", budget, 0.0) ||
        !opt.integer("--configs", configs, 1)) {
        std::cerr << opt.error() << kUsage;
        return 2;
    }
    if (opt.has("--plot") && !canPlot()) {
        std::string why;
        writeBenchPlot("", "", {}, {}, {}, &why);
        std::cerr << "motion-explorer-cli: " << why << "\n";
        return 2;
    }
    const std::string header = "CPU: " + cpuModel() + ", " +
                               std::to_string(std::thread::hardware_concurrency()) +
                               " cores; build " + MEX_BUILD_TYPE + "; revision " + MEX_GIT_REVISION;
    if (opt.has("--collision")) {
        Diagnostics d;
        Exploration opened;
        const bool ok = openScene(opt.value("--collision"), {}, &opened, d);
        std::cerr << d.format();
        if (!ok)
            return 1;
        const Scene& scene = *opened.scene;
        const auto t = measureCollision(scene, configs, 1);
        std::cout << header << "\n"
                  << scene.name << ": " << t.pairs << " shape pairs per configuration, " << t.checks
                  << " configurations\n"
                  << "  our checker: " << std::setprecision(4) << t.checkerPerSecond
                  << " checks/s\n"
                  << "  raw FCL:     " << t.fclPerSecond << " checks/s\n"
                  << "  ratio ours/FCL: " << t.checkerPerSecond / t.fclPerSecond
                  << (t.agree ? "" : "  (ANSWERS DIFFER)") << "\n";
        return t.agree ? 0 : 1;
    }
    std::vector<std::string> files = opt.positional();
    if (files.empty()) {
        for (const auto& e : fs::directory_iterator(scenesDir()))
            if (e.path().extension() == ".yaml" && e.path().stem() != "default")
                files.push_back(e.path().string());
        std::sort(files.begin(), files.end());
    }
    nlohmann::json out;
    out["header"] = header;
    out["seeds"] = seeds;
    std::ostringstream md;
    md << "<!-- " << header << " -->\n"
       << "| scene | bundle | level (dof) | minima found | expected | time to first | time to "
          "expected | samples | "
          "baseline A minima | baseline B minima | A: time to expected | ratio minima (ours/A) |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::cout << header << "\n";
    int failures = 0;
    for (const std::string& file : files) {
        Diagnostics d;
        Exploration opened;
        const bool ok = openScene(file, {}, &opened, d);
        std::cerr << d.format();
        if (!ok) {
            ++failures;
            continue;
        }
        const std::shared_ptr<const Scene> scene = opened.scene;
        const BundleSpec* spec = scene->bundle(opt.value("--bundle"));
        if (!spec)
            spec = scene->bundle("");
        ExplorerParams params = scene->params;
        if (budget >= 0) {
            params.budgetSeconds = budget;
            params.budgetSamples = 0;
        }
        const int topExpected = spec->expected.empty() ? -1 : spec->expected.back();
        std::vector<ExplorerRun> runs;
        std::vector<BaselineRun> as, bs;
        for (int k = 0; k < seeds; ++k) {
            const unsigned seed = params.seed + static_cast<unsigned>(k);
            runs.push_back(runExplorer(scene, *spec, params, seed));
            const double t = runs.back().seconds;
            as.push_back(runRrtRestarts(scene, params, seed, t, topExpected));
            bs.push_back(runSingleLevel(scene, params, seed, t, topExpected));
            std::cout << "  " << scene->name << " seed " << seed << ": " << t
                      << " s, minima per level";
            for (const auto& l : runs.back().levels)
                std::cout << " " << l.minima;
            std::cout << "; baseline A " << as.back().distinctMinima << ", B "
                      << bs.back().distinctMinima << "\n";
        }
        nlohmann::json js;
        js["scene"] = scene->name;
        js["file"] = file;
        js["bundle"] = spec->name;
        const size_t levels = runs.front().levels.size();
        for (size_t l = 0; l < levels; ++l) {
            std::vector<double> minima, first, toExp, samples, checks, cps;
            for (const auto& r : runs) {
                if (l >= r.levels.size())
                    continue;
                const auto& s = r.levels[l];
                minima.push_back(s.minima);
                first.push_back(s.timeToFirst);
                toExp.push_back(s.timeToExpected);
                samples.push_back(s.samples);
                checks.push_back(double(s.collisionChecks));
                cps.push_back(s.seconds > 0 ? s.collisionChecks / s.seconds : 0);
            }
            const auto& s0 = runs.front().levels[l];
            const bool top = l + 1 == levels;
            std::vector<double> aMin, bMin, aExp;
            for (const auto& a : as) {
                aMin.push_back(a.distinctMinima);
                aExp.push_back(a.timeToExpected);
            }
            for (const auto& b : bs)
                bMin.push_back(b.distinctMinima);
            const Summary sm = summarize(minima), sa = summarize(aMin);
            md << "| " << scene->name << " | " << spec->name << " | " << s0.level + 1 << " ("
               << s0.dof << ") | " << fmt(sm, 1) << " | "
               << (s0.expected >= 0 ? std::to_string(s0.expected) : "-") << " | "
               << fmt(summarize(first), 3, " s") << " | " << fmt(summarize(toExp), 3, " s") << " | "
               << fmt(summarize(samples), 0) << " | " << (top ? fmt(sa, 1) : "") << " | "
               << (top ? fmt(summarize(bMin), 1) : "") << " | "
               << (top ? fmt(summarize(aExp), 3, " s") : "") << " | ";
            if (top && sa.median > 0)
                md << std::fixed << std::setprecision(2) << sm.median / sa.median;
            else if (top)
                md << (sm.median > 0 ? "∞" : "-");
            md << " |\n";
            nlohmann::json jl = {{"level", l},
                                 {"dof", s0.dof},
                                 {"expected", s0.expected},
                                 {"minima", minima},
                                 {"time_to_first", first},
                                 {"time_to_expected", toExp},
                                 {"samples", samples},
                                 {"collision_checks", checks},
                                 {"checks_per_second", cps}};
            js["levels"].push_back(jl);
        }
        for (const auto& a : as)
            js["baseline_a"].push_back({{"seed", a.seed},
                                        {"minima", a.distinctMinima},
                                        {"solutions", a.solutions},
                                        {"time_to_expected", a.timeToExpected},
                                        {"seconds", a.seconds}});
        for (const auto& b : bs)
            js["baseline_b"].push_back({{"seed", b.seed},
                                        {"minima", b.distinctMinima},
                                        {"time_to_expected", b.timeToExpected},
                                        {"seconds", b.seconds}});
        for (const auto& r : runs)
            js["explorer_seconds"].push_back(r.seconds);
        out["scenes"].push_back(js);
        if (opt.has("--csv")) {
            std::error_code ec;
            fs::create_directories(opt.value("--csv"), ec);
            std::ofstream csv(fs::path(opt.value("--csv")) /
                              (fs::path(file).stem().string() + ".csv"));
            csv << "seed,level,seconds,minima,best_cost\n";
            for (const auto& r : runs)
                for (const auto& l : r.levels)
                    for (size_t i = 0; i < l.minimaOverTime.size(); ++i)
                        csv << r.seed << "," << l.level + 1 << "," << l.minimaOverTime[i].first
                            << "," << l.minimaOverTime[i].second << "," << l.costOverTime[i].second
                            << "\n";
        }
        if (opt.has("--plot")) {
            std::error_code ec;
            fs::create_directories(opt.value("--plot"), ec);
            const std::string png =
                (fs::path(opt.value("--plot")) / (fs::path(file).stem().string() + ".png"))
                    .string();
            const std::string title = scene->name + " — bundle '" + spec->name + "', seed " +
                                      std::to_string(runs.front().seed);
            std::string error;
            if (!writeBenchPlot(png, title, runs.front(), as.front(), bs.front(), &error)) {
                std::cerr << error << "\n";
                ++failures;
            }
        }
    }
    std::cout << "\n" << md.str();
    std::string error;
    if (opt.has("--json") &&
        !writeFileAtomically(opt.value("--json"), out.dump(1) + "\n", &error)) {
        std::cerr << error << "\n";
        return 1;
    }
    if (opt.has("--markdown") && !writeFileAtomically(opt.value("--markdown"), md.str(), &error)) {
        std::cerr << error << "\n";
        return 1;
    }
    return failures ? 1 : 0;
}

}  // namespace mex::cli
