// MainWindow's menus and actions: what a user can do and by which keys.
#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDockWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QTextBrowser>
#include <QToolBar>
#include <QUndoGroup>
#include <QUndoStack>
#include <QVBoxLayout>

#include "ExplorationOverlay.h"
#include "FiberBundleEditor.h"
#include "HideMinimumCommand.h"
#include "MainWindow.h"
#include "MinimaTreeModel.h"
#include "MinimaTreeView.h"
#include "PlaybackBar.h"
#include "SceneView.h"
#include "ViewLegend.h"

namespace mex {

void MainWindow::createActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open Scene..."), this, &MainWindow::openDialog);
    // Keys are spelled out, not QKeySequence's standard ones: those depend on
    // the desktop (Quit has none outside KDE and GNOME, Redo is Ctrl+Y or
    // Ctrl+Shift+Z), and the README and the manual list one set.
    open->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_O));
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
    reloadAction_ = file->addAction(tr("&Reload"), this, [this] { reload(); });
    reloadAction_->setShortcut(QKeySequence(Qt::Key_F5));
    file->addAction(tr("Save &As Scene..."), this, &MainWindow::saveSceneAsDialog)
        ->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    file->addSeparator();
    file->addAction(tr("Open Sess&ion..."), this, &MainWindow::openSessionDialog)
        ->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    saveSessionAction_ =
        file->addAction(tr("Sa&ve Session..."), this, &MainWindow::saveSessionDialog);
    saveSessionAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_S));
    file->addSeparator();
    exportMinimaAction_ =
        file->addAction(tr("Export &Minima (JSON)..."), this, &MainWindow::exportMinimaDialog);
    exportMinimaAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    exportPathAction_ = file->addAction(tr("Export Selected &Path (CSV)..."), this,
                                        [this] { exportPathDialog(selected_); });
    exportPathAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
    QAction* shot =
        file->addAction(tr("Save &Screenshot (PNG)..."), this, &MainWindow::screenshotDialog);
    shot->setShortcut(QKeySequence(Qt::Key_F12));
    recordAction_ =
        file->addAction(tr("&Record Video (MP4, GIF)..."), this, &MainWindow::recordDialog);
    recordAction_->setObjectName(QStringLiteral("recordAction"));
    recordAction_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F12));
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Q));

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    treeUndo_ = new QUndoStack(this);
    undoGroup_ = new QUndoGroup(this);
    undoGroup_->addStack(editor_->undoStack());
    undoGroup_->addStack(treeUndo_);
    undoGroup_->setActiveStack(editor_->undoStack());
    // Undo follows the focus: the tree's hiding there, the editor's edits elsewhere.
    connect(qApp, &QApplication::focusChanged, this, [this](QWidget*, QWidget* now) {
        if (now && (now == treeView_ || treeView_->isAncestorOf(now)))
            undoGroup_->setActiveStack(treeUndo_);
        else if (now && (now == editor_ || editor_->isAncestorOf(now)))
            undoGroup_->setActiveStack(editor_->undoStack());
    });
    QAction* undo = undoGroup_->createUndoAction(this, tr("&Undo"));
    undo->setObjectName(QStringLiteral("undoAction"));
    undo->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
    QAction* redo = undoGroup_->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts(
        {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    edit->addAction(undo);
    edit->addAction(redo);
    connect(treeView_, &MinimaTreeView::hideRequested, this, [this](int id) {
        if (id <= 0 || !model_->hasNode(id) || model_->isHidden(id))
            return;
        undoGroup_->setActiveStack(treeUndo_);  // so that Undo next undoes this
        treeUndo_->push(new HideMinimumCommand(model_, id));
    });
    connect(model_, &QAbstractItemModel::dataChanged, this,
            [this](const QModelIndex&, const QModelIndex&, const QVector<int>& roles) {
                if (roles.contains(MinimaTreeModel::HiddenRole))
                    onMinimaHidden();
            });
    // Commands name node ids of one tree.
    connect(model_, &QAbstractItemModel::modelReset, treeUndo_, &QUndoStack::clear);

    QMenu* explore = menuBar()->addMenu(tr("&Explore"));
    expandAction_ =
        explore->addAction(tr("&Expand Selected"), this, [this] { expandNode(selected_); });
    expandAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return));
    expandAction_->setObjectName(QStringLiteral("expandAction"));
    expandFullAction_ = explore->addAction(tr("Expand to &Full Problem"), this,
                                           [this] { expandToFull(std::max(selected_, 0)); });
    expandFullAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Return));
    expandFullAction_->setObjectName(QStringLiteral("expandFullAction"));
    cancelAction_ = explore->addAction(tr("&Cancel Expansion"), this, &MainWindow::cancelExpansion);
    cancelAction_->setShortcut(QKeySequence(Qt::Key_Escape));
    explore->addSeparator();
    restartAction_ = explore->addAction(tr("&New Tree"), this, [this] {
        confirmRebuild(explorer_->spec(), tr("Start a new tree?"));
    });
    restartAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_N));

    QMenu* view = menuBar()->addMenu(tr("&View"));
    createViewActions(view);
    view->addSeparator();
    for (QDockWidget* d : {treeDock_, paramsDock_, editorDock_, logDock_, chartDock_})
        view->addAction(d->toggleViewAction());

    // The way in: what a first-time user needs, on a toolbar, each with a tip.
    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName(QStringLiteral("mainToolBar"));
    open->setStatusTip(tr("Open a scene file or an OMPL.app problem"));
    expandAction_->setStatusTip(
        tr("Find the minima of the next level below the selected node (the root: level 1)"));
    expandFullAction_->setStatusTip(
        tr("Expand the selected node (the root if none), then its "
           "cheapest new minimum, level by level to the full problem"));
    cancelAction_->setStatusTip(tr("Stop the running expansion; the minima found so far stay"));
    playAction_->setStatusTip(tr("Play or pause the selected minimum's motion"));
    shot->setStatusTip(tr("Save the 3D view as a PNG image"));
    recordAction_->setStatusTip(
        tr("Record the selected minimum playing, start to goal, as an MP4 video or a GIF"));
    for (QAction* a :
         {open, expandAction_, expandFullAction_, cancelAction_, playAction_, shot, recordAction_})
        bar->addAction(a);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* manual = help->addAction(tr("&Manual"), this, &MainWindow::showManual);
    manual->setObjectName(QStringLiteral("manualAction"));
    manual->setShortcut(QKeySequence(Qt::Key_F1));
    manual->setStatusTip(tr("How to explore, and every shortcut"));
    help->addAction(tr("&About"), this, [this] {
        QMessageBox::about(this, tr("About Motion Explorer"),
                           tr("<b>Motion Explorer</b> %1<p>Explores the local minima of "
                              "multi-robot motion planning problems over fiber-bundle "
                              "sequences.</p>")
                               .arg(QStringLiteral(MEX_VERSION)));
    });
}

namespace {
/// Rows "menu > action | keys" for every action with a shortcut under \p menu.
void shortcutRows(const QMenu* menu, const QString& path, QString& rows) {
    for (QAction* a : menu->actions()) {
        const QString name = QString(a->text()).remove('&');
        if (a->menu())
            shortcutRows(a->menu(), path + " > " + name, rows);
        else if (!a->shortcut().isEmpty()) {
            QStringList keys;
            for (const QKeySequence& k : a->shortcuts())
                keys << k.toString(QKeySequence::NativeText).toHtmlEscaped();
            rows += QStringLiteral("<tr><td>%1 &gt; %2</td><td><b>%3</b></td></tr>")
                        .arg(path, name.toHtmlEscaped(), keys.join(", "));
        }
    }
}
}  // namespace

void MainWindow::showManual() {
    QString rows;
    for (QAction* a : menuBar()->actions())
        if (a->menu())
            shortcutRows(a->menu(), QString(a->text()).remove('&'), rows);
    const QString html =
        tr("<h2>Motion Explorer</h2>"
           "<p>The explorer finds the <i>local minima</i> of a multi-robot motion planning "
           "problem, level by level of a <i>fiber-bundle sequence</i>: simpler versions of the "
           "problem (fewer robots, robots as spheres, fewer links) whose minima guide the next.</p>"
           "<h3>First steps</h3><ol>"
           "<li>Open a scene (File &gt; Open, or drop a .yaml or OMPL.app .cfg file on the "
           "window).</li>"
           "<li>Select the root in <b>Local minima</b> and press Enter (or Expand on the "
           "toolbar): the minima of level 1 appear as they are found.</li>"
           "<li>Click a minimum: the view draws its path as a ribbon, each robot's in its "
           "colour, and its siblings thinner; Space plays it. Expand it to find the minima of "
           "the next level that project onto it; the last level is the full problem.</li>"
           "<li>Ctrl-click more minima of the same level to compare them with it: each is "
           "drawn in a colour of its own (its row in the tree shows it), its robots moving "
           "with the playback, and the <b>Compare</b> panel lists their costs and which robot "
           "moves differently from when on.</li>"
           "<li>Sort minima by clicking the tree's headers; Delete hides one (Edit &gt; Undo "
           "shows it again).</li>"
           "<li>Change the sequence in <b>Fiber bundles</b> (Suggest... proposes and ranks "
           "sequences), Apply to explore with it, Save to write it into the scene file; "
           "Delete removes one. The explored sequence is marked in the list.</li>"
           "<li>Save the session (File &gt; Save Session) to come back to the same tree.</li>"
           "</ol><p>The mouse: left drag orbits, middle drag or Shift+left pans, the wheel "
           "zooms (turned away from you, closer). On a ribbon the pointer names its minimum; "
           "a click selects it, Ctrl+click compares it.</p><h3>Shortcuts</h3><table "
           "cellpadding=\"3\">%1</table>")
            .arg(rows);
    auto* dialog = new QDialog(this);
    dialog->setObjectName(QStringLiteral("manualDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(tr("Motion Explorer Manual"));
    auto* text = new QTextBrowser(dialog);
    text->setObjectName(QStringLiteral("manualText"));
    text->setHtml(html);
    auto* layout = new QVBoxLayout(dialog);
    layout->addWidget(text);
    dialog->resize(620, 640);
    dialog->show();
}

void MainWindow::createViewActions(QMenu* menu) {
    QAction* fit = menu->addAction(tr("&Fit to Workspace"), view_, &SceneView::fitCamera);
    fit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    // Presets along the axes, on the keys CAD tools put them (7 top, 8 front, 9 side).
    const std::pair<QString, SceneView::ViewPreset> presets[] = {
        {tr("&Top View"), SceneView::ViewPreset::Top},
        {tr("F&ront View"), SceneView::ViewPreset::Front},
        {tr("&Side View"), SceneView::ViewPreset::Side}};
    int key = Qt::Key_7;
    for (const auto& [text, preset] : presets) {
        QAction* a = menu->addAction(text, view_, [this, p = preset] { view_->viewFrom(p); });
        a->setObjectName(QStringLiteral("viewPreset%1Action").arg(key - Qt::Key_7));
        a->setShortcut(QKeySequence(Qt::CTRL | key++));
    }
    playAction_ = menu->addAction(tr("&Play / Pause"), playback_, &PlaybackBar::togglePlay);
    playAction_->setShortcut(QKeySequence(Qt::Key_Space));
    menu->addSeparator();
    QSettings settings;
    auto toggle = [&](const QString& text, const QString& key, bool on, const QKeySequence& keys,
                      auto apply) {
        QAction* a = menu->addAction(text);
        a->setObjectName(key + QStringLiteral("Action"));
        a->setCheckable(true);
        a->setShortcut(keys);
        const bool value = settings.value("view/" + key, on).toBool();
        a->setChecked(value);
        apply(value);
        connect(a, &QAction::toggled, this, [this, key, apply](bool v) {
            apply(v);
            QSettings().setValue("view/" + key, v);
            view_->update();
        });
    };
    toggle(tr("Selected &Ribbon"), "ribbon", true, QKeySequence(Qt::CTRL | Qt::Key_1),
           [this](bool v) { overlay_->setRibbonVisible(v); });
    toggle(tr("&Sibling Ribbons"), "siblings", true, QKeySequence(Qt::CTRL | Qt::Key_2),
           [this](bool v) { overlay_->setSiblingsVisible(v); });
    toggle(tr("Road&map"), "roadmap", false, QKeySequence(Qt::CTRL | Qt::Key_3),
           [this](bool v) { overlay_->setRoadmapVisible(v); });
    toggle(tr("Start and &Goal"), "ghosts", true, QKeySequence(Qt::CTRL | Qt::Key_4),
           [this](bool v) { view_->builder().setGhostsVisible(v); });
    toggle(tr("Ground &Grid"), "grid", true, QKeySequence(Qt::CTRL | Qt::Key_5),
           [this](bool v) { view_->builder().setGridVisible(v); });
    toggle(tr("&Orthographic"), "orthographic", false, QKeySequence(Qt::CTRL | Qt::Key_6),
           [this](bool v) { view_->setOrthographic(v); });
    toggle(tr("Robot &Labels"), "labels", true, QKeySequence(Qt::CTRL | Qt::Key_L),
           [this](bool v) { view_->builder().setLabelsVisible(v); });
    legend_ = new ViewLegend(view_);
    toggle(tr("L&egend"), "legend", true, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L),
           [this](bool v) { legend_->setWanted(v); });
}

void MainWindow::onMinimaHidden() {
    int keep = selected_;
    while (keep > 0 && model_->isHiddenOrUnderHidden(keep))
        keep = model_->record(keep).parent;
    if (keep != selected_)
        treeView_->selectId(keep);
    else
        selectMinimum(selected_);  // its siblings drawn again without the hidden ones
}

}  // namespace mex
