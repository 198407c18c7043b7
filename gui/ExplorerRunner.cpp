#include "ExplorerRunner.h"

#include "io/JsonExport.h"

namespace mex {

namespace {
/// Seconds between two progress signals.
constexpr std::chrono::milliseconds kProgressInterval(50);
}  // namespace

ExplorerRunner::ExplorerRunner(std::shared_ptr<std::atomic<bool>> cancel)
    : cancel_(std::move(cancel)) {}

ExplorerRunner::~ExplorerRunner() = default;

void ExplorerRunner::reset(int generation, std::shared_ptr<const Scene> scene,
                           std::shared_ptr<const FiberBundle> bundle,
                           const ExplorerParams& params) {
    generation_ = generation;
    explorer_.reset();
    if (scene && bundle)
        explorer_ = std::make_unique<Explorer>(std::move(scene), std::move(bundle), params);
}

void ExplorerRunner::expand(int id, const ExplorerParams& params) {
    const int generation = generation_;
    emit started(generation, id);
    ExpansionResult result;
    if (!explorer_) {
        result.status = ExpansionResult::Status::Invalid;
        result.message = "no scene is open";
        emit finished(generation, id, result);
        return;
    }
    const std::shared_ptr<std::atomic<bool>> cancel = cancel_;
    const ompl::base::PlannerTerminationCondition ptc([cancel] { return cancel->load(); });
    auto last = std::chrono::steady_clock::now() - kProgressInterval;
    ExplorerProgress latest;
    bool any = false;
    auto onProgress = [&](const ExplorerProgress& p) {
        latest = p;
        if (!any)  // the expansion has begun: the node counts it now
            emit nodeUpdated(generation, recordOf(*explorer_, id));
        any = true;
        const auto now = std::chrono::steady_clock::now();
        if (now - last < kProgressInterval)
            return;
        last = now;
        emit progress(generation, p);
    };
    auto onMinimum = [&](int added) { emit minimumFound(generation, recordOf(*explorer_, added)); };
    try {
        result = explorer_->expand(id, params, ptc, onProgress, onMinimum);
    } catch (const std::exception& e) {
        result.status = ExpansionResult::Status::Invalid;
        result.message = std::string("the explorer failed: ") + e.what();
    }
    if (any)
        emit progress(generation, latest);

    // The node as the explorer left it (its expansion count, if it ran), and
    // the minima that a shorter one of their class replaced.
    if (id >= 0 && id < explorer_->tree().size())
        emit nodeUpdated(generation, recordOf(*explorer_, id));
    for (int improved : result.improved)
        emit nodeUpdated(generation, recordOf(*explorer_, improved));
    RoadmapSnapshot snapshot;
    if (roadmapOf(*explorer_, id, &snapshot))
        emit roadmapGrown(generation, snapshot);
    emit finished(generation, id, result);
}

void ExplorerRunner::json(std::string* out) {
    *out = explorer_ ? treeToJson(*explorer_) : std::string();
}

bool ExplorerRunner::session(Session* out) const {
    if (!explorer_)
        return false;
    *out = sessionOf(*explorer_);
    return true;
}

bool ExplorerRunner::restore(int generation, std::shared_ptr<const Scene> scene,
                             std::shared_ptr<const FiberBundle> bundle,
                             const ExplorerParams& params, std::vector<MinimumNode> nodes,
                             std::vector<MinimumRecord>* records, int* invalid,
                             std::string* error) {
    std::unique_ptr<Explorer> explorer;
    int bad = 0;
    try {
        explorer = std::make_unique<Explorer>(std::move(scene), std::move(bundle), params);
        if (!explorer->restoreTree(std::move(nodes), error, &bad))
            return false;
    } catch (const std::exception& e) {
        *error = std::string("the explorer failed: ") + e.what();
        return false;
    }
    explorer_ = std::move(explorer);
    generation_ = generation;
    records->clear();
    for (int id = 0; id < explorer_->tree().size(); ++id)
        records->push_back(recordOf(*explorer_, id));
    *invalid = bad;
    return true;
}

}  // namespace mex
