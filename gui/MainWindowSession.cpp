// MainWindow, part three: sessions (save, open, a changed scene file) and
// the recovery file written while exploring.
#include <algorithm>

#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>

#include <osgGA/TrackballManipulator>

#include "ConvergenceChart.h"
#include "ExplorerWorker.h"
#include "FiberBundleEditor.h"
#include "MainWindow.h"
#include "MinimaTreeModel.h"
#include "MinimaTreeView.h"
#include "ParameterPanel.h"
#include "PlaybackBar.h"
#include "SceneView.h"
#include "io/SceneFileEdit.h"
#include "io/Session.h"
#include "scene/SceneLoader.h"

namespace mex {

namespace {
std::string encoded(const QString& path) {
    return QFile::encodeName(path).toStdString();
}
}  // namespace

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

bool MainWindow::currentSession(Session* out, QString* error) {
    if (!bundle_) {
        if (error)
            *error = tr("no scene is open");
        return false;
    }
    Session s;
    if (!worker_->isBusy()) {
        // Idle: the explorer's own tree, read on its thread.
        if (!worker_->session(&s, error))
            return false;
        s.params = explorationParams();  // what the form shows is what the next expansion uses
    } else {
        // An expansion runs: the explorer must not be touched; the window's
        // snapshot of the tree holds every minimum reported so far.
        s.params = explorationParams();
        for (int id = 0; id < model_->nodeCount(); ++id)
            s.nodes.push_back(nodeOf(model_->record(id)));
    }
    // The scene as it was opened: a file edited since must show as changed.
    s.scenePath = encoded(path_);
    s.sceneHash = sceneHash_.toStdString();
    s.bundle = bundle_->name();
    std::string ignored;  // the bundle explored always writes
    s.bundleYaml = bundlesToYaml({spec_}, scene_, &ignored);
    s.selected = selected_;
    s.camera = camera();
    *out = std::move(s);
    return true;
}

bool MainWindow::writeSession(const QString& path, QString* error) {
    Session s;
    if (!currentSession(&s, error))
        return false;
    std::string why;
    if (!saveSession(s, encoded(path), &why)) {
        if (error)
            *error = QString::fromStdString(why);
        return false;
    }
    appendLog(tr("Saved session %1 (%2 minima)").arg(path).arg(s.nodes.size() - 1));
    return true;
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
    Session s;
    try {
        s = loadSession(encoded(absolute));
    } catch (const LoadError& e) {
        showSessionError(absolute, QString::fromStdString(e.diagnostics().format()));
        return false;
    } catch (const std::exception& e) {
        showSessionError(absolute, absolute + ": error: " + QString::fromStdString(e.what()));
        return false;
    }
    return restoreSession(std::move(s), absolute);
}

bool MainWindow::restoreSession(Session s, const QString& source) {
    auto fail = [&](const QString& why) {
        showSessionError(source, source + ": error: " + why);
        return false;
    };
    if (worker_->isBusy())
        return fail(tr("an expansion is running; cancel it (Esc) first"));
    const QString scenePath =
        QString::fromStdString(sessionScenePath(s, encoded(QFileInfo(source).absoluteFilePath())));
    if (!QFileInfo(scenePath).isFile())
        return fail(tr("its scene file %1 does not exist").arg(scenePath));

    const std::string hash = fileHash(encoded(scenePath));
    if (!s.sceneHash.empty() && hash != s.sceneHash) {
        const int minima = static_cast<int>(s.nodes.size()) - 1;
        const QString warning =
            tr("The scene file %1 changed since the session was saved: its content differs.")
                .arg(scenePath);
        appendLog(warning);
        SceneChangedChoice choice = sceneChangedChoice_;
        if (choice == SceneChangedChoice::Ask) {
            QMessageBox box(QMessageBox::Warning, tr("Scene Changed"), warning, QMessageBox::Cancel,
                            this);
            box.setObjectName(QStringLiteral("sceneChangedBox"));
            box.setInformativeText(
                tr("Keep the %1 minima found before? They are checked against the scene as it "
                   "is now; those that collide are marked invalid. Or start a fresh tree.")
                    .arg(minima));
            QPushButton* keep = box.addButton(tr("Keep Old Minima"), QMessageBox::AcceptRole);
            QPushButton* fresh = box.addButton(tr("Start Fresh"), QMessageBox::DestructiveRole);
            box.setDefaultButton(keep);
            box.exec();
            choice = box.clickedButton() == keep    ? SceneChangedChoice::Keep
                     : box.clickedButton() == fresh ? SceneChangedChoice::Fresh
                                                    : SceneChangedChoice::Cancel;
        }
        if (choice == SceneChangedChoice::Cancel) {
            appendLog(tr("Session %1 not opened.").arg(source));
            return false;
        }
        if (choice == SceneChangedChoice::Fresh) {
            s.nodes.resize(1);
            s.selected = 0;
            appendLog(tr("Starting a fresh tree; the %1 old minima are dropped.").arg(minima));
        }
    }

    s.sceneHash.clear();  // asked above: no second warning
    Diagnostics diagnostics;
    Exploration exploration;
    if (!mex::openSession(s, encoded(source), &exploration, diagnostics)) {
        showSessionError(source, QString::fromStdString(diagnostics.format()));
        return false;
    }
    Scene scene = *exploration.scene;
    auto shared = exploration.scene;
    const BundleSpec& spec = exploration.spec;
    const SessionBundleSource specSource = exploration.bundleSource;
    std::shared_ptr<const FiberBundle> bundle = exploration.bundle;
    int bundleIndex = -1;
    for (size_t i = 0; i < scene.bundles.size(); ++i)
        if (specSource == SessionBundleSource::Scene && scene.bundles[i].name == spec.name)
            bundleIndex = static_cast<int>(i);

    std::string viewError;
    if (!view_->setScene(scene, &viewError)) {
        if (!path_.isEmpty())
            view_->setScene(scene_);
        return fail(QString::fromStdString(viewError));
    }
    std::vector<MinimumRecord> records;
    int invalid = 0;
    QString why;
    if (!worker_->restore(shared, bundle, s.params, std::move(s.nodes), &records, &invalid, &why)) {
        // The explorer kept the old tree; so does the view.
        view_->setScene(path_.isEmpty() ? Scene() : scene_);
        return fail(tr("its tree does not fit the scene: %1").arg(why));
    }

    // Everything fits: show it.
    scene_ = std::move(scene);
    shared_ = std::move(shared);
    path_ = scenePath;
    sceneHash_ = QString::fromStdString(scene_.contentHash);
    bundle_ = std::move(bundle);
    spec_ = spec;
    resolution_ = s.params.resolution;
    const QString warnings = QString::fromStdString(diagnostics.format());
    if (!warnings.isEmpty())
        appendLog(warnings);
    addRecent(path_);
    params_->setScene(scene_);
    params_->setParams(s.params);
    if (bundleIndex >= 0)
        params_->setBundleIndex(bundleIndex);
    if (specSource == SessionBundleSource::Session) {
        // The editor shows the session's bundle in place of (or next to) the
        // scene's, ready to be saved into the scene file from there.
        Scene shown = scene_;
        auto same = std::find_if(shown.bundles.begin(), shown.bundles.end(),
                                 [&](const BundleSpec& b) { return b.name == spec.name; });
        if (same != shown.bundles.end())
            *same = spec;
        else
            shown.bundles.push_back(spec);
        editor_->setScene(shown, path_);
        editor_->selectBundleNamed(spec.name);
        appendLog(tr("Bundle '%1' comes from the session: the scene file does not hold it with "
                     "these levels (save it from Fiber Bundles to keep it there).")
                      .arg(QString::fromStdString(spec.name)));
    } else {
        editor_->setScene(scene_, path_);
    }
    clearExploration();
    for (size_t i = 1; i < records.size(); ++i)
        model_->addMinimum(records[i]);
    treeView_->expandAll();
    selected_ = -1;
    treeView_->selectId(s.selected >= 0 ? s.selected : 0);
    setCamera(s.camera);
    appendLog(tr("Opened session %1: '%2', bundle '%3', %4 minima")
                  .arg(source, QString::fromStdString(scene_.name),
                       QString::fromStdString(bundle_->name()))
                  .arg(model_->nodeCount() - 1));
    if (invalid > 0)
        appendLog(tr("%1 of the minima collide in the scene as it is now; they are marked invalid.")
                      .arg(invalid));
    updateTitleAndStatus();
    view_->update();
    return true;
}

QString MainWindow::recoveryPath() {
    QString dir = qEnvironmentVariable("MEX_RECOVERY_DIR");
    if (dir.isEmpty())
        dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return QDir(dir).filePath(QStringLiteral("recovery.session.json"));
}

void MainWindow::setAutosaveInterval(int ms) {
    autosaveTimer_->setInterval(ms);
}

bool MainWindow::autosave() {
    Session s;
    if (!currentSession(&s, nullptr))
        return false;
    const QString file = recoveryPath();
    QDir().mkpath(QFileInfo(file).absolutePath());
    std::string why;
    if (!saveSession(s, encoded(file), &why)) {
        // Once per run of failures, not after every minimum.
        if (!autosaveFailed_)
            appendLog(tr("Cannot write the recovery file: %1").arg(QString::fromStdString(why)));
        autosaveFailed_ = true;
        return false;
    }
    autosaveFailed_ = false;
    return true;
}

void MainWindow::discardRecovery() {
    QFile::remove(recoveryPath());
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
        discardRecovery();
        appendLog(tr("Discarded the recovery file %1").arg(file));
        return false;
    }
    appendLog(tr("Restoring the last exploration from %1").arg(file));
    return openSession(file);
}

void MainWindow::saveSessionDialog() {
    QSettings settings;
    const QString dir = settings.value(QStringLiteral("files/sessionDir")).toString();
    const QString name = QFileInfo(path_).baseName() + ".session.json";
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
    QSettings settings;
    const QString file = QFileDialog::getOpenFileName(
        this, tr("Open Session"), settings.value(QStringLiteral("files/sessionDir")).toString(),
        tr("Sessions (*.session.json *.json);;All files (*)"));
    if (file.isEmpty())
        return;
    settings.setValue(QStringLiteral("files/sessionDir"), QFileInfo(file).absolutePath());
    openSession(file);
}

}  // namespace mex
