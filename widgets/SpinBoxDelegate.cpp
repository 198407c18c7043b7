#include "SpinBoxDelegate.h"

#include <QDoubleSpinBox>
#include <QSignalBlocker>
#include <QSpinBox>
#include <utility>

namespace mex {

namespace {

bool holdsInt(const QModelIndex& index) {
    return index.data(Qt::EditRole).type() == QVariant::Int;
}

}  // namespace

SpinBoxDelegate::SpinBoxDelegate(int decimals, double step, QString specialValueText,
                                 QObject* parent)
    : QStyledItemDelegate(parent),
      decimals_(decimals),
      step_(step),
      specialValueText_(std::move(specialValueText)) {}

QWidget* SpinBoxDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem& /*option*/,
                                       const QModelIndex& index) const {
    // commitData is a signal of this delegate; createEditor is const only by
    // the interface's declaration.
    auto* self = const_cast<SpinBoxDelegate*>(this);
    const QVariant minimum = index.data(MinimumRole), maximum = index.data(MaximumRole);
    QAbstractSpinBox* editor = nullptr;
    if (holdsInt(index)) {
        auto* box = new QSpinBox(parent);
        if (minimum.isValid() && maximum.isValid())
            box->setRange(minimum.toInt(), maximum.toInt());
        connect(box, QOverload<int>::of(&QSpinBox::valueChanged), self,
                [self, box] { emit self->commitData(box); });
        editor = box;
    } else {
        auto* box = new QDoubleSpinBox(parent);
        box->setDecimals(decimals_);
        box->setSingleStep(step_);
        if (minimum.isValid() && maximum.isValid())
            box->setRange(minimum.toDouble(), maximum.toDouble());
        connect(box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), self,
                [self, box] { emit self->commitData(box); });
        editor = box;
    }
    // Without keyboard tracking a typed number commits once, on Enter, not
    // digit by digit (each partial number would be an edit).
    editor->setKeyboardTracking(false);
    editor->setSpecialValueText(specialValueText_);
    editor->setToolTip(index.data(Qt::ToolTipRole).toString());
    return editor;
}

void SpinBoxDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
    // The model may have changed under an open editor (undo): show it, but do
    // not commit it back.
    const QSignalBlocker block(editor);
    if (auto* box = qobject_cast<QSpinBox*>(editor))
        box->setValue(index.data(Qt::EditRole).toInt());
    else if (auto* box = qobject_cast<QDoubleSpinBox*>(editor))
        box->setValue(index.data(Qt::EditRole).toDouble());
}

void SpinBoxDelegate::setModelData(QWidget* editor, QAbstractItemModel* model,
                                   const QModelIndex& index) const {
    if (auto* box = qobject_cast<QSpinBox*>(editor)) {
        box->interpretText();
        model->setData(index, box->value(), Qt::EditRole);
    } else if (auto* box = qobject_cast<QDoubleSpinBox*>(editor)) {
        box->interpretText();
        model->setData(index, box->value(), Qt::EditRole);
    }
}

}  // namespace mex
