#include "MainWindow.h"

#include <algorithm>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

#include "ComparePanel.h"
#include "ConvergenceChart.h"
#include "FiberBundleEditor.h"
#include "MinimaTreeModel.h"
#include "MinimaTreeView.h"
#include "ParameterPanel.h"
#include "PlaybackBar.h"
#include "ScenePaths.h"
#include "SceneView.h"
#include "SuggestionDialog.h"

namespace mex {

namespace {
constexpr int kMaxRecent = 8;
const char* kRecentKey = "files/recent";
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    view_ = new SceneView(this);
    view_->setObjectName(QStringLiteral("sceneView"));
    setCentralWidget(view_);
    // The first-run hint: what to do in an open scene with nothing found yet.
    hint_ = new QLabel(view_);
    hint_->setObjectName(QStringLiteral("firstRunHint"));
    hint_->setText(
        tr("Double-click the root in Local minima (or Ctrl+Enter) to find the "
           "minima of level 1; Ctrl+Shift+Enter expands level by level to the "
           "full problem. F1: the manual."));
    hint_->setWordWrap(true);
    hint_->setStyleSheet(
        QStringLiteral("QLabel { background: rgba(255, 255, 255, 220); "
                       "color: #222; border-radius: 6px; padding: 8px; }"));
    hint_->setGeometry(16, 16, 420, 70);
    hint_->hide();
    overlay_ = std::make_unique<ExplorationOverlay>(view_->builder());
    explorer_ = new ExplorationController(this);
    setAcceptDrops(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

    createDocks();
    createStatusBar();
    createActions();
    sessions_ = new SessionController(explorer_, model_, this);
    connectControllers();
    connectSessions();
    connect(editor_, &FiberBundleEditor::suggestRequested, this, &MainWindow::suggestDialog);
    resize(1280, 820);
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("mainWindow/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray());
    updateTitleAndStatus();
}

MainWindow::~MainWindow() {
    // The worker (the controller's child) joins its thread when deleted;
    // cancel first so that it does not finish its expansion.
    explorer_->cancel();
    sessions_->discardRecovery();
}

namespace {
/// \p w in a scroll area, so that a tall form does not set the window's
/// minimum height (the window stays usable at 1024x700).
QScrollArea* scrolled(QWidget* w) {
    auto* area = new QScrollArea;
    area->setWidget(w);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    return area;
}
}  // namespace

void MainWindow::createDocks() {
    log_ = new QPlainTextEdit;
    log_->setObjectName(QStringLiteral("log"));
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(5000);
    log_->setLineWrapMode(QPlainTextEdit::NoWrap);
    // Messages are file:line:column lines; a fixed font keeps them aligned.
    log_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    logDock_ = new QDockWidget(tr("Log"), this);
    logDock_->setObjectName(QStringLiteral("logDock"));
    logDock_->setWidget(log_);
    addDockWidget(Qt::BottomDockWidgetArea, logDock_);

    chart_ = new ConvergenceChart;
    chart_->setObjectName(QStringLiteral("convergenceChart"));
    chartDock_ = new QDockWidget(tr("Convergence"), this);
    chartDock_->setObjectName(QStringLiteral("convergenceDock"));
    chartDock_->setWidget(chart_);
    addDockWidget(Qt::BottomDockWidgetArea, chartDock_);
    // Log and chart both report on expansions: side by side under the view.
    splitDockWidget(logDock_, chartDock_, Qt::Horizontal);
    comparePanel_ = new ComparePanel;
    comparePanel_->setObjectName(QStringLiteral("comparePanel"));
    compareDock_ = new QDockWidget(tr("Compare"), this);
    compareDock_->setObjectName(QStringLiteral("compareDock"));
    compareDock_->setWidget(comparePanel_);
    addDockWidget(Qt::BottomDockWidgetArea, compareDock_);
    // Raised when a comparison starts; the log otherwise.
    tabifyDockWidget(logDock_, compareDock_);
    logDock_->raise();

    model_ = new MinimaTreeModel(this);
    treeView_ = new MinimaTreeView;
    treeView_->setObjectName(QStringLiteral("minimaTree"));
    treeView_->setMinimaModel(model_);
    treeView_->setToolTip(
        tr("Click a minimum to show it; double-click or Enter expands it "
           "on the next level"));
    treeDock_ = new QDockWidget(tr("Local Minima"), this);
    treeDock_->setObjectName(QStringLiteral("minimaDock"));
    treeDock_->setWidget(treeView_);
    addDockWidget(Qt::LeftDockWidgetArea, treeDock_);

    params_ = new ParameterPanel;
    params_->setObjectName(QStringLiteral("parameters"));
    paramsDock_ = new QDockWidget(tr("Parameters"), this);
    paramsDock_->setObjectName(QStringLiteral("parametersDock"));
    paramsDock_->setWidget(scrolled(params_));
    addDockWidget(Qt::LeftDockWidgetArea, paramsDock_);
    editor_ = new FiberBundleEditor;
    editor_->setObjectName(QStringLiteral("bundleEditor"));
    editorDock_ = new QDockWidget(tr("Fiber Bundles"), this);
    editorDock_->setObjectName(QStringLiteral("bundleEditorDock"));
    editorDock_->setWidget(scrolled(editor_));
    addDockWidget(Qt::LeftDockWidgetArea, editorDock_);
    // Parameters and bundles share a place: both are set up before exploring.
    tabifyDockWidget(paramsDock_, editorDock_);
    paramsDock_->raise();
    // The editor chooses and applies bundles; the form keeps the numbers.
    params_->setBundleSelectorVisible(false);
    resizeDocks({treeDock_, paramsDock_}, {420, 300}, Qt::Vertical);
    // Wide enough for every column of the editor's table (robot, geometry,
    // links, space) and a scroll bar.
    resizeDocks({treeDock_}, {std::max(340, editor_->sizeHint().width() + 24)}, Qt::Horizontal);
    resizeDocks({logDock_}, {230}, Qt::Vertical);
    resizeDocks({logDock_, chartDock_}, {420, 520}, Qt::Horizontal);

    playback_ = new PlaybackBar;
    playback_->setObjectName(QStringLiteral("playbackBar"));
    auto* bar = new QToolBar(tr("Playback"), this);
    bar->setObjectName(QStringLiteral("playbackToolBar"));
    bar->setMovable(false);
    bar->addWidget(playback_);
    addToolBar(Qt::BottomToolBarArea, bar);
}

void MainWindow::createStatusBar() {
    progressLabel_ = new QLabel;
    progressLabel_->setObjectName(QStringLiteral("progressLabel"));
    progressBar_ = new QProgressBar;
    progressBar_->setObjectName(QStringLiteral("progressBar"));
    progressBar_->setRange(0, 1000);
    progressBar_->setTextVisible(false);
    progressBar_->setMaximumWidth(160);
    progressBar_->setMaximumHeight(14);
    cancelButton_ = new QToolButton;
    cancelButton_->setObjectName(QStringLiteral("cancelButton"));
    cancelButton_->setText(tr("Cancel"));
    cancelButton_->setToolTip(tr("Stop the running expansion (Esc)"));
    connect(cancelButton_, &QToolButton::clicked, this, &MainWindow::cancelExpansion);
    sceneInfo_ = new QLabel;
    statusBar()->addWidget(progressLabel_, 1);
    statusBar()->addPermanentWidget(progressBar_);
    statusBar()->addPermanentWidget(cancelButton_);
    statusBar()->addPermanentWidget(sceneInfo_);
    progressBar_->hide();
    cancelButton_->hide();
}

void MainWindow::appendLog(const QString& line) {
    const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss"));
    for (const QString& l : line.split('\n', Qt::SkipEmptyParts))
        log_->appendPlainText(stamp + "  " + l);
}

bool MainWindow::openScene(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QString messages;
    // On success the controller's sceneOpened() and treeReset() show it.
    if (explorer_->openScene(absolute, &messages))
        return true;
    showLoadError(absolute, messages);
    return false;
}

void MainWindow::onSceneOpened(const Exploration& exploration, const QString& warnings) {
    const Scene& opened = *exploration.scene;
    if (!warnings.isEmpty())
        appendLog(warnings);
    appendLog(tr("Opened '%1' (%2)").arg(QString::fromStdString(opened.name), scenePath()));
    addRecent(scenePath());
    params_->setScene(opened);
    editor_->setScene(opened, scenePath());
    updateTitleAndStatus();
}

SuggestionDialog* MainWindow::suggestDialog() {
    if (!explorer_->isOpen())
        return nullptr;
    auto* dialog = new SuggestionDialog(explorer_->sharedScene(), this);
    dialog->setObjectName(QStringLiteral("suggestionDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &SuggestionDialog::chosen, editor_, &FiberBundleEditor::addSequence);
    dialog->show();
    dialog->start(1000, 1);
    return dialog;
}

bool MainWindow::reload() {
    if (scenePath().isEmpty())
        return false;
    return openScene(scenePath());
}

void MainWindow::openDialog() {
    if (!mayDiscardWork(tr("Open another scene?")))
        return;
    QSettings settings;
    QString dir = scenePath().isEmpty() ? settings.value(QStringLiteral("files/lastDir")).toString()
                                        : QFileInfo(scenePath()).absolutePath();
    if (dir.isEmpty())
        dir = scenesDirectory();
    const QString file = QFileDialog::getOpenFileName(
        this, tr("Open Scene"), dir,
        tr("Scenes and OMPL.app problems (*.yaml *.yml *.cfg);;All files (*)"));
    if (file.isEmpty())
        return;
    settings.setValue(QStringLiteral("files/lastDir"), QFileInfo(file).absolutePath());
    openScene(file);
}

void MainWindow::addRecent(const QString& path) {
    QSettings settings;
    QStringList recent = settings.value(kRecentKey).toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > kMaxRecent)
        recent.removeLast();
    settings.setValue(kRecentKey, recent);
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList recent = QSettings().value(kRecentKey).toStringList();
    for (int i = 0; i < recent.size(); ++i) {
        const QString path = recent[i];
        QAction* a = recentMenu_->addAction(
            QStringLiteral("&%1  %2").arg(i + 1).arg(QFileInfo(path).fileName()), this,
            [this, path] { openSceneAsked(path); });
        a->setToolTip(path);
        a->setEnabled(QFileInfo::exists(path));
    }
    if (recent.isEmpty())
        recentMenu_->addAction(tr("No recent scenes"))->setEnabled(false);
    recentMenu_->addSeparator();
    recentMenu_->addAction(tr("&Clear List"), this,
                           [] { QSettings().remove(QLatin1String(kRecentKey)); });
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile() && QFileInfo(url.toLocalFile()).isFile()) {
            event->acceptProposedAction();
            return;
        }
}

void MainWindow::dropEvent(QDropEvent* event) {
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile()) {
            event->acceptProposedAction();
            openSceneAsked(url.toLocalFile());
            return;
        }
}

void MainWindow::showLoadError(const QString& path, const QString& messages) {
    appendLog(tr("Could not open %1:").arg(path));
    appendLog(messages);
    statusBar()->showMessage(tr("Could not open %1").arg(QFileInfo(path).fileName()), 10000);
    showError(tr("Cannot Open Scene"), QStringLiteral("loadErrorBox"),
              tr("%1 could not be opened.").arg(QFileInfo(path).fileName()), messages);
}

void MainWindow::showError(const QString& title, const QString& objectName, const QString& text,
                           const QString& messages) {
    if (!errorDialogs_)
        return;
    // Not exec(): a modal loop here would stall whoever called openScene().
    auto* box = new QMessageBox(QMessageBox::Critical, title, text, QMessageBox::Ok, this);
    box->setObjectName(objectName);
    box->setAttribute(Qt::WA_DeleteOnClose);
    // Long file:line:column lines read badly when the box wraps them narrow.
    box->setStyleSheet(QStringLiteral("QLabel#qt_msgbox_informativelabel { min-width: 36em; }"));
    const QStringList lines = messages.trimmed().split('\n');
    const int shown = 12;
    box->setInformativeText(lines.mid(0, shown).join('\n'));
    if (lines.size() > shown)
        box->setDetailedText(messages.trimmed());
    box->setTextInteractionFlags(Qt::TextSelectableByMouse);
    box->open();
}

void MainWindow::updateTitleAndStatus() {
    updateActions();
    if (scenePath().isEmpty()) {
        setWindowTitle(tr("Motion Explorer"));
        sceneInfo_->setText(tr("no scene"));
        return;
    }
    const Scene& shown = scene();
    setWindowTitle(tr("%1[*] — Motion Explorer").arg(QString::fromStdString(shown.name)));
    setWindowModified(hasUnsavedWork());
    int dof = 0;
    for (const Robot& r : shown.robots)
        dof += r.space.dof();
    auto count = [](int n, const char* one, const char* many) {
        return QStringLiteral("%1 %2").arg(n).arg(QLatin1String(n == 1 ? one : many));
    };
    sceneInfo_->setText(count(static_cast<int>(shown.robots.size()), "robot", "robots") + ", " +
                        count(dof, "dof", "dof") + ", " +
                        count(static_cast<int>(shown.obstacles.size()), "obstacle", "obstacles"));
}

void MainWindow::updateActions() {
    const bool busy = explorer_->isBusy();
    reloadAction_->setEnabled(!scenePath().isEmpty());
    // A minimum of the full problem has no level above it to expand onto.
    const bool expandable = selected_ >= 0 && model_->hasNode(selected_) && bundle() &&
                            model_->record(selected_).level + 1 < bundle()->size();
    expandAction_->setEnabled(!busy && expandable);
    expandFullAction_->setEnabled(!busy && (expandable || (selected_ < 0 && bundle())));
    expandAction_->setToolTip(expandable || selected_ < 0
                                  ? tr("Expand the selected minimum onto the next level")
                                  : tr("The selected minimum solves the full problem: there is "
                                       "no level above it"));
    cancelAction_->setEnabled(busy);
    const bool open = bundle() != nullptr;
    restartAction_->setEnabled(open);
    exportMinimaAction_->setEnabled(!busy && open);
    saveSessionAction_->setEnabled(open);
    exportPathAction_->setEnabled(selected_ > 0);
    recordAction_->setEnabled(!played_.empty());
    // Space is only taken from the focused widget while there is something to play.
    playAction_->setEnabled(playback_->isEnabled());
    cancelButton_->setVisible(busy);
    progressBar_->setVisible(busy);
    hint_->setVisible(open && !busy && model_->nodeCount() <= 1);
}

void MainWindow::saveSettings() const {
    QSettings settings;
    settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("mainWindow/state"), saveState());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!mayDiscardWork(tr("Quit Motion Explorer?"))) {
        event->ignore();
        return;
    }
    saveSettings();
    explorer_->cancel();
    QMainWindow::closeEvent(event);
    // A clean quit leaves nothing to recover.
    if (event->isAccepted())
        sessions_->discardRecovery();
}

}  // namespace mex
