#include "ChoiceDelegate.h"

#include <QComboBox>
#include <QSignalBlocker>

namespace mex {

ChoiceDelegate::ChoiceDelegate(QObject* parent) : QStyledItemDelegate(parent) {}

QWidget* ChoiceDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem& /*option*/,
                                      const QModelIndex& index) const {
    auto* combo = new QComboBox(parent);
    combo->addItems(index.data(ChoicesRole).toStringList());
    combo->setToolTip(index.data(Qt::ToolTipRole).toString());
    // commitData is a signal of this delegate; createEditor is const only by
    // the interface's declaration.
    auto* self = const_cast<ChoiceDelegate*>(this);
    connect(combo, QOverload<int>::of(&QComboBox::currentIndexChanged), self,
            [self, combo] { emit self->commitData(combo); });
    return combo;
}

void ChoiceDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
    auto* combo = qobject_cast<QComboBox*>(editor);
    if (!combo)
        return;
    // The model may have changed under an open editor (undo, a geometry that
    // moved the space along): show it, but do not commit it back.
    const QSignalBlocker block(combo);
    combo->setCurrentIndex(index.data(Qt::EditRole).toInt());
}

void ChoiceDelegate::setModelData(QWidget* editor, QAbstractItemModel* model,
                                  const QModelIndex& index) const {
    auto* combo = qobject_cast<QComboBox*>(editor);
    if (combo && combo->currentIndex() >= 0)
        model->setData(index, combo->currentIndex(), Qt::EditRole);
}

}  // namespace mex
