// `motion-explorer-cli bench --fidelity`: the explorer's minima on problems
// whose classes are known, judged by the winding oracle (core/bench/Fidelity).
#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "GitRevision.h"
#include "bench/Fidelity.h"
#include "cli/Commands.h"
#include "cli/Options.h"

namespace mex::cli {

namespace {
std::string seconds(double s) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(2) << s << " s";
    return o.str();
}
}  // namespace

int benchFidelity(const std::vector<std::string>& args) {
    std::set<std::string> valued = Options::parameterFlags();
    valued.insert({"--seeds", "--watchdog", "--case", "--json", "--markdown"});
    Options opt(args, {"--fidelity"}, valued);
    int seeds = 20;
    int watchdog = 240;
    ExplorerParams probe;  // the parameter options are checked once, here
    if (!opt.ok() || !opt.integer("--seeds", seeds, 1) || !opt.integer("--watchdog", watchdog, 1) ||
        !opt.positional().empty() || !opt.parameters(probe)) {
        std::cerr << opt.error()
                  << "usage: motion-explorer-cli bench --fidelity [--seeds K] [--watchdog S] "
                     "[--case TEXT] [PARAMETER OPTIONS] [--json FILE] [--markdown FILE]\n"
                     "  --case runs only the cases whose name contains TEXT\n"
                     "  parameter options override every case's scene parameters (seed aside)\n";
        return 2;
    }
    // Overrides the scenes' parameters; the seed is the run's.
    auto adjust = [&opt](ExplorerParams& p) {
        const unsigned seed = p.seed;
        opt.parameters(p);
        p.seed = seed;
    };
    nlohmann::json out = {
        {"revision", MEX_GIT_REVISION}, {"seeds", seeds}, {"watchdog_seconds", watchdog}};
    std::ostringstream md;
    md << "| case | classes | full recall (runs) | mean recall | duplicates | cycling | "
          "unknown | beyond truth | max minimality gap | samples (median) | time to full recall "
          "(median) | "
          "hangs |\n"
       << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    std::vector<FidelityCase> cases;
    for (const FidelityCase& c : fidelityCases())
        if (c.name.find(opt.value("--case")) != std::string::npos)
            cases.push_back(c);
    if (cases.empty()) {
        std::cerr << "bench --fidelity: no case's name contains '" << opt.value("--case")
                  << "'; the cases are:\n";
        for (const FidelityCase& c : fidelityCases())
            std::cerr << "  " << c.name << "\n";
        return 2;
    }
    for (const FidelityCase& c : cases) {
        int full = 0, duplicates = 0, cycling = 0, unknown = 0, beyond = 0, hangs = 0;
        double recall = 0.0, gap = 0.0;
        std::vector<double> toRecall;
        std::vector<long> samples;
        nlohmann::json runs = nlohmann::json::array();
        for (int k = 0; k < seeds; ++k) {
            FidelityRun r;
            try {
                r = runFidelity(c, scenesDir(), static_cast<unsigned>(k + 1), watchdog, adjust);
            } catch (const LoadError& e) {
                std::cerr << e.diagnostics().format();
                return 1;
            }
            full += r.found == static_cast<int>(c.truth.size()) ? 1 : 0;
            recall += static_cast<double>(r.found) / c.truth.size();
            duplicates += r.duplicates;
            cycling += r.cycling;
            unknown += r.unknown;
            beyond += r.beyond;
            hangs += r.hung ? 1 : 0;
            samples.push_back(r.samples);
            gap = std::max(gap, r.minimalityGap);
            if (r.timeToRecall >= 0)
                toRecall.push_back(r.timeToRecall);
            runs.push_back({{"seed", r.seed},
                            {"listed", r.listed},
                            {"found", r.found},
                            {"duplicates", r.duplicates},
                            {"cycling", r.cycling},
                            {"unknown", r.unknown},
                            {"beyond_truth", r.beyond},
                            {"classes", r.classes},
                            {"minimality_gap", r.minimalityGap},
                            {"time_to_recall", r.timeToRecall},
                            {"seconds", r.seconds},
                            {"samples", r.samples},
                            {"stop", r.stop},
                            {"hung", r.hung}});
            std::cout << "  " << c.name << " seed " << r.seed << ": " << r.found << "/"
                      << c.truth.size() << " classes, " << r.listed << " listed, " << r.duplicates
                      << " duplicates, " << r.cycling << " cycling, " << r.samples << " samples ("
                      << r.stop << ")" << (r.hung ? ", stopped by the watchdog" : "") << "\n";
        }
        std::sort(toRecall.begin(), toRecall.end());
        const double median = toRecall.empty() ? -1.0 : toRecall[toRecall.size() / 2];
        std::sort(samples.begin(), samples.end());
        const long medianSamples = samples[samples.size() / 2];
        out["cases"].push_back({{"name", c.name},
                                {"scene", c.scene},
                                {"classes", c.truth},
                                {"full_recall_runs", full},
                                {"mean_recall", recall / seeds},
                                {"duplicates", duplicates},
                                {"cycling", cycling},
                                {"unknown", unknown},
                                {"beyond_truth", beyond},
                                {"max_minimality_gap", gap},
                                {"median_time_to_recall", median},
                                {"median_samples", medianSamples},
                                {"hangs", hangs},
                                {"runs", runs}});
        md << "| " << c.name << " | " << c.truth.size() << " | " << full << " / " << seeds << " | "
           << std::fixed << std::setprecision(2) << recall / seeds << " | " << duplicates << " | "
           << cycling << " | " << unknown << " | " << beyond << " | " << std::setprecision(1)
           << 100.0 * gap << " % | " << medianSamples << " | "
           << (median < 0 ? std::string("-") : seconds(median)) << " | " << hangs << " |\n";
    }
    std::cout << md.str();
    if (opt.has("--json"))
        std::ofstream(opt.value("--json")) << out.dump(1) << "\n";
    if (opt.has("--markdown"))
        std::ofstream(opt.value("--markdown")) << md.str();
    return 0;
}

}  // namespace mex::cli
