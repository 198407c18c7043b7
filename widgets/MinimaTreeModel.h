#pragma once
/// \file MinimaTreeModel.h
/// The local-minima tree as a Qt item model: a snapshot of mex::LocalMinimaTree
/// that the GUI owns and grows one minimum at a time as the explorer reports
/// them. One top-level row (the root), below it the minima, per parent in the
/// order found.

#include <QAbstractItemModel>
#include <QColor>
#include <QMetaType>

#include <map>
#include <vector>

#include "explorer/Snapshots.h"

namespace mex {

/// Item model over a snapshot of the local-minima tree. Columns: name
/// ("p0.1"), level (1-based, with its dof, and a swatch of the colour the
/// convergence chart draws that level in), cost, found at. Invalid minima
/// (restored from a session whose scene changed) are greyed and named
/// "p0.1 (invalid)".
class MinimaTreeModel : public QAbstractItemModel {
    Q_OBJECT
  public:
    /// The columns.
    enum Column { NameColumn, LevelColumn, CostColumn, FoundColumn, ColumnCount };
    /// Role giving a row's node id (int).
    static constexpr int NodeIdRole = Qt::UserRole + 1;
    /// Role the view sorts by: the column's value as a number (the name
    /// column sorts in the order found).
    static constexpr int SortRole = Qt::UserRole + 2;
    /// Role telling whether the row is hidden (bool); the view leaves it out.
    static constexpr int HiddenRole = Qt::UserRole + 3;

    /// An empty model (no root row).
    explicit MinimaTreeModel(QObject* parent = nullptr);

    /// Starts over with only the root row, labelled \p rootLabel.
    void reset(const QString& rootLabel);
    /// Drops every row, root included.
    void clear();
    /// Inserts \p record under its parent. Ignored (false) if its parent is
    /// unknown or its id is not the next one. A record taken out of the tree
    /// (MinimumRecord::joined, from a session) takes its id and no row.
    bool addMinimum(const MinimumRecord& record);
    /// Removes the row of minimum \p id, found after it was listed to be of
    /// the class of its sibling \p into (ExpansionResult::joined); the
    /// siblings after it move up a row and are renamed, as the explorer
    /// names them. False if either is not a listed sibling of the other or
    /// \p id has children.
    bool takeOut(int id, int into);
    /// Replaces the record of a known node (same id and parent), e.g. its
    /// expansion count; false if there is no such node.
    bool updateRecord(const MinimumRecord& record);

    /// Number of nodes, root and minima taken out included: ids run below it.
    int nodeCount() const { return static_cast<int>(nodes_.size()); }
    /// Number of minima listed (no root, none taken out).
    int minimaCount() const;
    /// Whether node \p id exists and is listed (not taken out).
    bool hasNode(int id) const {
        return id >= 0 && id < nodeCount() && nodes_[id].record.joined < 0;
    }
    /// The record of node \p id, one taken out too (0 <= id < nodeCount()).
    const MinimumRecord& record(int id) const { return nodes_[id].record; }
    /// Child ids of node \p id in the order found.
    const std::vector<int>& children(int id) const { return nodes_[id].children; }
    /// The name shown for node \p id ("root", "p0", "p0.1").
    QString name(int id) const;
    /// Number of minima marked invalid.
    int invalidCount() const;
    /// Hides node \p id (and so its subtree) from the view, or shows it
    /// again. The node stays in the tree, in sessions and exports: hiding
    /// tidies what is shown, it forgets nothing. The root cannot be hidden.
    void setHidden(int id, bool hidden);
    /// Whether node \p id is hidden.
    bool isHidden(int id) const { return hasNode(id) && nodes_[id].hidden; }
    /// Whether node \p id or one of its ancestors is hidden.
    bool isHiddenOrUnderHidden(int id) const;
    /// The index of node \p id in column \p column (invalid if unknown).
    QModelIndex indexOf(int id, int column = 0) const;
    /// The node id of \p index, or -1 if invalid.
    int idOf(const QModelIndex& index) const;
    /// Marks node \p id as being expanded (bold, "expanding" in its level
    /// column); -1 marks none.
    void setExpanding(int id);
    /// The node being expanded, or -1.
    int expanding() const { return expanding_; }
    /// Marks the rows of \p colors' ids with a swatch of their colour in the
    /// name column (the minima shown in the 3D view, each in its ribbon's
    /// colour: the legend between tree and view); replaces earlier marks.
    void setMarks(const std::map<int, QColor>& colors);
    /// The mark of node \p id; invalid when it has none.
    QColor mark(int id) const;

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

  private:
    /// Names node \p id and its subtree after their rows.
    void rename(int id);

    struct Node {
        MinimumRecord record;
        int row = 0;  ///< Row under its parent.
        std::vector<int> children;
        QString name;
        bool hidden = false;
    };
    std::vector<Node> nodes_;
    int expanding_ = -1;
    std::map<int, QColor> marks_;
};

}  // namespace mex

Q_DECLARE_METATYPE(mex::MinimumRecord)
