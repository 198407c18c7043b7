#pragma once
/// \file MainWindow.h
/// The application window: the 3D view in the centre with the playback bar
/// below it, docks for the local-minima tree, the explorer's parameters and
/// the fiber-bundle editor and the log, a status bar with the live progress of an expansion and a
/// Cancel button, and the File, Explore and View menus. The window only
/// shows: the open problem and its explorer live in an ExplorationController,
/// sessions and the recovery file in a SessionController.

#include <QMainWindow>
#include <QString>

#include <functional>

#include <map>
#include <memory>
#include <vector>

#include "ExplorationController.h"
#include "ExplorationOverlay.h"
#include "SessionController.h"
#include "bundle/FiberBundle.h"
#include "exploration/Exploration.h"
#include "scene/Scene.h"
#include "spaces/PathInterpolator.h"

class QAction;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QDockWidget;
class QProgressBar;
class QToolButton;
class QUndoGroup;
class QUndoStack;

namespace mex {

class ComparePanel;
class ConvergenceChart;
class SuggestionDialog;
class ExplorerWorker;
class FiberBundleEditor;
class MinimaTreeModel;
class MinimaTreeView;
class ParameterPanel;
class PlaybackBar;
class SceneView;
class ViewLegend;
struct MinimumRecord;

/// Main window. A scene that fails to load leaves the open one as it was and
/// reports every message (file:line:column) in a message box and in the log.
class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    /// An empty window; geometry, dock layout and view toggles come from QSettings.
    explicit MainWindow(QWidget* parent = nullptr);
    /// Cancels a running expansion and joins the explorer thread.
    ~MainWindow() override;

    /// Loads and shows the scene file \p path and starts a new tree over its
    /// first bundle. On failure the messages are shown, the previous scene
    /// stays open, and false is returned.
    bool openScene(const QString& path);
    /// Loads the open scene file again (after it was edited); false on failure.
    bool reload();

    /// Asks the explorer to expand node \p id (refused while one runs).
    bool expandNode(int id);
    /// Expands \p id, then its cheapest new minimum, and so on level by level
    /// until a minimum of the full problem is selected (explore --auto from
    /// \p id). Stops where an expansion finds nothing new or is cancelled.
    /// False if \p id cannot be expanded.
    bool expandToFull(int id);
    /// Whether an expansion to the full problem is under way.
    bool isExpandingToFull() const { return toFull_; }
    /// The parameters an expansion started now runs with.
    ExplorerParams explorationParams() const;
    /// Stops the running expansion.
    void cancelExpansion();
    /// Selects node \p id of the tree: the 3D view and the playback follow.
    void selectMinimum(int id);
    /// The selected node, or -1.
    int selectedMinimum() const { return selected_; }
    /// Writes the tree as JSON to \p path; false with \p error on failure.
    bool exportMinima(const QString& path, QString* error = nullptr);
    /// Writes the open scene as a scene file (YAML) at \p path, file paths
    /// relative to its folder: how an imported OMPL.app problem gets robots
    /// and fiber-bundle sequences added. False with the reason in \p error.
    bool saveSceneAs(const QString& path, QString* error = nullptr);
    /// Opens the bundle editor's Suggest dialog on the open scene and starts
    /// its trials; the sequence chosen there is added to the editor. nullptr
    /// when no scene is open.
    SuggestionDialog* suggestDialog();
    /// Writes node \p id's path as CSV (t, then every real of its level, one
    /// row per waypoint; t is the arc-length fraction); false with \p error.
    bool exportPath(int id, const QString& path, QString* error = nullptr);
    /// Renders the 3D view and writes it as PNG; false on failure.
    bool saveScreenshot(const QString& path);
    /// Records the selected minimum playing from start to goal, as the 3D
    /// view draws it at its size, into \p path (.mp4 or .gif) at \p fps
    /// frames per second (File > Record Video). The playback position comes
    /// back afterwards. False with \p error set if nothing is selected, the
    /// user cancelled, or the file cannot be written.
    bool recordVideo(const QString& path, int fps = 25, QString* error = nullptr);

    /// What to do when a session's scene file changed since it was saved
    /// (Ask: a warning naming the file).
    using SceneChangedChoice = SessionController::SceneChangedChoice;
    /// Writes the exploration (scene path and hash, bundle, parameters, the
    /// whole tree, selection, camera) to \p path atomically; false with
    /// \p error. Safe while an expansion runs (uses the window's snapshot).
    bool writeSession(const QString& path, QString* error = nullptr);
    /// Opens the session file \p path: its scene, bundle, parameters, tree,
    /// selection and camera. A file that cannot be read (truncated, corrupt,
    /// newer version) or whose tree does not fit the scene is reported in a
    /// message box and the log; the open scene and tree then stay.
    bool openSession(const QString& path);
    /// How openSession() treats a changed scene file (Ask by default).
    void setSceneChangedChoice(SceneChangedChoice choice) {
        sessions_->setSceneChangedChoice(choice);
    }
    /// The recovery file (SessionController::recoveryPath()).
    static QString recoveryPath() { return SessionController::recoveryPath(); }
    /// Writes the exploration to the recovery file now (done after every new
    /// minimum, every 30 s while an expansion runs and after it); false if
    /// there is nothing to save or it cannot be written.
    bool autosave() { return sessions_->autosave(); }
    /// Milliseconds between recovery writes while an expansion runs (30 s by
    /// default; tests shorten it).
    void setAutosaveInterval(int ms) { sessions_->setAutosaveInterval(ms); }
    /// If a recovery file exists (the last run did not quit cleanly), asks
    /// whether to restore it — $MEX_RECOVERY_ANSWER=yes|no answers instead —
    /// and opens it; a declined one is deleted. True if it was restored.
    bool offerRecovery();
    /// The camera: eye, centre and up, 9 numbers.
    std::vector<double> camera() const;
    /// Places the camera at \p eyeCentreUp (9 numbers; others are ignored).
    void setCamera(const std::vector<double>& eyeCentreUp);

    /// The file of the scene shown; empty if none.
    const QString& scenePath() const { return explorer_->scenePath(); }
    /// The scene shown (empty if none).
    const Scene& scene() const { return explorer_->scene(); }
    /// The bundle explored (null without a scene).
    const std::shared_ptr<const FiberBundle>& bundle() const { return explorer_->bundle(); }
    /// The open problem and its explorer.
    ExplorationController* explorationController() const { return explorer_; }
    /// Sessions and the recovery file.
    SessionController* sessionController() const { return sessions_; }
    /// The 3D view.
    SceneView* sceneView() const { return view_; }
    /// The Compare panel.
    ComparePanel* comparePanel() const { return comparePanel_; }
    /// The legend over the 3D view.
    ViewLegend* legend() const { return legend_; }
    /// The minimum whose ribbon the pointer is on in the 3D view (its halo
    /// shown), or -1.
    int hoveredMinimum() const;
    /// The minimum whose ribbon is drawn within a few pixels of \p at
    /// (framebuffer pixels of the 3D view), or -1.
    int minimumAt(const QPointF& at) const;
    /// The log panel.
    QPlainTextEdit* logView() const { return log_; }
    /// The explorer thread.
    ExplorerWorker* worker() const { return explorer_->worker(); }
    /// The local-minima tree.
    MinimaTreeModel* minimaModel() const { return model_; }
    /// The view of the tree.
    MinimaTreeView* minimaView() const { return treeView_; }
    /// The undo stack of hiding minima.
    QUndoStack* treeUndoStack() const { return treeUndo_; }
    /// The parameter form.
    ParameterPanel* parameterPanel() const { return params_; }
    /// The fiber-bundle editor.
    FiberBundleEditor* bundleEditor() const { return editor_; }
    /// The playback bar.
    PlaybackBar* playbackBar() const { return playback_; }
    /// What the explorer adds to the 3D view.
    ExplorationOverlay& overlay() { return *overlay_; }
    /// The path being played (empty when the root or nothing is selected).
    const PathInterpolator& playedPath() const { return played_; }
    /// Whether a failed load pops up a message box (on by default; the log
    /// gets the messages either way).
    void setErrorDialogsEnabled(bool enabled) { errorDialogs_ = enabled; }

    /// What the user chose where work would be lost.
    enum class UnsavedChoice { Save, Discard, Cancel };
    /// Answers the unsaved-work question in place of a message box (tests);
    /// it gets the question's text.
    void setUnsavedWorkQuestion(std::function<UnsavedChoice(const QString&)> question) {
        unsavedQuestion_ = std::move(question);
    }
    /// Whether minima were found that no session file holds, or the bundle
    /// editor has edits not saved to the scene file (the title's [*]).
    bool hasUnsavedWork() const;
    /// Opens \p path as the user asked for it (File > Open, a recent file, a
    /// drop): asks first what to do with unsaved work. False if declined or
    /// the scene cannot be opened.
    bool openSceneAsked(const QString& path);

    /// Appends a line to the log panel.
    void appendLog(const QString& line);

  protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

  private:
    void createDocks();
    void createStatusBar();
    void createActions();
    void createViewActions(QMenu* menu);
    void openDialog();
    void rebuildRecentMenu();
    void addRecent(const QString& path);
    void showLoadError(const QString& path, const QString& messages);
    void showError(const QString& title, const QString& objectName, const QString& text,
                   const QString& messages);
    void updateTitleAndStatus();
    void updateActions();
    void saveSettings() const;
    void exportMinimaDialog();
    void saveSceneAsDialog();
    /// Keeps the selection and the drawn siblings in step with hidden minima.
    void onMinimaHidden();
    /// Help > Manual: first steps and every shortcut of the menus, offline.
    void showManual();
    void exportPathDialog(int id);
    void screenshotDialog();
    void recordDialog();
    /// Asks for a file to write, starting in the folder of the last export;
    /// empty if declined. \p chosenFilter gets the filter the user picked.
    QString askSaveName(const QString& title, const QString& name, const QString& filter,
                        QString* chosenFilter = nullptr);

    // Exploration (MainWindowExplorer.cpp).
    void connectControllers();
    void onSceneOpened(const Exploration& exploration, const QString& warnings);
    void onTreeReset();
    void onStarted(int id);
    void onProgress(const ExplorerProgress& p);
    void onMinimum(const MinimumRecord& record);
    /// A node changed in the explorer: its expansion count, or a shorter path.
    void onNodeUpdated(const MinimumRecord& record);
    void onRoadmap(const RoadmapSnapshot& roadmap);
    void onFinished(int id, const ExpansionResult& result);
    /// Expand to Full Problem's next step after \p id's expansion finished.
    void continueToFull(int id, const ExpansionResult& result);
    void onPlayback(double fraction);
    void showRoadmapOf(int id);
    /// Compare (MainWindowCompare.cpp): draws, marks and lists the minima
    /// selected beside the selected one.
    void updateComparison();
    /// Says in the view's legend what the drawn colours stand for.
    void updateLegend();
    /// The paths of \p id's siblings that are not hidden, their names in \p names.
    std::vector<Path> shownSiblings(int id, std::vector<std::string>* names) const;
    /// Picking (MainWindowPicking.cpp): hovering a ribbon in the view
    /// highlights it and names its minimum; clicking selects that minimum,
    /// Ctrl- or Shift-clicking adds it to the comparison.
    void connectPicking();
    void hoverAt(const QPointF& at);
    void clickAt(const QPointF& at, Qt::KeyboardModifiers modifiers);
    void confirmRebuild(const BundleSpec& spec, const QString& why);
    /// Selects the scene's bundle \p name in the parameter form (if it has one).
    void showBundleInForm(const std::string& name);
    QString rootLabel() const;
    /// Empties what the window shows of an exploration (tree, roadmaps,
    /// playback, overlay, chart) for a new explorer on bundle().
    void clearExploration();

    // Sessions and recovery (MainWindowSession.cpp).
    void connectSessions();
    void onSessionOpened(const Exploration& exploration, const QString& warnings,
                         const std::vector<MinimumRecord>& records, int invalid);
    /// Form and editor show the session's bundle (which the scene may lack).
    void showSessionBundle(const Exploration& exploration);
    /// The Scene Changed question, for SessionController.
    SceneChangedChoice askSceneChanged(const QString& warning, int minima);
    void showSessionError(const QString& path, const QString& messages);
    /// True when \p action may go ahead: nothing unsaved, or the user saved
    /// the session or chose to discard. Asks with \p action as the question.
    bool mayDiscardWork(const QString& action);
    /// Marks the tree as held by a session file (or not) and updates the title.
    void setTreeSaved(bool saved);
    void saveSessionDialog();
    void openSessionDialog();

    /// The open problem and the explorer thread; the window keeps no copy.
    ExplorationController* explorer_ = nullptr;
    /// Session files and the recovery file of explorer_'s problem.
    SessionController* sessions_ = nullptr;
    SceneView* view_ = nullptr;
    QPlainTextEdit* log_ = nullptr;
    QDockWidget *logDock_ = nullptr, *treeDock_ = nullptr, *paramsDock_ = nullptr;
    QDockWidget* chartDock_ = nullptr;
    QDockWidget* compareDock_ = nullptr;
    ComparePanel* comparePanel_ = nullptr;
    ViewLegend* legend_ = nullptr;
    std::vector<int> compared_;  ///< Minima compared with the selected one.
    ConvergenceChart* chart_ = nullptr;
    QLabel* sceneInfo_ = nullptr;
    QLabel* progressLabel_ = nullptr;
    QProgressBar* progressBar_ = nullptr;
    QToolButton* cancelButton_ = nullptr;
    QAction *reloadAction_ = nullptr, *expandAction_ = nullptr, *cancelAction_ = nullptr;
    QAction* expandFullAction_ = nullptr;
    QLabel* hint_ = nullptr;  ///< The first-run hint over the 3D view.
    bool toFull_ = false;     ///< Expanding level by level to the full problem.
    QAction *restartAction_ = nullptr, *exportMinimaAction_ = nullptr;
    QAction *exportPathAction_ = nullptr, *playAction_ = nullptr;
    QAction* saveSessionAction_ = nullptr;
    QAction* recordAction_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    MinimaTreeModel* model_ = nullptr;
    MinimaTreeView* treeView_ = nullptr;
    /// Hiding minima, undone from the Edit menu while the tree has the focus
    /// (the bundle editor's edits otherwise): both stacks in one group.
    QUndoStack* treeUndo_ = nullptr;
    QUndoGroup* undoGroup_ = nullptr;
    ParameterPanel* params_ = nullptr;
    PlaybackBar* playback_ = nullptr;
    std::unique_ptr<ExplorationOverlay> overlay_;
    PathInterpolator played_;
    std::map<int, RoadmapSnapshot> roadmaps_;  ///< Per node, the roadmap its expansion grew.
    FiberBundleEditor* editor_ = nullptr;
    QDockWidget* editorDock_ = nullptr;
    int selected_ = -1;
    bool errorDialogs_ = true;
    bool treeUnsaved_ = false;  ///< Minima found since the last session write or open.
    std::function<UnsavedChoice(const QString&)> unsavedQuestion_;
};

}  // namespace mex
