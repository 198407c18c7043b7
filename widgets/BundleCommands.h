#pragma once
/// \file BundleCommands.h
/// The fiber-bundle sequences a FiberBundleEditor edits, and the undoable
/// commands that change them. Every edit of the editor is one of these
/// commands on its QUndoStack; undoing one restores the exact previous state.

#include <QObject>
#include <QUndoCommand>
#include <optional>
#include <string>
#include <vector>

#include "scene/Scene.h"

namespace mex {

/// Whether two components are the same robot with the same geometry and space
/// (source locations are ignored).
bool sameComponent(const ComponentSpec& a, const ComponentSpec& b);

/// The sequences being edited. Its mutators are meant for the commands below;
/// each one emits edited() (or bundlesChanged() when bundles come or go).
class BundleDocument : public QObject {
    Q_OBJECT

  public:
    /// An empty document.
    explicit BundleDocument(QObject* parent = nullptr);

    /// Replaces every sequence (not undoable); emits bundlesChanged().
    void reset(std::vector<BundleSpec> bundles);
    /// All sequences.
    const std::vector<BundleSpec>& bundles() const { return bundles_; }
    /// Sequence \p index.
    const BundleSpec& bundle(int index) const { return bundles_.at(index); }
    /// Number of sequences.
    int count() const { return static_cast<int>(bundles_.size()); }
    /// Index of the sequence called \p name, or -1.
    int indexOf(const std::string& name) const;
    /// Robot \p robot's component on level \p level of sequence \p bundle, if present there.
    std::optional<ComponentSpec> component(int bundle, int level, int robot) const;

    /// Inserts \p spec as sequence \p index.
    void insertBundle(int index, BundleSpec spec);
    /// Removes sequence \p index and returns it.
    BundleSpec takeBundle(int index);
    /// Renames sequence \p bundle.
    void setName(int bundle, const std::string& name);
    /// Inserts \p level at \p position of sequence \p bundle.
    void insertLevel(int bundle, int position, LevelSpec level);
    /// Removes level \p position of sequence \p bundle and returns it.
    LevelSpec takeLevel(int bundle, int position);
    /// Moves level \p from of sequence \p bundle to \p to; the per-level
    /// `expected` counts and `samples` budgets move along.
    void moveLevel(int bundle, int from, int to);
    /// Sets the per-level lists of sequence \p bundle: expected minima
    /// counts and sample budgets.
    void setPerLevel(int bundle, std::vector<int> expected, std::vector<int> samples);
    /// Puts robot \p robot on level \p level as \p component (kept in robot
    /// order), or removes it from that level when \p component is empty.
    void setComponent(int bundle, int level, int robot,
                      const std::optional<ComponentSpec>& component);

  signals:
    /// Sequence \p bundle changed; \p level is the level to show (-1: any).
    void edited(int bundle, int level);
    /// Sequences were added, removed or renamed, or the whole set replaced.
    void bundlesChanged();

  private:
    std::vector<BundleSpec> bundles_;
};

/// Adds a new sequence.
class AddBundleCommand : public QUndoCommand {
  public:
    /// Inserts \p spec as sequence \p index of \p doc.
    AddBundleCommand(BundleDocument* doc, int index, BundleSpec spec);
    /// Inserts the sequence.
    void redo() override;
    /// Removes it again.
    void undo() override;

  private:
    BundleDocument* doc_;
    int index_;
    BundleSpec spec_;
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

/// Inserts a level. The per-level `expected` counts and `samples` budgets no
/// longer fit and are dropped (undo restores them).
class AddLevelCommand : public QUndoCommand {
  public:
    /// Inserts \p level at \p position of sequence \p bundle.
    AddLevelCommand(BundleDocument* doc, int bundle, int position, LevelSpec level);
    /// Inserts the level.
    void redo() override;
    /// Removes it and restores the per-level lists.
    void undo() override;

  private:
    BundleDocument* doc_;
    int bundle_, position_;
    LevelSpec level_;
    std::vector<int> expected_, samples_;
};

/// Removes a level. The per-level `expected` counts and `samples` budgets no
/// longer fit and are dropped (undo restores them).
class RemoveLevelCommand : public QUndoCommand {
  public:
    /// Removes level \p position of sequence \p bundle.
    RemoveLevelCommand(BundleDocument* doc, int bundle, int position);
    /// Removes the level.
    void redo() override;
    /// Puts it back and restores the per-level lists.
    void undo() override;

  private:
    BundleDocument* doc_;
    int bundle_, position_;
    LevelSpec level_;
    std::vector<int> expected_, samples_;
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
