#pragma once
/// \file MainWindow.h
/// The application window: the 3D view in the centre, a log dock, and the
/// File menu that opens and reloads scene files.

#include <QMainWindow>
#include <QString>

#include "scene/Scene.h"

class QAction;
class QLabel;
class QPlainTextEdit;
class QDockWidget;

namespace mex {

class SceneView;

/// Main window. A scene that fails to load leaves the open one as it was and
/// reports every message (file:line:column) in a message box and in the log.
class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    /// An empty window; geometry and dock layout come from QSettings.
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Loads and shows the scene file \p path. On failure the messages are
    /// shown, the previous scene stays open, and false is returned.
    bool openScene(const QString& path);
    /// Loads the open scene file again (after it was edited); false on failure.
    bool reload();

    /// The file of the scene shown; empty if none.
    const QString& scenePath() const { return path_; }
    /// The scene shown (empty if none).
    const Scene& scene() const { return scene_; }
    /// The 3D view.
    SceneView* sceneView() const { return view_; }
    /// The log panel.
    QPlainTextEdit* logView() const { return log_; }
    /// Whether a failed load pops up a message box (on by default; the log
    /// gets the messages either way).
    void setErrorDialogsEnabled(bool enabled) { errorDialogs_ = enabled; }

    /// Appends a line to the log panel.
    void appendLog(const QString& line);

  protected:
    void closeEvent(QCloseEvent* event) override;

  private:
    void createActions();
    void openDialog();
    void showLoadError(const QString& path, const QString& messages);
    void updateTitleAndStatus();
    void saveSettings() const;

    SceneView* view_ = nullptr;
    QPlainTextEdit* log_ = nullptr;
    QDockWidget* logDock_ = nullptr;
    QLabel* sceneInfo_ = nullptr;
    QAction* reloadAction_ = nullptr;
    Scene scene_;
    QString path_;
    bool errorDialogs_ = true;
};

}  // namespace mex
