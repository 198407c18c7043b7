#pragma once
/// \file BundleCommands.h
/// The undoable commands that change a BundleDocument. Every edit of the
/// FiberBundleEditor is one of these on its QUndoStack; undoing one restores
/// the exact previous state.

#include <QUndoCommand>
#include <optional>
#include <string>
#include <vector>

#include "BundleDocument.h"
#include "scene/Scene.h"

namespace mex {

/// Inserts or removes one sequence: what AddBundleCommand and
/// DeleteBundleCommand share, since each is the other's undo. The sequence
/// keeps its origin (the file's entry it is, BundleDocument::origin) through
/// both, so that a deletion undone saves as the entry it was.
class BundleCommand : public QUndoCommand {
  public:
    /// Does the edit.
    void redo() override;
    /// Reverts it.
    void undo() override;

  protected:
    /// Which way redo() goes.
    enum class Direction { Insert, Remove };
    /// Inserts \p spec as (or removes) sequence \p index of \p doc; \p spec
    /// is what a removal puts back on undo.
    BundleCommand(Direction direction, BundleDocument* doc, int index, BundleSpec spec);

  private:
    void insert();
    void remove();

    Direction direction_;
    BundleDocument* doc_;
    int index_;
    BundleSpec spec_;
    int origin_ = -1;  ///< -1: new, until it has been saved and taken out.
};

/// Adds a new sequence (see BundleCommand).
class AddBundleCommand : public BundleCommand {
  public:
    /// Inserts \p spec as sequence \p index of \p doc.
    AddBundleCommand(BundleDocument* doc, int index, BundleSpec spec);
};

/// Deletes a sequence (see BundleCommand).
class DeleteBundleCommand : public BundleCommand {
  public:
    /// Deletes sequence \p index of \p doc.
    DeleteBundleCommand(BundleDocument* doc, int index);
};

/// Renames a sequence.
class RenameBundleCommand : public QUndoCommand {
  public:
    /// Renames sequence \p bundle of \p doc to \p name.
    RenameBundleCommand(BundleDocument* doc, int bundle, std::string name);
    /// Sets the new name.
    void redo() override;
    /// Restores the old one.
    void undo() override;

  private:
    BundleDocument* doc_;
    int bundle_;
    std::string before_, after_;
};

/// Inserts or removes one level: what AddLevelCommand and RemoveLevelCommand
/// share, since each is the other's undo. A removed level takes its entry of
/// the per-level `expected` counts and `samples` budgets along; an inserted
/// level has none, so the lists no longer fit and are dropped (undo restores
/// them either way).
class LevelCommand : public QUndoCommand {
  public:
    /// Does the edit: fits the per-level lists, then inserts or removes the level.
    void redo() override;
    /// Reverts the edit, then restores the per-level lists.
    void undo() override;

  protected:
    /// Which way redo() goes.
    enum class Direction { Insert, Remove };
    /// Inserts \p level at (or removes the level at) \p position of sequence
    /// \p bundle; \p level is what a removal puts back on undo.
    LevelCommand(Direction direction, BundleDocument* doc, int bundle, int position,
                 LevelSpec level);

  private:
    void insertLevel();
    void removeLevel();

    Direction direction_;
    BundleDocument* doc_;
    int bundle_, position_;
    LevelSpec level_;
    std::vector<int> expected_, samples_;
};

/// Inserts a level (see LevelCommand).
class AddLevelCommand : public LevelCommand {
  public:
    /// Inserts \p level at \p position of sequence \p bundle.
    AddLevelCommand(BundleDocument* doc, int bundle, int position, LevelSpec level);
};

/// Removes a level (see LevelCommand).
class RemoveLevelCommand : public LevelCommand {
  public:
    /// Removes level \p position of sequence \p bundle.
    RemoveLevelCommand(BundleDocument* doc, int bundle, int position);
};

/// Moves a level up or down the sequence.
class MoveLevelCommand : public QUndoCommand {
  public:
    /// Moves level \p from of sequence \p bundle to position \p to.
    MoveLevelCommand(BundleDocument* doc, int bundle, int from, int to);
    /// Moves it.
    void redo() override;
    /// Moves it back.
    void undo() override;

  private:
    BundleDocument* doc_;
    int bundle_, from_, to_;
};

/// Sets (or removes) one robot's component on one level. Consecutive edits of
/// the same component with the same non-zero \p mergeKey (a spin box being
/// stepped) merge into one command.
class SetComponentCommand : public QUndoCommand {
  public:
    /// Puts \p after for robot \p robot on level \p level of sequence \p bundle
    /// (removes the robot from the level when \p after is empty).
    SetComponentCommand(BundleDocument* doc, int bundle, int level, int robot,
                        std::optional<ComponentSpec> after, int mergeKey = 0);
    /// Applies the new component.
    void redo() override;
    /// Restores the previous one.
    void undo() override;
    /// Merge id shared by all component edits.
    int id() const override { return 1; }
    /// Absorbs \p other when it edits the same component with the same merge key.
    bool mergeWith(const QUndoCommand* other) override;

  private:
    BundleDocument* doc_;
    int bundle_, level_, robot_, mergeKey_;
    std::optional<ComponentSpec> before_, after_;
};

}  // namespace mex
