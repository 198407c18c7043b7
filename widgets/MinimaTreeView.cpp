#include "MinimaTreeView.h"

#include <QContextMenuEvent>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QKeyEvent>
#include <QMenu>
#include <QSortFilterProxyModel>

#include <algorithm>

#include "MinimaTreeModel.h"

namespace mex {

namespace {

/// Sorts siblings by the model's SortRole and leaves hidden rows (and so
/// their subtrees) out.
class MinimaProxy : public QSortFilterProxyModel {
  public:
    using QSortFilterProxyModel::QSortFilterProxyModel;

  protected:
    bool filterAcceptsRow(int row, const QModelIndex& parent) const override {
        const QModelIndex i = sourceModel()->index(row, 0, parent);
        return !i.data(MinimaTreeModel::HiddenRole).toBool();
    }
};

}  // namespace

MinimaTreeView::MinimaTreeView(QWidget* parent) : QTreeView(parent) {
    setSelectionMode(QAbstractItemView::ExtendedSelection);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setUniformRowHeights(true);
    setAlternatingRowColors(true);
    setAllColumnsShowFocus(true);
    // Double-click expands the node in the explorer, not the row.
    setExpandsOnDoubleClick(false);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    connect(this, &QAbstractItemView::doubleClicked, this, [this](const QModelIndex& index) {
        if (idAt(index) >= 0)
            emit expandRequested(idAt(index));
    });
}

int MinimaTreeView::idAt(const QModelIndex& viewIndex) const {
    return model_ && proxy_ ? model_->idOf(proxy_->mapToSource(viewIndex)) : -1;
}

QModelIndex MinimaTreeView::viewIndexOf(int id) const {
    if (!model_ || !proxy_ || model_->isHiddenOrUnderHidden(id))
        return {};  // the proxy may still hold a mapping for rows under a hidden one
    return proxy_->mapFromSource(model_->indexOf(id));
}

void MinimaTreeView::setMinimaModel(MinimaTreeModel* model) {
    model_ = model;
    proxy_ = new MinimaProxy(this);
    proxy_->setSortRole(MinimaTreeModel::SortRole);
    proxy_->setSourceModel(model);
    setModel(proxy_);
    // Sorted as found until the user clicks a header.
    setSortingEnabled(true);
    sortByColumn(MinimaTreeModel::NameColumn, Qt::AscendingOrder);
    header()->setStretchLastSection(false);
    header()->setSectionResizeMode(0, QHeaderView::Stretch);
    for (int c = 1; c < model->columnCount(); ++c)
        header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    connect(selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) { emit selectedChanged(idAt(current)); });
    connect(selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &MinimaTreeView::selectionSetChanged);
    // New children (and rows shown again) appear without the user opening their parent.
    connect(proxy_, &QAbstractItemModel::rowsInserted, this,
            [this](const QModelIndex& parent) { expand(parent); });
    connect(model, &QAbstractItemModel::modelReset, this, [this] {
        expandAll();
        emit selectedChanged(-1);
    });
}

int MinimaTreeView::selectedId() const {
    return idAt(currentIndex());
}

std::vector<int> MinimaTreeView::selectedIds() const {
    std::vector<int> ids;
    if (!selectionModel())
        return ids;
    for (const QModelIndex& i : selectionModel()->selectedRows(0))
        if (idAt(i) >= 0)
            ids.push_back(idAt(i));
    std::sort(ids.begin(), ids.end());
    return ids;
}

void MinimaTreeView::toggleSelected(int id) {
    const QModelIndex index = viewIndexOf(id);
    if (index.isValid())
        selectionModel()->select(index, QItemSelectionModel::Toggle | QItemSelectionModel::Rows);
}

void MinimaTreeView::selectId(int id) {
    const QModelIndex index = viewIndexOf(id);
    if (!index.isValid())
        return;
    selectionModel()->setCurrentIndex(
        index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    scrollTo(index);
}

void MinimaTreeView::keyPressEvent(QKeyEvent* event) {
    if ((event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) &&
        event->modifiers() == Qt::NoModifier && selectedId() >= 0) {
        emit expandRequested(selectedId());
        event->accept();
        return;
    }
    if (event->key() == Qt::Key_Delete && event->modifiers() == Qt::NoModifier &&
        selectedId() > 0) {
        emit hideRequested(selectedId());
        event->accept();
        return;
    }
    // Left and Right as in a file browser, whatever the style says: Left
    // collapses or goes to the parent, Right expands or goes to the first child.
    const QModelIndex current = currentIndex().siblingAtColumn(0);
    if (current.isValid() && event->modifiers() == Qt::NoModifier) {
        const bool hasChildren = proxy_->rowCount(current) > 0;
        if (event->key() == Qt::Key_Left) {
            if (hasChildren && isExpanded(current))
                collapse(current);
            else if (current.parent().isValid())
                selectId(idAt(current.parent()));
            event->accept();
            return;
        }
        if (event->key() == Qt::Key_Right) {
            if (hasChildren && !isExpanded(current))
                expand(current);
            else if (hasChildren)
                selectId(idAt(proxy_->index(0, 0, current)));
            event->accept();
            return;
        }
    }
    QTreeView::keyPressEvent(event);
}

void MinimaTreeView::contextMenuEvent(QContextMenuEvent* event) {
    const QModelIndex index = indexAt(event->pos());
    const int id = idAt(index);
    if (id < 0)
        return;
    selectId(id);
    QMenu menu(this);
    const bool expanded = !model_->children(id).empty();
    menu.addAction(expanded ? tr("Expand &Again") : tr("&Expand"), this,
                   [this, id] { emit expandRequested(id); });
    QAction* collapseAction = menu.addAction(tr("&Collapse"), this,
                                             [this, index] { collapse(index.siblingAtColumn(0)); });
    collapseAction->setEnabled(isExpanded(index.siblingAtColumn(0)) && expanded);
    menu.addSeparator();
    QAction* hide =
        menu.addAction(tr("&Hide Minimum"), this, [this, id] { emit hideRequested(id); });
    hide->setShortcut(QKeySequence::Delete);
    hide->setEnabled(id != 0);
    QAction* exportPath =
        menu.addAction(tr("Export &Path..."), this, [this, id] { emit exportPathRequested(id); });
    exportPath->setEnabled(id != 0);
    menu.exec(event->globalPos());
}

}  // namespace mex
