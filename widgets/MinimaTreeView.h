#pragma once
/// \file MinimaTreeView.h
/// The view of the local-minima tree: selecting a row selects the minimum,
/// Ctrl-click (or Shift-click) adds rows to compare with it,
/// double-click or Enter asks for its expansion, arrows move as in a file
/// browser, Delete asks to hide it, headers sort siblings (by the order found,
/// level, cost or time), and a context menu offers expand, expand again,
/// collapse, hide and export path.

#include <QTreeView>

#include <vector>

class QSortFilterProxyModel;

namespace mex {

class MinimaTreeModel;

/// Tree view over a MinimaTreeModel. It only asks; whoever owns the explorer
/// decides.
class MinimaTreeView : public QTreeView {
    Q_OBJECT
  public:
    /// An empty view; call setMinimaModel().
    explicit MinimaTreeView(QWidget* parent = nullptr);

    /// Shows \p model (not owned).
    void setMinimaModel(MinimaTreeModel* model);
    /// The model shown.
    MinimaTreeModel* minimaModel() const { return model_; }
    /// Id of the selected node, or -1.
    int selectedId() const;
    /// Selects node \p id and scrolls to it (alone: others are deselected).
    void selectId(int id);
    /// Adds node \p id to the selection, or takes it out, as Ctrl-click on
    /// its row does; the current row stays.
    void toggleSelected(int id);
    /// Ids of every selected row in increasing order (the order found): the
    /// current one and those added by Ctrl-click or Shift-click.
    std::vector<int> selectedIds() const;
    /// The index of node \p id in this view's own model (the view sorts and
    /// filters the MinimaTreeModel through a proxy); invalid when hidden.
    QModelIndex viewIndexOf(int id) const;

  signals:
    /// The selection moved to node \p id (-1: nothing selected).
    void selectedChanged(int id);
    /// The set of selected rows changed (selectedIds()).
    void selectionSetChanged();
    /// The user asked to expand node \p id (double-click, Enter, context menu).
    void expandRequested(int id);
    /// The user asked to export node \p id's path.
    void exportPathRequested(int id);
    /// The user asked to hide node \p id (Delete, context menu).
    void hideRequested(int id);

  protected:
    void keyPressEvent(QKeyEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

  private:
    /// The node id of a view index, or -1.
    int idAt(const QModelIndex& viewIndex) const;

    MinimaTreeModel* model_ = nullptr;
    QSortFilterProxyModel* proxy_ = nullptr;  ///< Sorts siblings and leaves hidden rows out.
};

}  // namespace mex
