#include "SessionController.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <QTimer>

#include "ExplorationController.h"
#include "ExplorerWorker.h"
#include "MinimaTreeModel.h"
#include "io/SceneWriter.h"
#include "scene/Diagnostics.h"

namespace mex {

namespace {
std::string encoded(const QString& path) {
    return QFile::encodeName(path).toStdString();
}
}  // namespace

SessionController::SessionController(ExplorationController* exploration,
                                     const MinimaTreeModel* tree, QObject* parent)
    : QObject(parent), exploration_(exploration), tree_(tree), autosaveTimer_(new QTimer(this)) {
    autosaveTimer_->setInterval(30000);
    connect(autosaveTimer_, &QTimer::timeout, this, &SessionController::autosave);
    // Only a running expansion changes the tree between new minima.
    connect(exploration_, &ExplorationController::expansionStarted, autosaveTimer_,
            QOverload<>::of(&QTimer::start));
    connect(exploration_, &ExplorationController::expansionFinished, autosaveTimer_, &QTimer::stop);
}

bool SessionController::current(Session* out, QString* error) {
    const auto& bundle = exploration_->bundle();
    if (!bundle) {
        if (error)
            *error = tr("no scene is open");
        return false;
    }
    const ViewState view = viewState_ ? viewState_() : ViewState();
    Session s;
    if (!exploration_->isBusy()) {
        // Idle: the explorer's own tree, read on its thread.
        if (!exploration_->worker()->session(&s, error))
            return false;
    } else {
        // An expansion runs: the explorer must not be touched; the window's
        // snapshot of the tree holds every minimum reported so far.
        for (int id = 0; id < tree_->nodeCount(); ++id)
            s.nodes.push_back(nodeOf(tree_->record(id)));
    }
    // What the form shows is what the next expansion uses.
    s.params = exploration_->requestParams(view.form);
    // The scene as it was opened: a file edited since must show as changed.
    s.scenePath = encoded(exploration_->scenePath());
    s.sceneHash = exploration_->sceneHash().toStdString();
    s.bundle = bundle->name();
    std::string ignored;  // the bundle explored always writes
    s.bundleYaml = bundlesToYaml({exploration_->spec()}, exploration_->scene(), &ignored);
    s.selected = view.selected;
    s.camera = view.camera;
    *out = std::move(s);
    return true;
}

bool SessionController::write(const QString& path, QString* error) {
    Session s;
    if (!current(&s, error))
        return false;
    std::string why;
    if (!saveSession(s, encoded(path), &why)) {
        if (error)
            *error = QString::fromStdString(why);
        return false;
    }
    emit message(tr("Saved session %1 (%2 minima)").arg(path).arg(s.nodes.size() - 1));
    return true;
}

bool SessionController::open(const QString& path, QString* messages) {
    Session s;
    try {
        s = loadSession(encoded(path));
    } catch (const LoadError& e) {
        *messages = QString::fromStdString(e.diagnostics().format());
        return false;
    } catch (const std::exception& e) {
        *messages = path + ": error: " + QString::fromStdString(e.what());
        return false;
    }
    return restore(std::move(s), path, messages);
}

bool SessionController::restore(Session s, const QString& source, QString* messages) {
    auto fail = [&](const QString& why) {
        *messages = source + ": error: " + why;
        return false;
    };
    messages->clear();
    if (exploration_->isBusy())
        return fail(tr("an expansion is running; cancel it (Esc) first"));
    const QString scenePath = QString::fromStdString(sessionScenePath(s, encoded(source)));
    if (!QFileInfo(scenePath).isFile())
        return fail(tr("its scene file %1 does not exist").arg(scenePath));

    const std::string hash = fileHash(encoded(scenePath));
    if (!s.sceneHash.empty() && hash != s.sceneHash) {
        const int minima = static_cast<int>(s.nodes.size()) - 1;
        const QString warning =
            tr("The scene file %1 changed since the session was saved: its content differs.")
                .arg(scenePath);
        emit message(warning);
        SceneChangedChoice choice = choice_;
        if (choice == SceneChangedChoice::Ask)
            choice = ask_ ? ask_(warning, minima) : SceneChangedChoice::Cancel;
        if (choice == SceneChangedChoice::Cancel) {
            emit message(tr("Session %1 not opened.").arg(source));
            return false;
        }
        if (choice == SceneChangedChoice::Fresh) {
            s.nodes.resize(1);
            s.selected = 0;
            emit message(tr("Starting a fresh tree; the %1 old minima are dropped.").arg(minima));
        }
    }
    s.sceneHash.clear();  // asked above: no second warning
    return exploration_->openSession(s, source, messages);
}

QString SessionController::recoveryPath() {
    QString dir = qEnvironmentVariable("MEX_RECOVERY_DIR");
    if (dir.isEmpty())
        dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return QDir(dir).filePath(QStringLiteral("recovery.session.json"));
}

void SessionController::setAutosaveInterval(int ms) {
    autosaveTimer_->setInterval(ms);
}

bool SessionController::autosave() {
    Session s;
    if (!current(&s, nullptr))
        return false;
    const QString file = recoveryPath();
    QDir().mkpath(QFileInfo(file).absolutePath());
    std::string why;
    if (!saveSession(s, encoded(file), &why)) {
        // Once per run of failures, not after every minimum.
        if (!autosaveFailed_)
            emit message(tr("Cannot write the recovery file: %1").arg(QString::fromStdString(why)));
        autosaveFailed_ = true;
        return false;
    }
    autosaveFailed_ = false;
    return true;
}

void SessionController::discardRecovery() {
    QFile::remove(recoveryPath());
}

}  // namespace mex
