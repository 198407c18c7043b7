#pragma once
/// \file ExplorerWorker.h
/// The explorer on its own thread. The GUI asks for expansions by queued
/// calls; progress, new minima, roadmaps and results come back by queued
/// signals; a cancel flag stops a running expansion within milliseconds.
/// All threading of the application lives here.

#include <QObject>
#include <QString>
#include <QThread>

#include <atomic>
#include <memory>
#include <string>

#include "ExplorationOverlay.h"
#include "MinimaTreeModel.h"
#include "explorer/Explorer.h"
#include "io/Session.h"

namespace mex {

class ExplorerRunner;

/// Owns a QThread and, on it, one mex::Explorer. Lives on the GUI thread;
/// every public member is to be called from there.
class ExplorerWorker : public QObject {
    Q_OBJECT
  public:
    /// Starts the thread (no explorer yet).
    explicit ExplorerWorker(QObject* parent = nullptr);
    /// Cancels a running expansion and joins the thread.
    ~ExplorerWorker() override;

    /// Replaces the explorer by a new one (an empty tree) over \p bundle of
    /// \p scene. A running expansion is cancelled first; what it still
    /// reports is dropped.
    void setExplorer(std::shared_ptr<const Scene> scene, std::shared_ptr<const FiberBundle> bundle,
                     const ExplorerParams& params);
    /// Asks to expand node \p id with \p params (the request carries the
    /// parameters it runs with). Refused (false, and refused() says why)
    /// while an expansion runs or when there is no explorer.
    bool expand(int id, const ExplorerParams& params);
    /// Stops the running expansion (no-op when idle).
    void cancel();
    /// Whether an expansion runs.
    bool isBusy() const { return busy_; }
    /// Whether an explorer is set.
    bool hasExplorer() const { return static_cast<bool>(bundle_); }
    /// The bundle explored (null if none).
    const std::shared_ptr<const FiberBundle>& bundle() const { return bundle_; }
    /// The scene explored (null if none).
    const std::shared_ptr<const Scene>& scene() const { return scene_; }
    /// JSON of the current tree (mex::treeToJson); empty with \p error set
    /// while an expansion runs. Waits for the worker thread.
    std::string treeJson(QString* error = nullptr);
    /// The session of the explorer (tree, bundle, parameters; scene path and
    /// hash as read now) into \p out. Waits for the worker thread; false with
    /// \p error while an expansion runs or without an explorer.
    bool session(Session* out, QString* error = nullptr);
    /// Replaces the explorer by one over \p bundle of \p scene with the tree
    /// \p nodes (a saved session; Explorer::restoreTree re-validates its
    /// minima). On success \p records holds every node, root first, and
    /// \p invalid the minima that collide in \p scene. Refused while an
    /// expansion runs; on failure the old explorer stays and \p error says
    /// why. Waits for the worker thread.
    bool restore(std::shared_ptr<const Scene> scene, std::shared_ptr<const FiberBundle> bundle,
                 const ExplorerParams& params, std::vector<MinimumNode> nodes,
                 std::vector<MinimumRecord>* records, int* invalid, QString* error);
    /// The worker thread (for tests).
    QThread* thread() const { return thread_; }

  signals:
    /// Expansion of node \p id started.
    void started(int id);
    /// Live numbers of the running expansion (at most about 20 a second).
    void progress(const mex::ExplorerProgress& progress);
    /// A new minimum was added to the tree.
    void minimumFound(const mex::MinimumRecord& record);
    /// A known node changed (its expansion count, when an expansion of it
    /// begins and ends).
    void nodeUpdated(const mex::MinimumRecord& record);
    /// The sparse roadmap grown by the last expansion.
    void roadmapGrown(const mex::RoadmapSnapshot& roadmap);
    /// Expansion of node \p id ended with \p result.
    void finished(int id, const mex::ExpansionResult& result);
    /// An expansion was refused; \p why is for the user.
    void refused(const QString& why);

  private slots:
    void onStarted(int generation, int id);
    void onProgress(int generation, const mex::ExplorerProgress& progress);
    void onMinimum(int generation, const mex::MinimumRecord& record);
    void onNodeUpdated(int generation, const mex::MinimumRecord& record);
    void onRoadmap(int generation, const mex::RoadmapSnapshot& roadmap);
    void onFinished(int generation, int id, const mex::ExpansionResult& result);

  private:
    QThread* thread_;
    ExplorerRunner* runner_;  ///< Lives on thread_.
    std::shared_ptr<std::atomic<bool>> cancel_;
    std::shared_ptr<const Scene> scene_;
    std::shared_ptr<const FiberBundle> bundle_;
    int generation_ = 0;
    bool busy_ = false;
};

}  // namespace mex

Q_DECLARE_METATYPE(mex::ExplorerProgress)
Q_DECLARE_METATYPE(mex::ExpansionResult)
Q_DECLARE_METATYPE(mex::RoadmapSnapshot)
