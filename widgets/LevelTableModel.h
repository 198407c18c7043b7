#pragma once
/// \file LevelTableModel.h
/// The robots of one level of an edited fiber-bundle sequence, as a table
/// model: per robot whether it is present and with which proxy geometry and
/// space. Views edit it with ChoiceDelegate and SpinBoxDelegate.

#include <QAbstractTableModel>
#include <QPointer>
#include <QStringList>
#include <memory>
#include <optional>
#include <vector>

#include "BundleDocument.h"
#include "scene/Scene.h"

class QUndoStack;

namespace mex {

/// One row per robot of the scene over one level of a BundleDocument's
/// sequence. Every edit through setData() becomes a SetComponentCommand on
/// the undo stack, so that it can be undone like any other edit of the
/// editor. Only levels before the last (the full problem) are editable.
class LevelTableModel : public QAbstractTableModel {
    Q_OBJECT

  public:
    /// The columns, in the order the editor shows them.
    enum Column {
        RobotColumn,     ///< The robot's name (read-only).
        PresentColumn,   ///< Qt::CheckStateRole: whether the robot is on the level.
        GeometryColumn,  ///< Choices "full", "sphere" (or "disk"), "first links".
        RadiusColumn,    ///< The sphere's radius; 0 is the largest that fits.
        LinksColumn,     ///< The number of joints the first links keep.
        SpaceColumn,     ///< Choices: the projections of the robot's own space.
        ColumnCount
    };

    /// A table over the sequences of \p doc whose edits go on \p undo.
    LevelTableModel(BundleDocument* doc, QUndoStack* undo, QObject* parent = nullptr);

    /// Makes the rows the robots of \p scene (null: none) and shows no level.
    void setScene(std::shared_ptr<const Scene> scene);
    /// Shows level \p level of sequence \p bundle (-1: none). The editor
    /// decides which level follows an edit, so it calls this after each one.
    void showLevel(int bundle, int level);
    /// Whether the shown level can be edited (it is not the full problem).
    bool isEditable() const;

    /// Number of robots (rows).
    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    /// Number of columns (ColumnCount).
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    /// The cell's value: Qt::DisplayRole and Qt::EditRole, Qt::CheckStateRole
    /// for presence, Qt::ToolTipRole, and the delegates' choices and ranges.
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    /// Edits one robot's component on the shown level, as an undoable
    /// command; false if the cell cannot take \p value.
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    /// Enabled and editable only where an edit makes sense: on an editable
    /// level, for a present robot, the radius for a sphere, the links for
    /// first links.
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    /// The column titles.
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

  private:
    /// What a row offers, fixed per scene.
    struct Row {
        QStringList geometries;         ///< The geometry column's choices.
        std::vector<SpaceSpec> spaces;  ///< The space column's choices, in order.
        /// The radius and links a switch to a sphere or to first links starts
        /// from: the last the row showed, as the editor's spin boxes kept them.
        double radius = 0.0;
        int links = 0;
    };

    bool levelShown() const;
    std::optional<ComponentSpec> component(int robot) const;
    SpaceSpec spaceShown(int robot) const;
    void rememberShownValues();
    void emitAllChanged();

    bool setPresent(int robot, bool present);
    bool setGeometry(int robot, int kind);
    bool setRadius(int robot, double radius);
    bool setLinks(int robot, int links);
    bool setSpace(int robot, int choice);
    void edit(int robot, const ComponentSpec& component, int mergeKey);

    /// Guarded: siblings are destroyed one by one, and a view may still ask.
    QPointer<BundleDocument> doc_;
    QUndoStack* undo_;
    /// Shared, not borrowed: views ask for data up to their own destruction.
    std::shared_ptr<const Scene> scene_;
    std::vector<Row> rows_;
    int bundle_ = -1;
    int level_ = -1;
};

}  // namespace mex
