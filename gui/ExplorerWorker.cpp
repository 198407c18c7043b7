#include "ExplorerWorker.h"

#include "ExplorerRunner.h"
#include "spaces/ThreadScratch.h"

namespace mex {

ExplorerWorker::ExplorerWorker(QObject* parent)
    : QObject(parent),
      thread_(new QThread(this)),
      cancel_(std::make_shared<std::atomic<bool>>(false)) {
    qRegisterMetaType<mex::ExplorerProgress>();
    qRegisterMetaType<mex::ExpansionResult>();
    qRegisterMetaType<mex::MinimumRecord>();
    qRegisterMetaType<mex::RoadmapSnapshot>();
    thread_->setObjectName(QStringLiteral("explorer"));
    runner_ = new ExplorerRunner(cancel_);
    runner_->moveToThread(thread_);
    connect(runner_, &ExplorerRunner::started, this, &ExplorerWorker::onStarted);
    connect(runner_, &ExplorerRunner::progress, this, &ExplorerWorker::onProgress);
    connect(runner_, &ExplorerRunner::minimumFound, this, &ExplorerWorker::onMinimum);
    connect(runner_, &ExplorerRunner::nodeUpdated, this, &ExplorerWorker::onNodeUpdated);
    connect(runner_, &ExplorerRunner::roadmapGrown, this, &ExplorerWorker::onRoadmap);
    connect(runner_, &ExplorerRunner::finished, this, &ExplorerWorker::onFinished);
    // Run in the ending thread, before wait() returns (see ThreadScratch.h).
    connect(
        thread_, &QThread::finished, thread_, [] { releaseThreadScratch(); }, Qt::DirectConnection);
    thread_->start();
}

ExplorerWorker::~ExplorerWorker() {
    cancel_->store(true);
    thread_->quit();
    thread_->wait();
    // The thread has ended: nothing runs on the runner any more.
    delete runner_;
}

void ExplorerWorker::setExplorer(std::shared_ptr<const Scene> scene,
                                 std::shared_ptr<const FiberBundle> bundle,
                                 const ExplorerParams& params) {
    if (busy_)
        cancel_->store(true);
    scene_ = scene;
    bundle_ = bundle;
    const int generation = ++generation_;
    QMetaObject::invokeMethod(
        runner_,
        [runner = runner_, generation, scene, bundle, params] {
            runner->reset(generation, scene, bundle, params);
        },
        Qt::QueuedConnection);
}

bool ExplorerWorker::expand(int id, const ExplorerParams& params) {
    if (!hasExplorer()) {
        emit refused(tr("Open a scene first."));
        return false;
    }
    if (busy_) {
        emit refused(tr("An expansion is already running; wait for it or cancel it (Esc)."));
        return false;
    }
    busy_ = true;
    cancel_->store(false);
    QMetaObject::invokeMethod(
        runner_, [runner = runner_, id, params] { runner->expand(id, params); },
        Qt::QueuedConnection);
    return true;
}

void ExplorerWorker::cancel() {
    if (busy_)
        cancel_->store(true);
}

std::string ExplorerWorker::treeJson(QString* error) {
    if (busy_) {
        if (error)
            *error = tr("an expansion is running");
        return {};
    }
    std::string out;
    QMetaObject::invokeMethod(
        runner_, [runner = runner_, &out] { runner->json(&out); }, Qt::BlockingQueuedConnection);
    if (out.empty() && error)
        *error = tr("there is no tree");
    return out;
}

bool ExplorerWorker::session(Session* out, QString* error) {
    if (busy_ || !hasExplorer()) {
        if (error)
            *error = busy_ ? tr("an expansion is running") : tr("no scene is open");
        return false;
    }
    bool ok = false;
    QMetaObject::invokeMethod(
        runner_, [runner = runner_, out, &ok] { ok = runner->session(out); },
        Qt::BlockingQueuedConnection);
    if (!ok && error)
        *error = tr("there is no tree");
    return ok;
}

bool ExplorerWorker::restore(std::shared_ptr<const Scene> scene,
                             std::shared_ptr<const FiberBundle> bundle,
                             const ExplorerParams& params, std::vector<MinimumNode> nodes,
                             std::vector<MinimumRecord>* records, int* invalid, QString* error) {
    if (busy_) {
        if (error)
            *error = tr("an expansion is running; cancel it first");
        return false;
    }
    const int generation = generation_ + 1;
    bool ok = false;
    std::string why;
    // Idle, so the runner only has resets and parameters queued before this;
    // the blocking call runs after them.
    QMetaObject::invokeMethod(
        runner_,
        [&] {
            ok = runner_->restore(generation, scene, bundle, params, std::move(nodes), records,
                                  invalid, &why);
        },
        Qt::BlockingQueuedConnection);
    if (!ok) {
        if (error)
            *error = QString::fromStdString(why);
        return false;
    }
    generation_ = generation;
    scene_ = std::move(scene);
    bundle_ = std::move(bundle);
    return true;
}

void ExplorerWorker::onStarted(int generation, int id) {
    if (generation == generation_)
        emit started(id);
}

void ExplorerWorker::onProgress(int generation, const ExplorerProgress& progress) {
    if (generation == generation_)
        emit this->progress(progress);
}

void ExplorerWorker::onMinimum(int generation, const MinimumRecord& record) {
    if (generation == generation_)
        emit minimumFound(record);
}

void ExplorerWorker::onNodeUpdated(int generation, const MinimumRecord& record) {
    if (generation == generation_)
        emit nodeUpdated(record);
}

void ExplorerWorker::onRoadmap(int generation, const RoadmapSnapshot& roadmap) {
    if (generation == generation_)
        emit roadmapGrown(roadmap);
}

void ExplorerWorker::onFinished(int generation, int id, const ExpansionResult& result) {
    // One expansion runs at a time, so this is the one that made us busy,
    // whichever explorer it belonged to.
    busy_ = false;
    if (generation == generation_)
        emit finished(id, result);
}

}  // namespace mex
