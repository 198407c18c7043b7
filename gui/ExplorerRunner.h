#pragma once
/// \file ExplorerRunner.h
/// The half of ExplorerWorker that lives on the worker thread: it owns the
/// mex::Explorer and runs what the GUI queued, one call at a time.

#include <QObject>

#include <atomic>
#include <chrono>
#include <memory>
#include <string>

#include "ExplorationOverlay.h"
#include "MinimaTreeModel.h"
#include "explorer/Explorer.h"
#include "io/Session.h"

namespace mex {

/// Worker-thread object of ExplorerWorker. Its slots run on the worker thread.
class ExplorerRunner : public QObject {
    Q_OBJECT
  public:
    /// A runner stopping expansions when \p cancel is set.
    explicit ExplorerRunner(std::shared_ptr<std::atomic<bool>> cancel);
    ~ExplorerRunner() override;

  public slots:
    /// Makes a new explorer; later signals carry \p generation.
    void reset(int generation, std::shared_ptr<const mex::Scene> scene,
               std::shared_ptr<const mex::FiberBundle> bundle, const mex::ExplorerParams& params);
    /// Expands node \p id with \p params.
    void expand(int id, const mex::ExplorerParams& params);
    /// Writes the tree's JSON into \p out.
    void json(std::string* out);
    /// Writes the session of the explorer (mex::sessionOf) into \p out;
    /// false if there is no explorer.
    bool session(Session* out) const;
    /// Replaces the explorer by one over \p bundle of \p scene whose tree is
    /// \p nodes (Explorer::restoreTree). On success later signals carry
    /// \p generation, \p records holds every node and \p invalid the count
    /// of minima that collide now; on failure the old explorer stays and
    /// \p error says why.
    bool restore(int generation, std::shared_ptr<const mex::Scene> scene,
                 std::shared_ptr<const mex::FiberBundle> bundle, const mex::ExplorerParams& params,
                 std::vector<MinimumNode> nodes, std::vector<MinimumRecord>* records, int* invalid,
                 std::string* error);

  signals:
    /// See ExplorerWorker::started.
    void started(int generation, int id);
    /// See ExplorerWorker::progress.
    void progress(int generation, const mex::ExplorerProgress& progress);
    /// See ExplorerWorker::minimumFound.
    void minimumFound(int generation, const mex::MinimumRecord& record);
    /// See ExplorerWorker::nodeUpdated.
    void nodeUpdated(int generation, const mex::MinimumRecord& record);
    /// See ExplorerWorker::roadmapGrown.
    void roadmapGrown(int generation, const mex::RoadmapSnapshot& roadmap);
    /// See ExplorerWorker::finished.
    void finished(int generation, int id, const mex::ExpansionResult& result);

  private:
    std::shared_ptr<std::atomic<bool>> cancel_;
    std::unique_ptr<Explorer> explorer_;
    int generation_ = 0;
};

}  // namespace mex
