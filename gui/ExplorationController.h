#pragma once
/// \file ExplorationController.h
/// The open problem, held once: the scene and its bundle (in the worker that
/// explores them), the bundle as specified, the resolution its levels were
/// built with, and the scene file's path and hash. Scenes, sessions and
/// bundles are opened through core's mex::openScene / mex::openSession /
/// mex::openBundle; the window asks this object instead of keeping copies.

#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "exploration/Exploration.h"
#include "explorer/Snapshots.h"

namespace mex {

class ExplorerWorker;

/// Owns the ExplorerWorker (and through it the explorer thread) and the
/// problem it explores. Lives on the GUI thread; every member is to be
/// called from there. Opening is all or nothing: a scene, session or bundle
/// that cannot be opened leaves the open one, its tree and the view as they
/// were.
class ExplorationController : public QObject {
    Q_OBJECT
  public:
    /// Shows a scene (the window's 3D view); false with \p error when it
    /// cannot, having dropped what it showed before.
    using SceneShower = std::function<bool(const Scene& scene, std::string* error)>;

    /// No problem open; the worker's thread is started.
    explicit ExplorationController(QObject* parent = nullptr);
    ~ExplorationController() override;

    /// Where a scene about to be opened is shown first: a scene the view
    /// refuses is not opened (and the open one is shown again).
    void setSceneShower(SceneShower shower) { shower_ = std::move(shower); }

    /// Opens scene file \p path (absolute) and starts a fresh tree over its
    /// first bundle with the scene's parameters: sceneOpened(), then
    /// treeReset(). On failure \p messages gets every message and false is
    /// returned.
    bool openScene(const QString& path, QString* messages);
    /// Opens session \p session read from \p source (absolute; its scene
    /// hash already dealt with): its scene as it is now, bundle, parameters
    /// and tree, which the explorer re-validates. sessionOpened() on
    /// success; false with \p messages (file:line: lines) otherwise.
    bool openSession(const Session& session, const QString& source, QString* messages);
    /// Replaces the explorer by a fresh tree over \p spec of the open scene
    /// with \p params (its resolution included: the levels are built anew).
    /// A bundle that cannot be explored falls back to the full problem,
    /// saying why in message(). treeReset() on success.
    bool rebuild(const BundleSpec& spec, const ExplorerParams& params);

    /// The parameters an expansion requested with the form's \p form runs
    /// with: those numbers, but the resolution the levels were built with (a
    /// new resolution needs rebuild(), which clears the tree).
    ExplorerParams requestParams(ExplorerParams form) const;
    /// Asks the explorer to expand node \p id with requestParams(\p form);
    /// refused (false, refused() says why) while one runs or with nothing open.
    bool expand(int id, const ExplorerParams& form);
    /// Stops the running expansion (no-op when idle).
    void cancel();
    /// Whether an expansion runs.
    bool isBusy() const;

    /// Whether a problem is open.
    bool isOpen() const { return !path_.isEmpty(); }
    /// The file of the open scene (absolute); empty if none.
    const QString& scenePath() const { return path_; }
    /// Content hash of the scene file when it was opened (a file edited since
    /// must show as changed in a session written now).
    const QString& sceneHash() const { return sceneHash_; }
    /// The open scene (empty if none).
    const Scene& scene() const;
    /// The open scene as the explorer shares it (null if none).
    const std::shared_ptr<const Scene>& sharedScene() const;
    /// The bundle explored (null if none).
    const std::shared_ptr<const FiberBundle>& bundle() const;
    /// The bundle explored, as specified.
    const BundleSpec& spec() const { return spec_; }
    /// The resolution the explorer's levels were built with.
    double resolution() const { return resolution_; }
    /// The explorer thread.
    ExplorerWorker* worker() const { return worker_; }

  signals:
    /// A log line for the user.
    void message(const QString& line);
    /// \p exploration (a scene file's) is the open problem now; \p warnings
    /// are the loader's. treeReset() follows.
    void sceneOpened(const mex::Exploration& exploration, const QString& warnings);
    /// \p exploration (a session's) is the open problem now, its tree
    /// restored: \p records holds every node, root first, \p invalid counts
    /// the minima that collide in the scene as it is now.
    void sessionOpened(const mex::Exploration& exploration, const QString& warnings,
                       const std::vector<mex::MinimumRecord>& records, int invalid);
    /// The explorer was replaced by one with an empty tree over bundle().
    void treeReset();

    /// Expansion of node \p id started (ExplorerWorker::started).
    void expansionStarted(int id);
    /// Live numbers of the running expansion (ExplorerWorker::progress).
    void progress(const mex::ExplorerProgress& progress);
    /// A new minimum was added to the tree (ExplorerWorker::minimumFound).
    void minimumFound(const mex::MinimumRecord& record);
    /// A known node changed (ExplorerWorker::nodeUpdated).
    void nodeUpdated(const mex::MinimumRecord& record);
    /// The sparse roadmap grown by the last expansion (ExplorerWorker::roadmapGrown).
    void roadmapGrown(const mex::RoadmapSnapshot& roadmap);
    /// Expansion of node \p id ended with \p result (ExplorerWorker::finished).
    void expansionFinished(int id, const mex::ExpansionResult& result);
    /// An expansion was refused; \p why is for the user (ExplorerWorker::refused).
    void refused(const QString& why);

  private:
    bool show(const Scene& scene, QString* error);
    void adopt(const QString& scenePath, const Exploration& exploration);

    ExplorerWorker* worker_;  ///< Holds the scene and bundle explored.
    SceneShower shower_;
    QString path_;
    QString sceneHash_;
    BundleSpec spec_;
    double resolution_ = 0.0;
};

}  // namespace mex
