#include "MinimaTreeView.h"

#include <QContextMenuEvent>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QKeyEvent>
#include <QMenu>

#include "MinimaTreeModel.h"

namespace mex {

MinimaTreeView::MinimaTreeView(QWidget* parent) : QTreeView(parent) {
    setSelectionMode(QAbstractItemView::SingleSelection);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    setUniformRowHeights(true);
    setAlternatingRowColors(true);
    setAllColumnsShowFocus(true);
    // Double-click expands the node in the explorer, not the row.
    setExpandsOnDoubleClick(false);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    connect(this, &QAbstractItemView::doubleClicked, this, [this](const QModelIndex& index) {
        if (model_ && model_->idOf(index) >= 0)
            emit expandRequested(model_->idOf(index));
    });
}

void MinimaTreeView::setMinimaModel(MinimaTreeModel* model) {
    model_ = model;
    setModel(model);
    header()->setStretchLastSection(false);
    header()->setSectionResizeMode(0, QHeaderView::Stretch);
    for (int c = 1; c < model->columnCount(); ++c)
        header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    connect(selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) { emit selectedChanged(model_->idOf(current)); });
    // New children show up without the user opening their parent.
    connect(model, &QAbstractItemModel::rowsInserted, this,
            [this](const QModelIndex& parent) { expand(parent); });
    connect(model, &QAbstractItemModel::modelReset, this, [this] {
        expandAll();
        emit selectedChanged(-1);
    });
}

int MinimaTreeView::selectedId() const {
    return model_ ? model_->idOf(currentIndex()) : -1;
}

void MinimaTreeView::selectId(int id) {
    if (!model_ || !model_->hasNode(id))
        return;
    const QModelIndex index = model_->indexOf(id);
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
    // Left and Right as in a file browser, whatever the style says: Left
    // collapses or goes to the parent, Right expands or goes to the first child.
    const QModelIndex current = currentIndex().siblingAtColumn(0);
    if (current.isValid() && event->modifiers() == Qt::NoModifier) {
        const bool hasChildren = model_->rowCount(current) > 0;
        if (event->key() == Qt::Key_Left) {
            if (hasChildren && isExpanded(current))
                collapse(current);
            else if (current.parent().isValid())
                selectId(model_->idOf(current.parent()));
            event->accept();
            return;
        }
        if (event->key() == Qt::Key_Right) {
            if (hasChildren && !isExpanded(current))
                expand(current);
            else if (hasChildren)
                selectId(model_->idOf(model_->index(0, 0, current)));
            event->accept();
            return;
        }
    }
    QTreeView::keyPressEvent(event);
}

void MinimaTreeView::contextMenuEvent(QContextMenuEvent* event) {
    const QModelIndex index = indexAt(event->pos());
    const int id = model_ ? model_->idOf(index) : -1;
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
    QAction* exportPath =
        menu.addAction(tr("Export &Path..."), this, [this, id] { emit exportPathRequested(id); });
    exportPath->setEnabled(id != 0);
    menu.exec(event->globalPos());
}

}  // namespace mex
