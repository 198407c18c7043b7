#pragma once
/// \file SessionController.h
/// Sessions of the application: writing the exploration to a session file,
/// opening one (and what to do when its scene file changed since), and the
/// recovery file written while exploring so that a crash loses nothing.

#include <QObject>
#include <QString>

#include <functional>
#include <vector>

#include "io/Session.h"

class QTimer;

namespace mex {

class ExplorationController;
class MinimaTreeModel;

/// Reads and writes sessions of the problem an ExplorationController holds.
/// What only the window knows (the form's parameters, the selection, the
/// camera) it asks for through a ViewState source.
class SessionController : public QObject {
    Q_OBJECT
  public:
    /// What to do when a session's scene file changed since it was saved.
    enum class SceneChangedChoice {
        Ask,    ///< Ask the user (see setSceneChangedQuestion()).
        Keep,   ///< Keep the old minima, re-validated (colliding ones marked invalid).
        Fresh,  ///< Start a fresh tree over the session's bundle and parameters.
        Cancel  ///< Do not open the session.
    };
    /// The part of a session only the window knows.
    struct ViewState {
        ExplorerParams form;         ///< The parameter form's numbers.
        int selected = -1;           ///< The selected node, or -1.
        std::vector<double> camera;  ///< Eye, centre and up, 9 numbers.
    };
    /// Asks the user what to do about a changed scene file: \p warning names
    /// it, \p minima is how many minima the session holds. Never Ask.
    using SceneChangedQuestion =
        std::function<SceneChangedChoice(const QString& warning, int minima)>;

    /// Sessions of \p exploration's problem; \p tree is the tree the window
    /// shows, written while an expansion runs (the explorer must not be
    /// touched then, and the window's copy holds every minimum reported).
    SessionController(ExplorationController* exploration, const MinimaTreeModel* tree,
                      QObject* parent = nullptr);

    /// Where the window's part of a session comes from.
    void setViewState(std::function<ViewState()> source) { viewState_ = std::move(source); }
    /// How a changed scene file is asked about when the choice is Ask;
    /// without one such a session is not opened.
    void setSceneChangedQuestion(SceneChangedQuestion question) { ask_ = std::move(question); }
    /// How open() treats a changed scene file (Ask by default).
    void setSceneChangedChoice(SceneChangedChoice choice) { choice_ = choice; }

    /// The exploration (scene path and hash, bundle, parameters, the whole
    /// tree, selection, camera) into \p out; false with \p error when no
    /// scene is open. Safe while an expansion runs.
    bool current(Session* out, QString* error);
    /// Writes current() to \p path atomically; false with \p error.
    bool write(const QString& path, QString* error = nullptr);
    /// Opens session file \p path (absolute). False with \p messages for the
    /// user when it cannot be read (truncated, corrupt, newer version), an
    /// expansion runs, or its tree does not fit the scene; the open problem
    /// stays then. False with \p messages empty when the user declined.
    bool open(const QString& path, QString* messages);

    /// The recovery file: recovery.session.json in $MEX_RECOVERY_DIR, or in
    /// the application's data folder (QStandardPaths::AppDataLocation).
    static QString recoveryPath();
    /// Writes the exploration to the recovery file now (done after every new
    /// minimum, every interval while an expansion runs and after it); false
    /// if there is nothing to save or it cannot be written.
    bool autosave();
    /// Milliseconds between recovery writes while an expansion runs (30 s by
    /// default).
    void setAutosaveInterval(int ms);
    /// Deletes the recovery file (a clean quit, a declined restore).
    void discardRecovery();

  signals:
    /// A log line for the user.
    void message(const QString& line);

  private:
    bool restore(Session session, const QString& source, QString* messages);

    ExplorationController* exploration_;
    const MinimaTreeModel* tree_;
    std::function<ViewState()> viewState_;
    SceneChangedQuestion ask_;
    SceneChangedChoice choice_ = SceneChangedChoice::Ask;
    QTimer* autosaveTimer_;
    bool autosaveFailed_ = false;  ///< Reported once per run of failures.
};

}  // namespace mex
