// FiberBundleEditor, part two: the sequences as a whole. Save writes the
// edited ones into the scene file and leaves the rest of it byte for byte;
// Delete takes one out; the explored one is marked.
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QUndoStack>

#include <algorithm>

#include "BundleCommands.h"
#include "BundleSummary.h"
#include "FiberBundleEditor.h"
#include "io/JsonExport.h"
#include "io/SceneFileEdit.h"
#include "io/SceneWriter.h"
#include "scene/OmplAppProblem.h"

namespace mex {

void FiberBundleEditor::save() {
    if (scenePath_.isEmpty() || isOmplAppProblem(scenePath_.toStdString()))
        return showStatus(scenePath_.isEmpty() ? tr("no scene file to save into")
                                               : tr("not saved: OMPL.app problems hold no "
                                                    "sequences; use File > Save As Scene"),
                          true);
    for (const BundleSpec& b : doc_->bundles()) {
        QString message;
        if (!checkBundle(*scene_, b, &message)) {
            showStatus(tr("not saved: sequence '%1' is not admissible: %2")
                           .arg(QString::fromStdString(b.name), message),
                       true);
            return;
        }
    }
    QFile file(scenePath_);
    if (!file.open(QIODevice::ReadOnly)) {
        showStatus(tr("not saved: cannot read %1: %2").arg(scenePath_, file.errorString()), true);
        return;
    }
    const QByteArray bytes = file.readAll();
    file.close();
    // Only the sequences that changed since the file was read are written,
    // each in place of its own entry.
    // Deleted sequences leave the file; the others keep their entries, found
    // by the key each one carries from the file.
    std::vector<int> origins;
    for (int key : doc_->origins()) {
        const auto at = std::find(inFileKeys_.begin(), inFileKeys_.end(), key);
        origins.push_back(
            key < 0 || at == inFileKeys_.end() ? -1 : static_cast<int>(at - inFileKeys_.begin()));
    }
    std::string error;
    const std::string text =
        writeBundleEdits(std::string(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                         inFile_, doc_->bundles(), origins, *scene_, &error);
    if (text.empty() || !writeFileAtomically(scenePath_.toStdString(), text, &error)) {
        showStatus(tr("not saved: %1").arg(QString::fromStdString(error)), true);
        return;
    }
    doc_->markSaved();
    inFile_ = doc_->bundles();
    inFileKeys_ = doc_->origins();
    undo_->setClean();
    showStatus(tr("saved to %1").arg(scenePath_), false);
    emit saved(scenePath_);
}

void FiberBundleEditor::deleteBundle() {
    if (current_ < 0 || doc_->count() < 2)
        return;
    undo_->push(new DeleteBundleCommand(doc_, current_));
}

void FiberBundleEditor::setExplored(const BundleSpec& spec) {
    explored_ = spec;
    refreshExplored();
}

bool FiberBundleEditor::showsExplored() const {
    if (!explored_)
        return true;
    const BundleSpec shown = currentBundle();
    if (shown.name != explored_->name)
        return false;
    std::string unused;  // written the same way, they explore the same levels
    return bundleToYaml(shown, *scene_, &unused) == bundleToYaml(*explored_, *scene_, &unused);
}

void FiberBundleEditor::refreshExplored() {
    for (int i = 0; i < bundleCombo_->count() && i < doc_->count(); ++i) {
        const QString name = QString::fromStdString(doc_->bundle(i).name);
        const bool explored = explored_ && doc_->bundle(i).name == explored_->name;
        bundleCombo_->setItemText(i, explored ? tr("%1 (explored)").arg(name) : name);
    }
    if (showsExplored() || current_ < 0) {
        exploredLabel_->hide();
        return;
    }
    const QString shown = QString::fromStdString(currentBundle().name);
    exploredLabel_->setText(
        currentBundle().name == explored_->name
            ? tr("The tree explores '%1' without these edits: Apply explores them (the tree "
                 "starts over).")
                  .arg(shown)
            : tr("The tree explores '%1', not this sequence: Apply explores '%2' (the tree starts "
                 "over).")
                  .arg(QString::fromStdString(explored_->name), shown));
    exploredLabel_->show();
}

}  // namespace mex
