#include "MinimaTreeModel.h"

#include "ConvergencePlot.h"

#include <set>

#include <QColor>
#include <QFont>

namespace mex {

MinimaTreeModel::MinimaTreeModel(QObject* parent) : QAbstractItemModel(parent) {}

void MinimaTreeModel::reset(const QString& rootLabel) {
    beginResetModel();
    nodes_.clear();
    expanding_ = -1;
    Node root;
    root.name = rootLabel;
    nodes_.push_back(std::move(root));
    endResetModel();
}

void MinimaTreeModel::clear() {
    beginResetModel();
    nodes_.clear();
    expanding_ = -1;
    endResetModel();
}

bool MinimaTreeModel::addMinimum(const MinimumRecord& record) {
    if (record.id != nodeCount() || !hasNode(record.parent))
        return false;
    if (record.joined >= 0) {  // its slot only: ids stay indices
        Node node;
        node.record = record;
        nodes_.push_back(std::move(node));
        return true;
    }
    Node& parent = nodes_[record.parent];
    const int row = static_cast<int>(parent.children.size());
    Node node;
    node.record = record;
    node.row = row;
    node.name = record.parent == 0 ? QStringLiteral("p%1").arg(row)
                                   : QStringLiteral("%1.%2").arg(parent.name).arg(row);
    beginInsertRows(indexOf(record.parent), row, row);
    // `parent` may dangle once nodes_ grows; index it again.
    nodes_.push_back(std::move(node));
    nodes_[record.parent].children.push_back(record.id);
    endInsertRows();
    return true;
}

bool MinimaTreeModel::takeOut(int id, int into) {
    if (id <= 0 || !hasNode(id) || !hasNode(into) || id == into ||
        nodes_[into].record.parent != nodes_[id].record.parent || !nodes_[id].children.empty())
        return false;
    const int parent = nodes_[id].record.parent;
    const int row = nodes_[id].row;
    beginRemoveRows(indexOf(parent), row, row);
    std::vector<int>& siblings = nodes_[parent].children;
    siblings.erase(siblings.begin() + row);
    // Rows first: views ask for the parents of the rows left as the
    // removal ends.
    for (size_t r = row; r < siblings.size(); ++r)
        nodes_[siblings[r]].row = static_cast<int>(r);
    nodes_[id].record.joined = into;
    marks_.erase(id);
    endRemoveRows();
    for (size_t r = row; r < siblings.size(); ++r)
        rename(siblings[r]);
    return true;
}

void MinimaTreeModel::rename(int id) {
    Node& n = nodes_[id];
    n.name = n.record.parent == 0
                 ? QStringLiteral("p%1").arg(n.row)
                 : QStringLiteral("%1.%2").arg(nodes_[n.record.parent].name).arg(n.row);
    emit dataChanged(indexOf(id, 0), indexOf(id, ColumnCount - 1));
    for (int child : n.children)
        rename(child);
}

bool MinimaTreeModel::updateRecord(const MinimumRecord& record) {
    if (!hasNode(record.id) || nodes_[record.id].record.parent != record.parent)
        return false;
    nodes_[record.id].record = record;
    emit dataChanged(indexOf(record.id, 0), indexOf(record.id, ColumnCount - 1));
    return true;
}

QString MinimaTreeModel::name(int id) const {
    return hasNode(id) ? nodes_[id].name : QString();
}

int MinimaTreeModel::minimaCount() const {
    int n = 0;
    for (const Node& node : nodes_)
        n += node.record.parent >= 0 && node.record.joined < 0 ? 1 : 0;
    return n;
}

int MinimaTreeModel::invalidCount() const {
    int n = 0;
    for (const Node& node : nodes_)
        n += node.record.invalid && node.record.joined < 0 ? 1 : 0;
    return n;
}

void MinimaTreeModel::setHidden(int id, bool hidden) {
    if (id <= 0 || !hasNode(id) || nodes_[id].hidden == hidden)
        return;
    nodes_[id].hidden = hidden;
    emit dataChanged(indexOf(id, 0), indexOf(id, ColumnCount - 1), {HiddenRole});
}

bool MinimaTreeModel::isHiddenOrUnderHidden(int id) const {
    for (; hasNode(id); id = nodes_[id].record.parent)
        if (nodes_[id].hidden)
            return true;
    return false;
}

QModelIndex MinimaTreeModel::indexOf(int id, int column) const {
    if (!hasNode(id) || column < 0 || column >= ColumnCount)
        return {};
    return createIndex(nodes_[id].row, column, static_cast<quintptr>(id));
}

int MinimaTreeModel::idOf(const QModelIndex& index) const {
    if (!index.isValid() || index.model() != this)
        return -1;
    return static_cast<int>(index.internalId());
}

QModelIndex MinimaTreeModel::index(int row, int column, const QModelIndex& parent) const {
    if (column < 0 || column >= ColumnCount || row < 0)
        return {};
    if (!parent.isValid())
        return row == 0 && !nodes_.empty() ? createIndex(0, column, quintptr(0)) : QModelIndex();
    if (parent.column() != 0)
        return {};
    const int p = idOf(parent);
    if (!hasNode(p) || row >= static_cast<int>(nodes_[p].children.size()))
        return {};
    return createIndex(row, column, static_cast<quintptr>(nodes_[p].children[row]));
}

QModelIndex MinimaTreeModel::parent(const QModelIndex& child) const {
    const int id = idOf(child);
    if (!hasNode(id) || nodes_[id].record.parent < 0)
        return {};
    return indexOf(nodes_[id].record.parent);
}

int MinimaTreeModel::rowCount(const QModelIndex& parent) const {
    if (!parent.isValid())
        return nodes_.empty() ? 0 : 1;
    if (parent.column() != 0)
        return 0;
    const int id = idOf(parent);
    return hasNode(id) ? static_cast<int>(nodes_[id].children.size()) : 0;
}

int MinimaTreeModel::columnCount(const QModelIndex&) const {
    return ColumnCount;
}

QVariant MinimaTreeModel::data(const QModelIndex& index, int role) const {
    const int id = idOf(index);
    if (!hasNode(id))
        return {};
    const MinimumRecord& r = nodes_[id].record;
    if (role == NodeIdRole)
        return id;
    if (role == HiddenRole)
        return nodes_[id].hidden;
    if (role == SortRole) {
        switch (index.column()) {
            case LevelColumn:
                return r.level;
            case CostColumn:
                return r.cost;
            case FoundColumn:
                return r.timeFound;
            default:
                return id;
        }
    }
    const bool root = r.parent < 0;
    if (role == Qt::TextAlignmentRole && index.column() >= CostColumn)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ForegroundRole && (r.invalid || r.cycling))
        return QColor(Qt::gray);
    if (role == Qt::DecorationRole && index.column() == 0 && marks_.count(id))
        return marks_.at(id);
    // The level in the convergence chart's colour for it: rows and curves
    // of one level are told by one colour.
    if (role == Qt::DecorationRole && index.column() == LevelColumn && !root)
        return convergenceColor(r.level);
    if (role == Qt::FontRole && id == expanding_) {
        QFont bold;
        bold.setBold(true);
        return bold;
    }
    if (role == Qt::ToolTipRole) {
        if (root)
            return tr("The root: expand it to find the minima of level 1");
        if (r.invalid)
            return tr("%1 collides in the scene as it is now (the scene changed since it was "
                      "found)")
                .arg(nodes_[id].name);
        if (r.cycling)
            return tr("%1 is a cycling minimum: robots loop about each other or about an "
                      "obstacle in it, or a robot turns a full turn about itself (shown "
                      "because 'Show cycling minima' is on)")
                .arg(nodes_[id].name);
        return tr("%1: level %2 (%3 dof), cost %4, found after %5 s, %6 waypoints, %7 children")
            .arg(nodes_[id].name)
            .arg(r.level + 1)
            .arg(r.dof)
            .arg(r.cost, 0, 'f', 4)
            .arg(r.timeFound, 0, 'f', 3)
            .arg(r.path.size())
            .arg(nodes_[id].children.size());
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
        case NameColumn:
            return r.invalid   ? tr("%1 (invalid)").arg(nodes_[id].name)
                   : r.cycling ? tr("%1 (cycling)").arg(nodes_[id].name)
                               : nodes_[id].name;
        case LevelColumn:
            if (id == expanding_)
                return tr("expanding…");
            return root ? QString() : tr("%1 (%2 dof)").arg(r.level + 1).arg(r.dof);
        case CostColumn:
            return root ? QString() : QString::number(r.cost, 'f', 3);
        case FoundColumn:
            return root ? QString() : tr("%1 s").arg(r.timeFound, 0, 'f', 2);
        default:
            return {};
    }
}

void MinimaTreeModel::setExpanding(int id) {
    const int before = expanding_;
    expanding_ = hasNode(id) ? id : -1;
    for (int n : {before, expanding_})
        if (hasNode(n))
            emit dataChanged(indexOf(n, 0), indexOf(n, columnCount() - 1));
}

void MinimaTreeModel::setMarks(const std::map<int, QColor>& colors) {
    std::set<int> changed;
    for (const auto& m : marks_)
        changed.insert(m.first);
    for (const auto& m : colors)
        changed.insert(m.first);
    marks_ = colors;
    for (int id : changed)
        if (hasNode(id))
            emit dataChanged(indexOf(id, 0), indexOf(id, 0), {Qt::DecorationRole});
}

QColor MinimaTreeModel::mark(int id) const {
    const auto it = marks_.find(id);
    return it == marks_.end() ? QColor() : it->second;
}

QVariant MinimaTreeModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal)
        return {};
    if (role == Qt::ToolTipRole) {
        switch (section) {
            case CostColumn:
                return tr(
                    "Path length in the level's configuration space (the metric of its "
                    "state space): comparable among minima of one level, not across "
                    "levels");
            case FoundColumn:
                return tr(
                    "Seconds since this tree was started (exploring and idle time alike) "
                    "when the minimum was found");
            default:
                return {};
        }
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (section) {
        case NameColumn:
            return tr("Minimum");
        case LevelColumn:
            return tr("Level");
        case CostColumn:
            return tr("Cost");
        case FoundColumn:
            return tr("Found at");
        default:
            return {};
    }
}

}  // namespace mex
