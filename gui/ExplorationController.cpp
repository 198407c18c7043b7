#include "ExplorationController.h"

#include <QFile>

#include "ExplorerWorker.h"

namespace mex {

namespace {
std::string encoded(const QString& path) {
    return QFile::encodeName(path).toStdString();
}
}  // namespace

ExplorationController::ExplorationController(QObject* parent)
    : QObject(parent), worker_(new ExplorerWorker(this)) {
    // The window hears the worker through this object alone: it never
    // needs to know which thread class runs the explorer.
    connect(worker_, &ExplorerWorker::started, this, &ExplorationController::expansionStarted);
    connect(worker_, &ExplorerWorker::progress, this, &ExplorationController::progress);
    connect(worker_, &ExplorerWorker::minimumFound, this, &ExplorationController::minimumFound);
    connect(worker_, &ExplorerWorker::nodeUpdated, this, &ExplorationController::nodeUpdated);
    connect(worker_, &ExplorerWorker::roadmapGrown, this, &ExplorationController::roadmapGrown);
    connect(worker_, &ExplorerWorker::finished, this, &ExplorationController::expansionFinished);
    connect(worker_, &ExplorerWorker::refused, this, &ExplorationController::refused);
}

// The worker, a child, cancels and joins its thread when deleted after this.
ExplorationController::~ExplorationController() = default;

bool ExplorationController::show(const Scene& scene, QString* error) {
    std::string why;
    if (!shower_ || shower_(scene, &why))
        return true;
    // The view already dropped the old graph; put the open scene back.
    if (isOpen())
        shower_(this->scene(), nullptr);
    *error = QString::fromStdString(why);
    return false;
}

void ExplorationController::adopt(const QString& scenePath, const Exploration& exploration) {
    path_ = scenePath;
    sceneHash_ = QString::fromStdString(exploration.scene->contentHash);
    spec_ = exploration.spec;
    resolution_ = exploration.params.resolution;
}

bool ExplorationController::openScene(const QString& path, QString* messages) {
    Diagnostics diagnostics;
    Exploration exploration;
    if (!mex::openScene(encoded(path), {}, &exploration, diagnostics)) {
        *messages = QString::fromStdString(diagnostics.format());
        return false;
    }
    if (!show(*exploration.scene, messages))
        return false;
    adopt(path, exploration);
    worker_->setExplorer(exploration.scene, exploration.bundle, exploration.params);
    emit sceneOpened(exploration, QString::fromStdString(diagnostics.format()));
    emit treeReset();
    return true;
}

bool ExplorationController::openSession(const Session& session, const QString& source,
                                        QString* messages) {
    Diagnostics diagnostics;
    Exploration exploration;
    if (!mex::openSession(session, encoded(source), &exploration, diagnostics)) {
        *messages = QString::fromStdString(diagnostics.format());
        return false;
    }
    auto fail = [&](const QString& why) {
        *messages = source + ": error: " + why;
        return false;
    };
    QString viewError;
    if (!show(*exploration.scene, &viewError))
        return fail(viewError);
    std::vector<MinimumRecord> records;
    int invalid = 0;
    QString why;
    if (!worker_->restore(exploration.scene, exploration.bundle, exploration.params,
                          exploration.nodes, &records, &invalid, &why)) {
        // The explorer kept the old tree; so does the view.
        if (shower_)
            shower_(scene(), nullptr);
        return fail(tr("its tree does not fit the scene: %1").arg(why));
    }
    adopt(QString::fromStdString(sessionScenePath(session, encoded(source))), exploration);
    emit sessionOpened(exploration, QString::fromStdString(diagnostics.format()), records, invalid);
    return true;
}

bool ExplorationController::rebuild(const BundleSpec& spec, const ExplorerParams& params) {
    if (!isOpen())
        return false;
    const std::shared_ptr<const Scene> scene = sharedScene();
    Diagnostics diagnostics;
    Exploration exploration;
    if (!openBundle(scene, spec, &exploration, diagnostics)) {
        emit message(tr("The bundle cannot be explored; using the full problem instead:"));
        emit message(QString::fromStdString(diagnostics.format()));
        Diagnostics full;
        if (!openBundle(scene, scene->fullBundle(), &exploration, full)) {
            emit message(QString::fromStdString(full.format()));
            return false;
        }
    }
    exploration.params = params;
    adopt(path_, exploration);
    worker_->setExplorer(exploration.scene, exploration.bundle, exploration.params);
    emit treeReset();
    return true;
}

ExplorerParams ExplorationController::requestParams(ExplorerParams form) const {
    form.resolution = resolution_;
    return form;
}

bool ExplorationController::expand(int id, const ExplorerParams& form) {
    return worker_->expand(id, requestParams(form));
}

void ExplorationController::cancel() {
    worker_->cancel();
}

bool ExplorationController::isBusy() const {
    return worker_->isBusy();
}

const Scene& ExplorationController::scene() const {
    static const Scene none;
    return worker_->scene() ? *worker_->scene() : none;
}

const std::shared_ptr<const Scene>& ExplorationController::sharedScene() const {
    return worker_->scene();
}

const std::shared_ptr<const FiberBundle>& ExplorationController::bundle() const {
    return worker_->bundle();
}

}  // namespace mex
