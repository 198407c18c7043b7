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
#include "bench/BenchReport.h"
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
    "                                [--shard I/N] [--watchdog S]\n"
    "       motion-explorer-cli bench --merge FILE... [--json FILE] [--markdown FILE]\n"
    "       motion-explorer-cli bench --peer-table FILE... [--json FILE] [--markdown FILE]\n"
    "       motion-explorer-cli bench --collision SCENE [--configs N]\n"
    "       motion-explorer-cli bench --fidelity [--seeds K] [--watchdog S] [--case TEXT]\n"
    "                                [--json FILE] [--markdown FILE]\n"
    "  runs the explorer (auto-expansion) and the baselines on each scene (default: every\n"
    "  scene in the scenes folder) for K seeds (default 1, so that all scenes take under 15\n"
    "  minutes on 2 cores) and reports medians with min-max. --plot writes one convergence\n"
    "  chart (PNG) per scene for the first seed. --fidelity judges the minima of constructed\n"
    "  problems against their known classes (default 20 seeds).\n"
    "  --shard I/N runs only the I-th of N slices of the (scene, seed) runs and writes\n"
    "  their records with --json; --merge makes the tables from such files (or from\n"
    "  whole runs' --json), the same tables as one run over all of them. --peer-table\n"
    "  prints, from such files, each level's time to its first minimum against the paper's\n"
    "  table and the paper's code on this machine, with the ratios and the 10x goal.\n"
    "  --watchdog S stops an exploration that has run S seconds in all (default 600) and\n"
    "  counts it as a hang, in the tables and the JSON ('hung', 'hangs').\n";

std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0)
            return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

/// Prints \p t's table and writes it to the files given (empty: none).
bool writeTables(const BenchTables& t, const std::string& json, const std::string& markdown) {
    std::cout << "\n" << t.markdown;
    std::string error;
    if (!json.empty() && !writeFileAtomically(json, t.summary.dump(1) + "\n", &error)) {
        std::cerr << error << "\n";
        return false;
    }
    if (!markdown.empty() && !writeFileAtomically(markdown, t.markdown, &error)) {
        std::cerr << error << "\n";
        return false;
    }
    return true;
}

/// Reads the records of bench JSON files \p files; false, with a message
/// naming the file, if one is not such a file.
bool readRecords(const std::vector<std::string>& files, std::vector<nlohmann::json>* records,
                 std::string* header) {
    std::vector<std::string> headers;
    for (const std::string& file : files) {
        std::ifstream in(file);
        nlohmann::json doc;
        try {
            if (!in)
                throw std::runtime_error("cannot be read");
            doc = nlohmann::json::parse(in);
            if (!doc.contains("records") || !doc["records"].is_array())
                throw std::runtime_error("has no 'records' (not written by bench --json)");
            for (const auto& r : doc["records"]) {
                for (const char* key : {"file", "bundle", "seed", "explorer", "baseline_a"})
                    if (!r.contains(key))
                        throw std::runtime_error(std::string("a record lacks '") + key + "'");
                records->push_back(r);
                const std::string h = r.value("header", std::string());
                if (std::find(headers.begin(), headers.end(), h) == headers.end())
                    headers.push_back(h);
            }
        } catch (const std::exception& e) {
            std::cerr << "motion-explorer-cli: " << file << ": " << e.what() << "\n";
            return false;
        }
    }
    header->clear();
    for (const std::string& h : headers)
        *header += (header->empty() ? "" : "; ") + h;
    return true;
}

/// `bench --merge FILE...`: the tables of the records in bench JSON files;
/// with --peer-table, the side-by-side against the paper and its code.
int mergeBench(const std::vector<std::string>& args) {
    const bool peer = std::find(args.begin(), args.end(), "--peer-table") != args.end();
    Options opt(args, {"--merge", "--peer-table"}, {"--json", "--markdown"});
    if (!opt.ok() || opt.positional().empty()) {
        std::cerr << (opt.ok()
                          ? std::string("motion-explorer-cli: ") +
                                (peer ? "--peer-table" : "--merge") + " needs bench JSON files\n"
                          : opt.error())
                  << kUsage;
        return 2;
    }
    std::vector<nlohmann::json> records;
    std::string header;
    if (!readRecords(opt.positional(), &records, &header))
        return 1;
    std::cout << records.size() << " runs from " << opt.positional().size() << " files\n";
    BenchTables tables = benchTables(records, header);
    if (peer) {
        tables.markdown = peerTable(tables.summary);
        tables.summary = {{"header", header}, {"scenes", tables.summary["scenes"]}};
        return writeTables(tables, opt.value("--json"), opt.value("--markdown")) ? 0 : 1;
    }
    tables.summary["records"] = records;
    return writeTables(tables, opt.value("--json"), opt.value("--markdown")) ? 0 : 1;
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
    if (std::find(args.begin(), args.end(), "--merge") != args.end() ||
        std::find(args.begin(), args.end(), "--peer-table") != args.end())
        return mergeBench(args);
    Options opt(args, {},
                {"--bundle", "--seeds", "--budget", "--json", "--markdown", "--csv", "--plot",
                 "--collision", "--configs", "--shard", "--watchdog"});
    int seeds = 1, configs = 200000, shard = 1, shards = 1;
    double budget = -1, watchdog = 600;
    if (!opt.ok() || !opt.integer("--seeds", seeds, 1) || !opt.number("--budget", budget, 0.0) ||
        !opt.integer("--configs", configs, 1) || !opt.number("--watchdog", watchdog, 1e-6)) {
        std::cerr << opt.error() << kUsage;
        return 2;
    }
    if (opt.has("--shard") && !parseShard(opt.value("--shard"), &shard, &shards)) {
        std::cerr << "motion-explorer-cli: --shard needs I/N with 1 <= I <= N, not '"
                  << opt.value("--shard") << "'\n"
                  << kUsage;
        return 2;
    }
    if (opt.has("--shard") && !opt.has("--json")) {
        std::cerr << "motion-explorer-cli: --shard writes its records with --json FILE\n";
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
    std::vector<nlohmann::json> records;
    std::cout << header << "\n";
    int failures = 0;
    for (size_t fileIndex = 0; fileIndex < files.size(); ++fileIndex) {
        const std::string& file = files[fileIndex];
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
            if (!inShard(fileIndex * static_cast<size_t>(seeds) + static_cast<size_t>(k), shard,
                         shards))
                continue;
            const unsigned seed = params.seed + static_cast<unsigned>(k);
            runs.push_back(runExplorer(scene, *spec, params, seed, watchdog));
            const double t = runs.back().seconds;
            as.push_back(runRrtRestarts(scene, params, seed, t, topExpected));
            bs.push_back(runSingleLevel(scene, params, seed, t, topExpected));
            const std::vector<std::string>& ours = runs.back().levels.back().expectedClasses;
            as.back().timeToOurClasses = timeToClasses(as.back(), ours);
            bs.back().timeToOurClasses = timeToClasses(bs.back(), ours);
            std::cout << "  " << scene->name << " seed " << seed << ": " << t
                      << " s, minima per level";
            for (const auto& l : runs.back().levels)
                std::cout << " " << l.minima;
            std::cout << "; baseline A " << as.back().distinctMinima << ", B "
                      << bs.back().distinctMinima
                      << (runs.back().hung ? "; STOPPED BY THE WATCHDOG (a hang)" : "") << "\n";
            records.push_back(
                benchRecord(file, *scene, *spec, runs.back(), as.back(), bs.back(), header));
        }
        if (runs.empty())
            continue;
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
    BenchTables tables = benchTables(records, header);
    if (opt.has("--shard"))
        tables.summary["shard"] = opt.value("--shard");
    tables.summary["watchdog_seconds"] = watchdog;
    tables.summary["records"] = records;
    return writeTables(tables, opt.value("--json"), opt.value("--markdown")) && !failures ? 0 : 1;
}

}  // namespace mex::cli
