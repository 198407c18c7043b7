// FiberBundleEditor, part two: Save, which writes the edited sequences into
// the scene file and leaves the rest of it byte for byte.
#include <QFile>
#include <QLabel>
#include <QUndoStack>

#include "BundleSummary.h"
#include "FiberBundleEditor.h"
#include "io/JsonExport.h"
#include "io/SceneFileEdit.h"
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
    std::string error;
    const std::string text =
        writeBundleEdits(std::string(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                         inFile_, doc_->bundles(), *scene_, &error);
    if (text.empty() || !writeFileAtomically(scenePath_.toStdString(), text, &error)) {
        showStatus(tr("not saved: %1").arg(QString::fromStdString(error)), true);
        return;
    }
    inFile_ = doc_->bundles();
    undo_->setClean();
    showStatus(tr("saved to %1").arg(scenePath_), false);
    emit saved(scenePath_);
}

}  // namespace mex
