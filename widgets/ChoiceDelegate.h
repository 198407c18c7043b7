#pragma once
/// \file ChoiceDelegate.h
/// An item delegate that edits a cell with a combo box of the choices its
/// model lists for that cell.

#include <QStyledItemDelegate>

namespace mex {

/// Edits a cell by picking one of the choices the model lists under
/// ChoicesRole (a QStringList); the cell's Qt::EditRole is the index of the
/// current choice. A pick is committed at once, not when the editor closes,
/// so that whatever follows the model (the editor's live admissibility
/// check) follows every pick as the user makes it.
class ChoiceDelegate : public QStyledItemDelegate {
    Q_OBJECT

  public:
    /// The role under which a model lists a cell's choices (a QStringList).
    static constexpr int ChoicesRole = Qt::UserRole + 1;

    /// A delegate owned by \p parent.
    explicit ChoiceDelegate(QObject* parent = nullptr);

    /// A combo box holding the choices of \p index.
    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                          const QModelIndex& index) const override;
    /// Selects the current choice of \p index (without committing it back).
    void setEditorData(QWidget* editor, const QModelIndex& index) const override;
    /// Writes the picked choice's index to \p index's Qt::EditRole.
    void setModelData(QWidget* editor, QAbstractItemModel* model,
                      const QModelIndex& index) const override;
};

}  // namespace mex
