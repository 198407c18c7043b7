#pragma once
/// \file SpinBoxDelegate.h
/// An item delegate that edits a number with a spin box, within the range
/// its model gives for the cell.

#include <QString>
#include <QStyledItemDelegate>

namespace mex {

/// Edits a cell's number with a QSpinBox when its Qt::EditRole holds an int
/// and a QDoubleSpinBox otherwise, within MinimumRole..MaximumRole when the
/// model gives them. Every step is committed at once, not when the editor
/// closes, so that whatever follows the model follows each step (the model
/// may merge the steps into one undo command); typed digits commit on Enter.
class SpinBoxDelegate : public QStyledItemDelegate {
    Q_OBJECT

  public:
    /// The role under which a model gives a cell's smallest value.
    static constexpr int MinimumRole = Qt::UserRole + 2;
    /// The role under which a model gives a cell's largest value.
    static constexpr int MaximumRole = Qt::UserRole + 3;

    /// A delegate showing \p decimals decimals and stepping by \p step (both
    /// for doubles); the minimum shows as \p specialValueText when not empty.
    SpinBoxDelegate(int decimals, double step, QString specialValueText, QObject* parent = nullptr);

    /// A spin box for the number of \p index.
    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                          const QModelIndex& index) const override;
    /// Shows the number of \p index (without committing it back).
    void setEditorData(QWidget* editor, const QModelIndex& index) const override;
    /// Writes the spin box's value to \p index's Qt::EditRole.
    void setModelData(QWidget* editor, QAbstractItemModel* model,
                      const QModelIndex& index) const override;

  private:
    int decimals_;
    double step_;
    QString specialValueText_;
};

}  // namespace mex
