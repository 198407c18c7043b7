#pragma once
/// \file HideMinimumCommand.h
/// Hiding a minimum from the tree's view as one undoable step.

#include <QUndoCommand>

namespace mex {

class MinimaTreeModel;

/// Hides one node of a MinimaTreeModel (and so its subtree); undo shows it again.
class HideMinimumCommand : public QUndoCommand {
  public:
    /// Hides node \p id of \p model (which must outlive the command).
    HideMinimumCommand(MinimaTreeModel* model, int id);
    /// Hides the node.
    void redo() override;
    /// Shows it again.
    void undo() override;

  private:
    MinimaTreeModel* model_;
    int id_;
};

}  // namespace mex
