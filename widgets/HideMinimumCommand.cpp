#include "HideMinimumCommand.h"

#include "MinimaTreeModel.h"

namespace mex {

HideMinimumCommand::HideMinimumCommand(MinimaTreeModel* model, int id) : model_(model), id_(id) {
    setText(QObject::tr("hide %1").arg(model->name(id)));
}

void HideMinimumCommand::redo() {
    model_->setHidden(id_, true);
}

void HideMinimumCommand::undo() {
    model_->setHidden(id_, false);
}

}  // namespace mex
