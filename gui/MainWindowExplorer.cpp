// MainWindow, part two: the exploration as shown — the controller's signals, selection
// and playback (the exports are in MainWindowExport.cpp).
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QStatusBar>

#include "ConvergenceChart.h"
#include "ExplorerWorker.h"
#include "FiberBundleEditor.h"
#include "MainWindow.h"
#include "MinimaTreeModel.h"
#include "MinimaTreeView.h"
#include "ParameterPanel.h"
#include "PlaybackBar.h"
#include "SceneView.h"

namespace mex {

namespace {
QString phaseText(const std::string& phase) {
    return phase.empty() ? QStringLiteral("working") : QString::fromStdString(phase);
}
}  // namespace

void MainWindow::connectControllers() {
    // A scene is opened only once the 3D view could build it.
    explorer_->setSceneShower(
        [this](const Scene& scene, std::string* error) { return view_->setScene(scene, error); });
    connect(explorer_, &ExplorationController::message, this, &MainWindow::appendLog);
    connect(explorer_, &ExplorationController::sceneOpened, this, &MainWindow::onSceneOpened);
    connect(explorer_, &ExplorationController::treeReset, this, &MainWindow::onTreeReset);
    connect(explorer_, &ExplorationController::expansionStarted, this, &MainWindow::onStarted);
    connect(explorer_, &ExplorationController::progress, this, &MainWindow::onProgress);
    connect(explorer_, &ExplorationController::minimumFound, this, &MainWindow::onMinimum);
    connect(explorer_, &ExplorationController::nodeUpdated, this, &MainWindow::onNodeUpdated);
    connect(explorer_, &ExplorationController::roadmapGrown, this, &MainWindow::onRoadmap);
    connect(explorer_, &ExplorationController::expansionFinished, this, &MainWindow::onFinished);
    connect(explorer_, &ExplorationController::refused, this, [this](const QString& why) {
        statusBar()->showMessage(why, 5000);
        appendLog(why);
    });
    connect(treeView_, &MinimaTreeView::selectedChanged, this, &MainWindow::selectMinimum);
    connectPicking();  // the tree's selection set, and the view's pointer
    connect(treeView_, &MinimaTreeView::expandRequested, this, &MainWindow::expandNode);
    connect(treeView_, &MinimaTreeView::exportPathRequested, this, &MainWindow::exportPathDialog);
    connect(playback_, &PlaybackBar::positionChanged, this, &MainWindow::onPlayback);
    connect(params_, &ParameterPanel::bundleChanged, this, [this](int index) {
        const std::vector<BundleSpec>& bundles = scene().bundles;  // none without a scene
        if (index >= 0 && index < static_cast<int>(bundles.size()))
            confirmRebuild(bundles[index], tr("Explore another bundle?"));
    });
    connect(params_, &ParameterPanel::resolutionChanged, this, [this] {
        confirmRebuild(explorer_->spec(), tr("Change the motion check resolution?"));
    });
    connect(editor_, &FiberBundleEditor::applyRequested, this, [this](const BundleSpec& spec) {
        confirmRebuild(
            spec, tr("Explore the edited bundle '%1'?").arg(QString::fromStdString(spec.name)));
    });
}

void MainWindow::confirmRebuild(const BundleSpec& spec, const QString& why) {
    if (!explorer_->isOpen())
        return;
    if (model_->nodeCount() > 1 || explorer_->isBusy()) {
        const auto answer = QMessageBox::question(
            this, tr("Clear the Tree?"),
            why + "\n" +
                tr("The %1 minima found so far will be cleared.").arg(model_->minimaCount()),
            QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Yes);
        if (answer != QMessageBox::Yes) {
            // Show what is still explored.
            params_->setParams(explorationParams());
            showBundleInForm(explorer_->spec().name);
            return;
        }
    }
    explorer_->rebuild(spec, params_->params());  // the form's numbers, its resolution included
}

void MainWindow::showBundleInForm(const std::string& name) {
    const std::vector<BundleSpec>& bundles = scene().bundles;
    for (size_t i = 0; i < bundles.size(); ++i)
        if (bundles[i].name == name)
            params_->setBundleIndex(static_cast<int>(i));
}

void MainWindow::onTreeReset() {
    clearExploration();
    treeView_->selectId(0);
    editor_->setExplored(explorer_->spec());
    QStringList levels;
    for (const Level& l : bundle()->levels())
        levels << QString::fromStdString(l.describe(scene()));
    appendLog(
        tr("Bundle '%1': %2").arg(QString::fromStdString(bundle()->name()), levels.join(" → ")));
    view_->update();
    updateActions();
}

void MainWindow::clearExploration() {
    setTreeSaved(true);  // an empty tree has nothing to lose
    roadmaps_.clear();
    played_ = PathInterpolator();
    playback_->setTrack(0.0);
    overlay_->clear();
    chart_->clear();
    model_->reset(rootLabel());
}

QString MainWindow::rootLabel() const {
    const int levelCount = bundle()->size();
    const QString levelsText = levelCount == 1 ? tr("1 level") : tr("%1 levels").arg(levelCount);
    return tr("root — %1, %2").arg(QString::fromStdString(bundle()->name()), levelsText);
}

ExplorerParams MainWindow::explorationParams() const {
    return explorer_->requestParams(params_->params());
}

bool MainWindow::expandNode(int id) {
    if (!model_->hasNode(id)) {
        statusBar()->showMessage(tr("Select a node to expand."), 5000);
        return false;
    }
    if (!explorer_->expand(id, params_->params()))
        return false;
    updateActions();
    return true;
}

void MainWindow::cancelExpansion() {
    toFull_ = false;
    if (!explorer_->isBusy())
        return;
    explorer_->cancel();
    progressLabel_->setText(tr("Cancelling..."));
}

void MainWindow::onStarted(int id) {
    model_->setExpanding(id);
    const int level = model_->record(id).level + 1;
    const auto& explored = bundle();
    QString what = tr("Expanding %1").arg(model_->name(id));
    if (explored && level < explored->size())
        what += tr(" on level %1 (%2)")
                    .arg(level + 1)
                    .arg(QString::fromStdString(explored->levels()[level].describe(scene())));
    appendLog(what);
    if (explored && level < explored->size())
        chart_->beginExpansion(level, explored->levels()[level].dof());
    progressLabel_->setText(what + "...");
    progressBar_->setValue(0);
    updateActions();
}

void MainWindow::onProgress(const ExplorerProgress& p) {
    QString budget;
    double fraction = 0.0;
    if (p.sampleBudget > 0) {
        budget = tr("%1 / %2 samples").arg(p.samples).arg(p.sampleBudget);
        fraction = static_cast<double>(p.samples) / p.sampleBudget;
    } else if (p.saturation > 0) {
        // The stopping rule: whichever of its ends is nearest fills the bar.
        budget = tr("%1 samples · quiet %2 / %3 · idle rounds %4 / %5")
                     .arg(p.samples)
                     .arg(p.quietSamples)
                     .arg(p.saturation)
                     .arg(p.idleRounds)
                     .arg(p.settleRounds);
        fraction = static_cast<double>(p.quietSamples) / p.saturation;
        if (p.settleRounds > 0)
            fraction = std::max(fraction, static_cast<double>(p.idleRounds) / p.settleRounds);
        if (p.sampleCap > 0)
            fraction = std::max(fraction, static_cast<double>(p.samples) / p.sampleCap);
        if (p.budget > 0)
            fraction = std::max(fraction, p.elapsed / p.budget);
    } else {
        budget = tr("%1 samples").arg(p.samples);
        fraction = p.budget > 0 ? p.elapsed / p.budget : 0.0;
    }
    const QString time = p.budget > 0
                             ? tr("%1 / %2 s").arg(p.elapsed, 0, 'f', 2).arg(p.budget, 0, 'f', 2)
                             : tr("%1 s").arg(p.elapsed, 0, 'f', 2);
    progressLabel_->setText(tr("%1 %2 · %3 · sparse graph %4 v / %5 e · %6 minima · %7")
                                .arg(model_->name(p.node), phaseText(p.phase), budget)
                                .arg(p.sparseVertices)
                                .arg(p.sparseEdges)
                                .arg(p.minima)
                                .arg(time));
    progressBar_->setValue(static_cast<int>(std::min(1.0, fraction) * 1000));
    chart_->setElapsed(p.elapsed);
}

void MainWindow::onMinimum(const MinimumRecord& record) {
    if (!model_->addMinimum(record))
        return;
    setTreeSaved(false);
    chart_->addMinimum(record.cost);
    appendLog(tr("  found %1: level %2, cost %3 at %4 s")
                  .arg(model_->name(record.id))
                  .arg(record.level + 1)
                  .arg(record.cost, 0, 'f', 4)
                  .arg(record.timeFound, 0, 'f', 3));
    // Siblings are drawn with the selection: refresh when one joins it.
    if (selected_ > 0 && model_->record(selected_).parent == record.parent)
        selectMinimum(selected_);
    autosave();
}

void MainWindow::onNodeUpdated(const MinimumRecord& record) {
    const bool newPath =
        model_->hasNode(record.id) && model_->record(record.id).path != record.path;
    if (!model_->updateRecord(record) || !newPath)
        return;
    // A shorter minimum of its class took the node's place.
    setTreeSaved(false);
    appendLog(
        tr("  shortened %1 to cost %2").arg(model_->name(record.id)).arg(record.cost, 0, 'f', 4));
    if (record.id == selected_ ||
        (selected_ > 0 && model_->record(selected_).parent == record.parent))
        selectMinimum(selected_);
    autosave();
}

void MainWindow::onRoadmap(const RoadmapSnapshot& roadmap) {
    roadmaps_[roadmap.node] = roadmap;
    showRoadmapOf(selected_);
}

void MainWindow::onFinished(int id, const ExpansionResult& result) {
    model_->setExpanding(-1);
    // Minima reported as found whose paths then met a sibling's class.
    for (const ExpansionResult::Joined& j : result.joined) {
        const QString name = model_->name(j.id);
        const bool wasSelected = selected_ == j.id;
        if (!model_->takeOut(j.id, j.into))
            continue;
        setTreeSaved(false);
        appendLog(tr("  took out %1: shortened, it met the class of %2 (cost %3)")
                      .arg(name, model_->name(j.into))
                      .arg(model_->record(j.into).cost, 0, 'f', 4));
        if (wasSelected || (selected_ > 0 && model_->hasNode(selected_) &&
                            model_->record(selected_).parent == model_->record(j.into).parent))
            selectMinimum(wasSelected ? j.into : selected_);
    }
    const QString line =
        tr("%1: %2 — %3 new, %4 samples, %5 candidates, %6 s%7")
            .arg(model_->name(id), QString::fromLatin1(statusName(result.status)))
            .arg(result.added.size())
            .arg(result.samples)
            .arg(result.candidates)
            .arg(result.seconds, 0, 'f', 2)
            .arg(result.message.empty() ? QString()
                                        : " (" + QString::fromStdString(result.message) + ")");
    appendLog(line);
    chart_->endExpansion(result.seconds);
    progressLabel_->clear();
    statusBar()->showMessage(line, 8000);
    updateActions();
    // Show the first new minimum when the expanded node is still the one shown.
    if (!result.added.empty() && selected_ == id)
        treeView_->selectId(result.added.front());
    // Idle now: the recovery file gets the explorer's own tree.
    if (model_->nodeCount() > 1)
        autosave();
    continueToFull(id, result);
}

void MainWindow::selectMinimum(int id) {
    if (id >= 0 && treeView_->selectedId() != id) {
        treeView_->selectId(id);  // comes back here through selectedChanged
        return;
    }
    selected_ = model_->hasNode(id) ? id : -1;
    const bool playing = playback_->isPlaying();
    const double at = playback_->position();
    if (selected_ <= 0 || !bundle()) {
        played_ = PathInterpolator();
        playback_->setTrack(0.0);
        overlay_->clear();
    } else {
        const MinimumRecord& r = model_->record(selected_);
        const Level& level = bundle()->levels()[r.level];
        std::vector<std::string> names;
        const std::vector<Path> siblings = shownSiblings(selected_, &names);
        overlay_->showMinimum(level, r.path, siblings, names);
        played_ = PathInterpolator(scene(), level, r.path);
        playback_->setTrack(played_.durationHint(), played_.waypointFractions());
        // Same place along the path, so flipping between siblings compares them.
        playback_->setPosition(at);
        if (playing)
            playback_->play();
    }
    showRoadmapOf(selected_);
    updateComparison();
    updateActions();
    view_->update();
}

void MainWindow::showRoadmapOf(int id) {
    // The roadmap a minimum was found in: the one its parent's expansion grew.
    const int owner = id > 0 ? model_->record(id).parent : 0;
    const auto it = roadmaps_.find(owner);
    const auto& explored = bundle();
    if (!explored || it == roadmaps_.end() || it->second.level >= explored->size()) {
        overlay_->setRoadmap(Level(), RoadmapSnapshot());
    } else {
        overlay_->setRoadmap(explored->levels()[it->second.level], it->second);
    }
    view_->update();
}

void MainWindow::onPlayback(double fraction) {
    if (played_.empty())
        return;
    view_->builder().setConfiguration(played_.at(fraction));
    overlay_->setMoment(fraction);
    view_->update();
}

}  // namespace mex
