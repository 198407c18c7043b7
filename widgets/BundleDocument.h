#pragma once
/// \file BundleDocument.h
/// The fiber-bundle sequences a FiberBundleEditor edits. Only the undoable
/// commands of BundleCommands.h change it, so that every edit can be undone.

#include <QObject>
#include <optional>
#include <string>
#include <vector>

#include "scene/Scene.h"

namespace mex {

/// Whether two components are the same robot with the same geometry and space
/// (source locations are ignored).
bool sameComponent(const ComponentSpec& a, const ComponentSpec& b);

/// The sequences being edited. Its mutators are meant for the commands of
/// BundleCommands.h; each one emits edited() (or bundlesChanged() when
/// bundles come or go).
class BundleDocument : public QObject {
    Q_OBJECT

  public:
    /// An empty document.
    explicit BundleDocument(QObject* parent = nullptr);

    /// Replaces every sequence (not undoable), as the file holds them: their
    /// origins are 0, 1, ...; emits bundlesChanged().
    void reset(std::vector<BundleSpec> bundles);
    /// Which entry of the file sequence \p index is: a key that stays with
    /// it through edits, deletions and their undo, or -1 for a sequence not
    /// saved yet. Keys are never reused, so an entry deleted and saved comes
    /// back, undone, as a new one.
    int origin(int index) const { return origins_.at(index); }
    /// The origins of every sequence, in order (see origin()).
    const std::vector<int>& origins() const { return origins_; }
    /// The sequences as they are now are what the file holds (after a
    /// save): those not saved before get keys of their own.
    void markSaved();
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

    /// Inserts \p spec as sequence \p index, with \p origin (-1: a new one;
    /// a deletion being undone puts its origin back).
    void insertBundle(int index, BundleSpec spec, int origin = -1);
    /// Removes sequence \p index and returns it; \p origin, if given,
    /// receives its origin().
    BundleSpec takeBundle(int index, int* origin = nullptr);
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
    std::vector<int> origins_;  ///< One per sequence: see origin().
    int nextKey_ = 0;
};

}  // namespace mex
