#include "bench/BenchReport.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "bench/BenchSummary.h"
#include "bench/ReferenceTimes.h"

namespace mex {

namespace {

using nlohmann::json;
using namespace bench;

json levelJson(const LevelStats& s) {
    return {{"level", s.level},
            {"dof", s.dof},
            {"expected", s.expected},
            {"minima", s.minima},
            {"classes", s.classes},
            {"own_joined", s.ownJoined},
            {"time_to_first", s.timeToFirst},
            {"time_to_expected", s.timeToExpected},
            {"seconds", s.seconds},
            {"cpu_seconds", s.cpuSeconds},
            {"sampling_seconds", s.samplingSeconds},
            {"sampling_cpu_seconds", s.samplingCpuSeconds},
            {"samples", s.samples},
            {"samples_to_first", s.samplesToFirst},
            {"collision_checks", s.collisionChecks},
            {"status", s.status}};
}

json baselineJson(const BaselineRun& b) {
    return {{"seed", b.seed},
            {"minima", b.distinctMinima},
            {"classes", b.classes},
            {"solutions", b.solutions},
            {"time_to_expected", b.timeToExpected},
            {"time_to_our_classes", b.timeToOurClasses},
            {"seconds", b.seconds}};
}

/// Whether record \p r's explorer reached its full level's expected count in
/// oracle classes, so that baseline A's time to those classes is defined
/// (and recorded: records made before that field have none).
bool hasOurClasses(const json& r) {
    const json& levels = r["explorer"]["levels"];
    if (levels.empty() || !r["baseline_a"].contains("time_to_our_classes"))
        return false;
    const json& top = levels.back();
    return top.value("classes", -1) >= 0 && top.value("time_to_expected", -1.0) >= 0;
}

/// Column of \p key over the records' level \p l (records without it skipped).
std::vector<double> column(const std::vector<const json*>& runs, size_t l, const char* key) {
    std::vector<double> v;
    for (const json* r : runs) {
        const json& levels = (*r)["explorer"]["levels"];
        if (l < levels.size())  // -1 (undefined) where an older record lacks the key
            v.push_back(levels[l].value(key, -1.0));
    }
    return v;
}

}  // namespace

json benchRecord(const std::string& file, const Scene& scene, const BundleSpec& bundle,
                 const ExplorerRun& run, const BaselineRun& a, const BaselineRun& b,
                 const std::string& header) {
    json levels = json::array();
    for (const auto& l : run.levels)
        levels.push_back(levelJson(l));
    return {{"file", file},
            {"scene", scene.name},
            {"bundle", bundle.name},
            {"seed", run.seed},
            {"header", header},
            {"explorer", {{"seconds", run.seconds}, {"hung", run.hung}, {"levels", levels}}},
            {"baseline_a", baselineJson(a)},
            {"baseline_b", baselineJson(b)}};
}

BenchTables benchTables(std::vector<json> records, const std::string& header) {
    // Scene-major by file name (not path: shards may run from other folders), then seed.
    auto stem = [](const json& r) {
        return std::filesystem::path(r["file"].get<std::string>()).stem().string();
    };
    std::stable_sort(records.begin(), records.end(), [&](const json& x, const json& y) {
        return std::make_tuple(stem(x), x["bundle"].get<std::string>(), x["seed"].get<unsigned>()) <
               std::make_tuple(stem(y), y["bundle"].get<std::string>(), y["seed"].get<unsigned>());
    });
    std::vector<std::vector<const json*>> groups;
    for (const json& r : records) {
        if (groups.empty() || stem(*groups.back().front()) != stem(r) ||
            (*groups.back().front())["bundle"] != r["bundle"])
            groups.emplace_back();
        groups.back().push_back(&r);
    }
    BenchTables t;
    std::set<unsigned> seeds;
    std::ostringstream md;
    md << "<!-- " << header << " -->\n"
       << "| scene | bundle | level (dof) | minima found | expected | time to first | time to "
          "expected | samples | samples to first | CPU/wall | sampling CPU/wall | oracle classes | "
          "joined by own test | "
          "baseline A minima | "
          "A: oracle classes "
          "| "
          "baseline B minima | A: time to expected | A: time to our classes | ratio minima "
          "(ours/A) | paper: time | first: paper/ours |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    t.summary["header"] = header;
    t.summary["scenes"] = json::array();
    for (const auto& runs : groups) {
        const json& first = *runs.front();
        json js = {{"scene", first["scene"]}, {"file", first["file"]}, {"bundle", first["bundle"]}};
        std::vector<double> aMin, aClasses, aExp, aOurs, bMin, bExp, total;
        int hangs = 0;  // runs the watchdog stopped
        for (const json* r : runs) {
            seeds.insert((*r)["seed"].get<unsigned>());
            js["seeds"].push_back((*r)["seed"]);
            js["baseline_a"].push_back((*r)["baseline_a"]);
            js["baseline_b"].push_back((*r)["baseline_b"]);
            aMin.push_back((*r)["baseline_a"]["minima"].get<double>());
            aClasses.push_back((*r)["baseline_a"].value("classes", -1.0));
            aExp.push_back((*r)["baseline_a"]["time_to_expected"].get<double>());
            // Absent from records made before the field existed.
            aOurs.push_back((*r)["baseline_a"].value("time_to_our_classes", -1.0));
            bMin.push_back((*r)["baseline_b"]["minima"].get<double>());
            bExp.push_back((*r)["baseline_b"]["time_to_expected"].get<double>());
            total.push_back((*r)["explorer"]["seconds"].get<double>());
            hangs += (*r)["explorer"].value("hung", false) ? 1 : 0;
        }
        js["explorer_seconds"] = total;
        js["hangs"] = hangs;
        const size_t levels = first["explorer"]["levels"].size();
        for (size_t l = 0; l < levels; ++l) {
            const json& l0 = first["explorer"]["levels"][l];
            const bool top = l + 1 == levels;
            const auto minima = column(runs, l, "minima");
            const auto seconds = column(runs, l, "seconds");
            const auto cpu = column(runs, l, "cpu_seconds");
            std::vector<double> cpuPerWall;
            for (size_t k = 0; k < seconds.size(); ++k)
                cpuPerWall.push_back(seconds[k] > 0 ? cpu[k] / seconds[k] : -1.0);
            // The same while sampling alone (issue #15's goal: >= 1.7 there).
            const auto sampling = column(runs, l, "sampling_seconds");
            const auto samplingCpu = column(runs, l, "sampling_cpu_seconds");
            std::vector<double> samplingLoad;
            for (size_t k = 0; k < sampling.size(); ++k)
                samplingLoad.push_back(sampling[k] > 0 ? samplingCpu[k] / sampling[k] : -1.0);
            std::vector<double> cps;
            const auto checks = column(runs, l, "collision_checks");
            for (size_t k = 0; k < seconds.size(); ++k)
                cps.push_back(seconds[k] > 0 ? checks[k] / seconds[k] : 0.0);
            const Summary sm = summarize(minima), sa = summarize(aMin);
            const Summary first_ = summarize(column(runs, l, "time_to_first"));
            const Summary toExp = summarize(column(runs, l, "time_to_expected"));
            const Summary samples = summarize(column(runs, l, "samples"));
            const Summary samplesFirst = summarize(column(runs, l, "samples_to_first"));
            const Summary load = summarize(cpuPerWall);
            const Summary loadSampling = summarize(samplingLoad);
            std::vector<double> classes;
            for (const json* r : runs) {
                const json& ls = (*r)["explorer"]["levels"];
                if (l < ls.size())
                    classes.push_back(ls[l].value("classes", -1.0));
            }
            const Summary sc = summarize(classes), sac = summarize(aClasses);
            // Absent from records made before the field existed.
            std::vector<double> joined;
            for (const json* r : runs) {
                const json& ls = (*r)["explorer"]["levels"];
                if (l < ls.size() && ls[l].contains("own_joined"))
                    joined.push_back(ls[l]["own_joined"].get<double>());
            }
            const Summary sj = summarize(joined);
            // Ours over A: minima found on the full level, and A's time to
            // the expected count over ours (> 1: we are sooner).
            json ratioMinima = nullptr, ratioTime = nullptr;
            const Summary sExp = summarize(aExp);
            // A's times to our classes over the runs whose full level
            // reached its classes (where A's time is defined), and ours.
            std::vector<double> aToOurs, oursToThem;
            for (size_t k = 0; k < runs.size(); ++k)
                if (hasOurClasses(*runs[k])) {
                    aToOurs.push_back(aOurs[k]);
                    oursToThem.push_back(
                        (*runs[k])["explorer"]["levels"].back()["time_to_expected"].get<double>());
                }
            if (top && sa.median > 0)
                ratioMinima = sm.median / sa.median;
            if (top && sExp.n > 0 && toExp.n > 0 && toExp.median > 0)
                ratioTime = sExp.median / toExp.median;
            md << "| " << first["scene"].get<std::string>() << " | "
               << first["bundle"].get<std::string>() << " | " << l0["level"].get<int>() + 1 << " ("
               << l0["dof"].get<int>() << ") | " << fmt(sm, 1) << " | "
               << (l0["expected"].get<int>() >= 0 ? std::to_string(l0["expected"].get<int>()) : "-")
               << " | " << fmt(first_, 3, " s") << " | " << fmt(toExp, 3, " s") << " | "
               << fmt(samples, 0) << " | " << fmt(samplesFirst, 0) << " | " << fmt(load, 2) << " | "
               << fmt(loadSampling, 2) << " | " << (sc.n ? fmt(sc, 1) : "") << " | "
               << joinedText(joined) << " | " << (top ? fmt(sa, 1) : "") << " | "
               << (top && sac.n ? fmt(sac, 1) : "") << " | " << (top ? fmt(summarize(bMin), 1) : "")
               << " | " << (top ? fmt(sExp, 3, " s") : "") << " | "
               << (top ? reachedText(aToOurs) : "") << " | ";
            if (!ratioMinima.is_null())
                md << std::fixed << std::setprecision(2) << ratioMinima.get<double>();
            else if (top)
                md << (sm.median > 0 ? "∞" : "-");
            // The paper's time for the level over ours to its first minimum
            // (> 1: we are sooner), and the same for the paper's code here.
            const ReferenceTime ref =
                referenceTime(stem(first), first["bundle"].get<std::string>(), static_cast<int>(l));
            auto over = [&](double theirs) -> json {
                if (theirs < 0 || first_.n == 0 || first_.median <= 0)
                    return nullptr;
                return theirs / first_.median;
            };
            const json ratioPaper = over(ref.paper), ratioPeer = over(ref.peer);
            md << " | " << secondsText(ref.paper) << " | " << timesText(ratioPaper) << " |\n";
            json jl = {{"level", l},
                       {"dof", l0["dof"]},
                       {"expected", l0["expected"]},
                       {"minima", minima},
                       {"classes", classes},
                       {"own_joined", joined},
                       {"time_to_first", column(runs, l, "time_to_first")},
                       {"time_to_expected", column(runs, l, "time_to_expected")},
                       {"samples", column(runs, l, "samples")},
                       {"samples_to_first", column(runs, l, "samples_to_first")},
                       {"collision_checks", checks},
                       {"checks_per_second", cps},
                       {"cpu_per_wall", cpuPerWall},
                       {"sampling_cpu_per_wall", samplingLoad},
                       {"median",
                        {{"minima", toJson(sm)},
                         {"classes", toJson(sc)},
                         {"own_joined", toJson(sj)},
                         {"time_to_first", toJson(first_)},
                         {"time_to_expected", toJson(toExp)},
                         {"samples", toJson(samples)},
                         {"samples_to_first", toJson(samplesFirst)},
                         {"cpu_per_wall", toJson(load)},
                         {"sampling_cpu_per_wall", toJson(loadSampling)}}},
                       {"paper_seconds", ref.paper < 0 ? json(nullptr) : json(ref.paper)},
                       {"ratio_first_paper_to_ours", ratioPaper},
                       {"peer_seconds", ref.peer < 0 ? json(nullptr) : json(ref.peer)},
                       {"peer_at_least", ref.peerAtLeast},
                       {"ratio_first_peer_to_ours", ratioPeer}};
            if (top) {
                jl["baseline_a_minima"] = toJson(sa);
                jl["baseline_a_classes"] = toJson(sac);
                jl["baseline_b_minima"] = toJson(summarize(bMin));
                jl["baseline_a_time_to_expected"] = toJson(sExp);
                jl["baseline_a_time_to_our_classes"] = aOurs;
                // A's median time to our classes (runs that never reached
                // them last) over ours to them: > 1, we are sooner; null
                // where A's median run never reached them.
                const double aMedian = medianNeverLast(aToOurs);
                const double oursMedian = medianNeverLast(oursToThem);
                jl["ratio_time_to_our_classes_a_to_ours"] = std::isfinite(aMedian) && oursMedian > 0
                                                                ? json(aMedian / oursMedian)
                                                                : json(nullptr);
                jl["baseline_a_reached_our_classes"] =
                    std::count_if(aToOurs.begin(), aToOurs.end(), [](double t) { return t >= 0; });
                jl["runs_with_our_classes"] = aToOurs.size();
                jl["ratio_minima_ours_to_a"] = ratioMinima;
                jl["ratio_time_to_expected_a_to_ours"] = ratioTime;
            }
            js["levels"].push_back(jl);
        }
        t.summary["scenes"].push_back(js);
    }
    t.summary["seeds"] = static_cast<int>(seeds.size());
    int hangs = 0;
    for (const json& r : records)
        hangs += r["explorer"].value("hung", false) ? 1 : 0;
    t.summary["hangs"] = hangs;
    md << "\nRuns the watchdog stopped (hangs): " << hangs << " of " << records.size() << ".\n";
    t.markdown = md.str();
    return t;
}

std::string peerTable(const json& summary, double goal) {
    std::ostringstream md;
    md << "<!-- " << summary.value("header", std::string()) << " -->\n"
       << "| scene | bundle | level (dof) | ours: time to first | paper | paper/ours | peer | "
          "peer/ours | both ≥ "
       << goal << "× |\n"
       << "|---|---|---|---|---|---|---|---|---|\n";
    int met = 0, rows = 0;
    for (const json& s : summary["scenes"])
        for (const json& l : s["levels"]) {
            const json& first = l["median"]["time_to_first"];
            const double ours = first.is_null() ? -1.0 : first["median"].get<double>();
            const double paper = l.value("paper_seconds", json()).is_number()
                                     ? l["paper_seconds"].get<double>()
                                     : -1.0;
            const double peer = l.value("peer_seconds", json()).is_number()
                                    ? l["peer_seconds"].get<double>()
                                    : -1.0;
            const bool atLeast = l.value("peer_at_least", false);
            const json rPaper = l.value("ratio_first_paper_to_ours", json());
            const json rPeer = l.value("ratio_first_peer_to_ours", json());
            // A level meets the goal when every reference it has is beaten by
            // it; one without a first minimum meets none.
            const bool any = paper >= 0 || peer >= 0;
            const bool ok = any && ours > 0 && (paper < 0 || rPaper.get<double>() >= goal) &&
                            (peer < 0 || rPeer.get<double>() >= goal);
            rows += any ? 1 : 0;
            met += ok ? 1 : 0;
            md << "| " << s["scene"].get<std::string>() << " | " << s["bundle"].get<std::string>()
               << " | " << l["level"].get<int>() + 1 << " (" << l["dof"].get<int>() << ") | "
               << (ours < 0 ? std::string("none") : secondsText(ours)) << " | "
               << secondsText(paper) << " | " << timesText(rPaper) << " | " << (atLeast ? "> " : "")
               << secondsText(peer) << " | " << (atLeast ? "> " : "") << timesText(rPeer) << " | "
               << (any ? (ok ? "yes" : "no") : "–") << " |\n";
        }
    md << "\n"
       << met << " of " << rows << " levels with a reference reach their first minimum at least "
       << goal << "× sooner than every reference (" << referenceTimesSource() << ").\n";
    return md.str();
}

bool inShard(size_t index, int shard, int shards) {
    return shards <= 1 || static_cast<int>(index % static_cast<size_t>(shards)) == shard - 1;
}

bool parseShard(const std::string& text, int* shard, int* shards) {
    const size_t slash = text.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 >= text.size())
        return false;
    try {
        size_t used = 0;
        const int i = std::stoi(text.substr(0, slash), &used);
        if (used != slash)
            return false;
        const int n = std::stoi(text.substr(slash + 1), &used);
        if (used != text.size() - slash - 1 || n < 1 || i < 1 || i > n)
            return false;
        *shard = i;
        *shards = n;
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace mex
