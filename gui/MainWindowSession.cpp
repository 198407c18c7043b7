// MainWindow, part three: what the window shows of sessions (SessionController
// reads and writes them): the camera, a restored tree, the changed-scene
// question, the recovery offer and the session dialogs.
#include <algorithm>

#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>

#include <osgGA/TrackballManipulator>

#include "ConvergenceChart.h"
#include "FiberBundleEditor.h"
#include "MainWindow.h"
#include "MinimaTreeModel.h"
#include "MinimaTreeView.h"
#include "ParameterPanel.h"
#include "SceneView.h"
#include "io/JsonExport.h"
#include "io/SceneWriter.h"

namespace mex {

std::vector<double> MainWindow::camera() const {
    osg::Vec3d eye, centre, up;
    view_->manipulator()->getTransformation(eye, centre, up);
    return {eye.x(), eye.y(), eye.z(), centre.x(), centre.y(), centre.z(), up.x(), up.y(), up.z()};
}

void MainWindow::setCamera(const std::vector<double>& c) {
    if (c.size() != 9)
        return;
    view_->manipulator()->setTransformation(
        osg::Vec3d(c[0], c[1], c[2]), osg::Vec3d(c[3], c[4], c[5]), osg::Vec3d(c[6], c[7], c[8]));
    view_->update();
}

void MainWindow::connectSessions() {
    // The title's [*] follows the bundle editor's unsaved edits too.
    connect(editor_->undoStack(), &QUndoStack::cleanChanged, this,
            [this] { setWindowModified(hasUnsavedWork()); });
    sessions_->setViewState([this] {
        return SessionController::ViewState{params_->params(), selected_, camera()};
    });
    sessions_->setSceneChangedQuestion(
        [this](const QString& warning, int minima) { return askSceneChanged(warning, minima); });
    connect(sessions_, &SessionController::message, this, &MainWindow::appendLog);
    connect(explorer_, &ExplorationController::sessionOpened, this, &MainWindow::onSessionOpened);
}

void MainWindow::showSessionError(const QString& path, const QString& messages) {
    appendLog(tr("Could not open session %1:").arg(path));
    appendLog(messages);
    statusBar()->showMessage(tr("Could not open session %1").arg(QFileInfo(path).fileName()),
                             10000);
    showError(tr("Cannot Open Session"), QStringLiteral("sessionErrorBox"),
              tr("The session %1 could not be opened; the open scene and tree stay.")
                  .arg(QFileInfo(path).fileName()),
              messages);
}

bool MainWindow::openSession(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QString messages;
    // On success the controller's sessionOpened() shows it.
    if (sessions_->open(absolute, &messages))
        return true;
    if (!messages.isEmpty())  // empty: the user declined
        showSessionError(absolute, messages);
    return false;
}

MainWindow::SceneChangedChoice MainWindow::askSceneChanged(const QString& warning, int minima) {
    QMessageBox box(QMessageBox::Warning, tr("Scene Changed"), warning, QMessageBox::Cancel, this);
    box.setObjectName(QStringLiteral("sceneChangedBox"));
    box.setInformativeText(
        tr("Keep the %1 minima found before? They are checked against the scene as it "
           "is now; those that collide are marked invalid. Or start a fresh tree.")
            .arg(minima));
    QPushButton* keep = box.addButton(tr("Keep Old Minima"), QMessageBox::AcceptRole);
    QPushButton* fresh = box.addButton(tr("Start Fresh"), QMessageBox::DestructiveRole);
    box.setDefaultButton(keep);
    box.exec();
    return box.clickedButton() == keep    ? SceneChangedChoice::Keep
           : box.clickedButton() == fresh ? SceneChangedChoice::Fresh
                                          : SceneChangedChoice::Cancel;
}

void MainWindow::onSessionOpened(const Exploration& exploration, const QString& warnings,
                                 const std::vector<MinimumRecord>& records, int invalid) {
    if (!warnings.isEmpty())
        appendLog(warnings);
    addRecent(scenePath());
    params_->setScene(scene());
    params_->setParams(exploration.params);
    showSessionBundle(exploration);
    clearExploration();
    for (size_t i = 1; i < records.size(); ++i)
        model_->addMinimum(records[i]);
    chart_->restore(records);
    treeView_->expandAll();
    setTreeSaved(true);
    selected_ = -1;
    treeView_->selectId(exploration.selected >= 0 ? exploration.selected : 0);
    setCamera(exploration.camera);
    appendLog(tr("Opened session %1: '%2', bundle '%3', %4 minima")
                  .arg(QFile::decodeName(exploration.sessionPath.c_str()),
                       QString::fromStdString(scene().name),
                       QString::fromStdString(bundle()->name()))
                  .arg(model_->minimaCount()));
    if (invalid > 0)
        appendLog(tr("%1 of the minima collide in the scene as it is now; they are marked invalid.")
                      .arg(invalid));
    updateTitleAndStatus();
    view_->update();
}

void MainWindow::showSessionBundle(const Exploration& exploration) {
    const BundleSpec& spec = exploration.spec;
    if (exploration.bundleSource != SessionBundleSource::Session) {
        showBundleInForm(spec.name);
        editor_->setScene(scene(), scenePath());
        return;
    }
    // The editor shows the session's bundle in place of (or next to) the
    // scene's, ready to be saved into the scene file from there.
    Scene shown = scene();
    auto same = std::find_if(shown.bundles.begin(), shown.bundles.end(),
                             [&](const BundleSpec& b) { return b.name == spec.name; });
    if (same != shown.bundles.end())
        *same = spec;
    else
        shown.bundles.push_back(spec);
    editor_->setScene(shown, scenePath());
    editor_->selectBundleNamed(spec.name);
    appendLog(tr("Bundle '%1' comes from the session: the scene file does not hold it with "
                 "these levels (save it from Fiber Bundles to keep it there).")
                  .arg(QString::fromStdString(spec.name)));
}

bool MainWindow::offerRecovery() {
    const QString file = recoveryPath();
    if (!QFileInfo(file).isFile())
        return false;
    const QString answer = qEnvironmentVariable("MEX_RECOVERY_ANSWER").trimmed().toLower();
    bool restore = answer == QLatin1String("yes");
    if (answer != QLatin1String("yes") && answer != QLatin1String("no"))
        restore = QMessageBox::question(
                      this, tr("Restore the Last Exploration?"),
                      tr("Motion Explorer did not quit cleanly last time. Restore the "
                         "exploration it saved in %1?")
                          .arg(file),
                      QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
    if (!restore) {
        sessions_->discardRecovery();
        appendLog(tr("Discarded the recovery file %1").arg(file));
        return false;
    }
    appendLog(tr("Restoring the last exploration from %1").arg(file));
    return openSession(file);
}

bool MainWindow::writeSession(const QString& path, QString* error) {
    if (!sessions_->write(path, error))
        return false;
    setTreeSaved(true);
    return true;
}

bool MainWindow::hasUnsavedWork() const {
    return (treeUnsaved_ && model_->nodeCount() > 1) || !editor_->undoStack()->isClean();
}

void MainWindow::setTreeSaved(bool saved) {
    treeUnsaved_ = !saved;
    setWindowModified(hasUnsavedWork());
}

bool MainWindow::mayDiscardWork(const QString& action) {
    const int minima = model_->minimaCount();
    const bool tree = treeUnsaved_ && minima > 0;
    const bool edits = !editor_->undoStack()->isClean();
    if (!tree && !edits)
        return true;
    QStringList lost;
    if (tree)
        lost << tr("%n minima that no session holds", "", minima);
    if (edits)
        lost << tr("the bundle editor's edits, not saved to the scene file");
    const QString text = action + "\n\n" + tr("Unsaved: %1.").arg(lost.join(tr("; ")));
    UnsavedChoice choice = UnsavedChoice::Cancel;
    if (unsavedQuestion_) {
        choice = unsavedQuestion_(text);
    } else {
        QMessageBox box(QMessageBox::Warning, tr("Unsaved Work"), text, QMessageBox::Cancel, this);
        QAbstractButton* save =
            tree ? box.addButton(tr("Save Session..."), QMessageBox::AcceptRole) : nullptr;
        QAbstractButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
        box.setDefaultButton(QMessageBox::Cancel);
        box.exec();
        choice = box.clickedButton() == discard        ? UnsavedChoice::Discard
                 : save && box.clickedButton() == save ? UnsavedChoice::Save
                                                       : UnsavedChoice::Cancel;
    }
    if (choice == UnsavedChoice::Save) {
        saveSessionDialog();
        return !treeUnsaved_;  // went ahead only if the session was written
    }
    return choice == UnsavedChoice::Discard;
}

bool MainWindow::openSceneAsked(const QString& path) {
    if (!mayDiscardWork(tr("Open '%1'?").arg(QFileInfo(path).fileName())))
        return false;
    return openScene(path);
}

void MainWindow::saveSessionDialog() {
    QSettings settings;
    const QString dir = settings.value(QStringLiteral("files/sessionDir")).toString();
    const QString name = QFileInfo(scenePath()).baseName() + ".session.json";
    const QString file = QFileDialog::getSaveFileName(this, tr("Save Session"),
                                                      dir.isEmpty() ? name : dir + "/" + name,
                                                      tr("Sessions (*.session.json *.json)"));
    if (file.isEmpty())
        return;
    settings.setValue(QStringLiteral("files/sessionDir"), QFileInfo(file).absolutePath());
    QString error;
    if (!writeSession(file, &error))
        QMessageBox::warning(this, tr("Save Failed"), tr("Cannot save the session: %1").arg(error));
}

void MainWindow::openSessionDialog() {
    if (!mayDiscardWork(tr("Open a session?")))
        return;
    QSettings settings;
    const QString file = QFileDialog::getOpenFileName(
        this, tr("Open Session"), settings.value(QStringLiteral("files/sessionDir")).toString(),
        tr("Sessions (*.session.json *.json);;All files (*)"));
    if (file.isEmpty())
        return;
    settings.setValue(QStringLiteral("files/sessionDir"), QFileInfo(file).absolutePath());
    openSession(file);
}

bool MainWindow::saveSceneAs(const QString& path, QString* error) {
    std::string text, why;
    try {
        // Paths relative to the new file's folder, so that it moves with its meshes.
        text =
            sceneToYaml(scene(), QFile::encodeName(QFileInfo(path).absolutePath()).toStdString());
    } catch (const std::exception& e) {
        why = e.what();
    }
    if (text.empty() || !writeFileAtomically(QFile::encodeName(path).toStdString(), text, &why)) {
        if (error)
            *error = QString::fromStdString(why);
        return false;
    }
    addRecent(QFileInfo(path).absoluteFilePath());
    appendLog(tr("Saved the scene as %1; open it to give it fiber-bundle sequences").arg(path));
    return true;
}

void MainWindow::saveSceneAsDialog() {
    const QFileInfo current(scenePath());
    const QString file = QFileDialog::getSaveFileName(
        this, tr("Save As Scene"), current.absolutePath() + "/" + current.baseName() + ".yaml",
        tr("Scene files (*.yaml)"));
    QString error;
    if (!file.isEmpty() && !saveSceneAs(file, &error))
        QMessageBox::warning(this, tr("Save Failed"), tr("Cannot save the scene: %1").arg(error));
}

}  // namespace mex
