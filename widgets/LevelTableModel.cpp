#include "LevelTableModel.h"

#include <QUndoStack>
#include <algorithm>
#include <utility>

#include "BundleCommands.h"
#include "ChoiceDelegate.h"
#include "SpinBoxDelegate.h"
#include "bundle/FiberBundle.h"

namespace mex {

namespace {

/// Merge keys of SetComponentCommand: spin-box steps on one component merge.
constexpr int kRadiusMerge = 1;
constexpr int kLinksMerge = 2;

/// The radius column's range; the top only bounds what a spin box offers.
constexpr double kMaxRadius = 1000.0;

/// The spaces robot space \p own projects onto (itself first, then by size);
/// which ones qualify is the core's rule, projectionPrefix().
std::vector<SpaceSpec> offeredSpaces(const SpaceSpec& own) {
    std::vector<SpaceSpec> candidates = {{SpaceKind::SE3, 0},
                                         {SpaceKind::SE2, 0},
                                         {SpaceKind::R3, 0},
                                         {SpaceKind::R2, 0},
                                         {SpaceKind::Line, 0}};
    for (int j = own.joints - 1; j >= 1; --j)
        for (SpaceKind k : {SpaceKind::SE3Rn, SpaceKind::SE2Rn, SpaceKind::Rn, SpaceKind::SO2n})
            candidates.push_back({k, j});
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const SpaceSpec& a, const SpaceSpec& b) { return a.reals() > b.reals(); });
    std::vector<SpaceSpec> offered = {own};
    for (const SpaceSpec& s : candidates)
        if (s != own && projectionPrefix(s, own) >= 0)
            offered.push_back(s);
    return offered;
}

/// \p current if it fits \p g, otherwise the first of \p offered that does (or
/// \p current): a new geometry keeps the component admissible where it can.
SpaceSpec spaceFor(const std::vector<SpaceSpec>& offered, const SpaceSpec& current,
                   const GeometrySpec& g, int dof) {
    if (spaceFitsGeometry(current, g, dof))
        return current;
    for (const SpaceSpec& s : offered)
        if (spaceFitsGeometry(s, g, dof))
            return s;
    return current;
}

bool isPlanar(const SpaceSpec& s) {
    return s.kind == SpaceKind::R2 || s.kind == SpaceKind::SE2 || s.kind == SpaceKind::SE2Rn;
}

}  // namespace

LevelTableModel::LevelTableModel(BundleDocument* doc, QUndoStack* undo, QObject* parent)
    : QAbstractTableModel(parent), doc_(doc), undo_(undo) {
    // Views repaint on any change of the document; which level to show after
    // it is showLevel()'s business.
    connect(doc, &BundleDocument::edited, this, [this](int bundle, int) {
        if (bundle == bundle_)
            emitAllChanged();
    });
    connect(doc, &BundleDocument::bundlesChanged, this, &LevelTableModel::emitAllChanged);
}

void LevelTableModel::setScene(std::shared_ptr<const Scene> scene) {
    beginResetModel();
    scene_ = std::move(scene);
    bundle_ = level_ = -1;
    rows_.clear();
    if (scene_)
        for (const Robot& robot : scene_->robots) {
            Row row;
            row.geometries = QStringList{
                tr("full"), isPlanar(robot.space) ? tr("disk") : tr("sphere"), tr("first links")};
            row.spaces = offeredSpaces(robot.space);
            rows_.push_back(row);
        }
    endResetModel();
}

void LevelTableModel::showLevel(int bundle, int level) {
    bundle_ = bundle;
    level_ = level;
    rememberShownValues();
    emitAllChanged();
}

bool LevelTableModel::levelShown() const {
    return scene_ && doc_ && bundle_ >= 0 && bundle_ < doc_->count() && level_ >= 0 &&
           level_ < static_cast<int>(doc_->bundle(bundle_).levels.size());
}

bool LevelTableModel::isEditable() const {
    return levelShown() && level_ + 1 < static_cast<int>(doc_->bundle(bundle_).levels.size());
}

std::optional<ComponentSpec> LevelTableModel::component(int robot) const {
    return levelShown() ? doc_->component(bundle_, level_, robot) : std::nullopt;
}

SpaceSpec LevelTableModel::spaceShown(int robot) const {
    const std::optional<ComponentSpec> c = component(robot);
    return c ? c->space : scene_->robots[robot].space;
}

void LevelTableModel::rememberShownValues() {
    for (int i = 0; i < static_cast<int>(rows_.size()); ++i)
        if (const std::optional<ComponentSpec> c = component(i)) {
            if (c->geometry.kind == GeometrySpec::Kind::Sphere)
                rows_[i].radius = c->geometry.radius;
            if (c->geometry.kind == GeometrySpec::Kind::Links)
                rows_[i].links = c->geometry.links;
        }
}

void LevelTableModel::emitAllChanged() {
    if (rowCount() > 0)
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

int LevelTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int LevelTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant LevelTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const int robot = index.row();
    const Row& row = rows_[robot];
    const std::optional<ComponentSpec> c = component(robot);
    const GeometrySpec g = c ? c->geometry : GeometrySpec{};
    const bool display = role == Qt::DisplayRole;
    switch (index.column()) {
        case RobotColumn:
            if (display)
                return QString::fromStdString(scene_->robots[robot].name);
            break;
        case PresentColumn:
            if (role == Qt::CheckStateRole)
                return c ? Qt::Checked : Qt::Unchecked;
            if (role == Qt::ToolTipRole)
                return tr("Whether the robot is on this level");
            break;
        case GeometryColumn:
            if (display)
                return row.geometries.value(static_cast<int>(g.kind));
            if (role == Qt::EditRole)
                return static_cast<int>(g.kind);
            if (role == ChoiceDelegate::ChoicesRole)
                return row.geometries;
            break;
        case RadiusColumn:
            if (display && g.kind == GeometrySpec::Kind::Sphere)
                return g.radius > 0 ? QString::number(g.radius) : tr("largest");
            if (role == Qt::EditRole)
                return g.kind == GeometrySpec::Kind::Sphere ? g.radius : row.radius;
            if (role == SpinBoxDelegate::MinimumRole)
                return 0.0;
            if (role == SpinBoxDelegate::MaximumRole)
                return kMaxRadius;
            if (role == Qt::ToolTipRole)
                return tr("Proxy radius; 'largest' fits the largest one inside the robot");
            break;
        case LinksColumn:
            if (display && g.kind == GeometrySpec::Kind::Links)
                return g.links;
            if (role == Qt::EditRole)
                return g.kind == GeometrySpec::Kind::Links ? g.links : row.links;
            if (role == SpinBoxDelegate::MinimumRole)
                return 0;
            if (role == SpinBoxDelegate::MaximumRole)
                return scene_->robots[robot].model->dof();
            if (role == Qt::ToolTipRole)
                return tr("Number of joints kept (root and the links they move)");
            break;
        case SpaceColumn: {
            const SpaceSpec s = spaceShown(robot);
            if (display)
                return QString::fromStdString(s.name());
            if (role == Qt::EditRole) {
                const auto found = std::find(row.spaces.begin(), row.spaces.end(), s);
                return found == row.spaces.end() ? -1
                                                 : static_cast<int>(found - row.spaces.begin());
            }
            if (role == ChoiceDelegate::ChoicesRole) {
                QStringList names;
                for (const SpaceSpec& offered : row.spaces)
                    names << QString::fromStdString(offered.name());
                return names;
            }
            if (role == Qt::ToolTipRole)
                return tr("Spaces that are projections of the robot's own space");
            break;
        }
        default:
            break;
    }
    return {};
}

Qt::ItemFlags LevelTableModel::flags(const QModelIndex& index) const {
    if (!index.isValid() || index.row() >= rowCount())
        return Qt::NoItemFlags;
    const Qt::ItemFlags editable =
        Qt::ItemIsEnabled | Qt::ItemIsEditable | Qt::ItemNeverHasChildren;
    const Qt::ItemFlags disabled = Qt::ItemNeverHasChildren;
    const std::optional<ComponentSpec> c = component(index.row());
    const bool on = isEditable() && c.has_value();
    switch (index.column()) {
        case RobotColumn:
            return Qt::ItemIsEnabled | Qt::ItemNeverHasChildren;
        case PresentColumn:
            return Qt::ItemIsUserCheckable | (isEditable() ? Qt::ItemIsEnabled : Qt::NoItemFlags) |
                   Qt::ItemNeverHasChildren;
        case GeometryColumn:
        case SpaceColumn:
            return on ? editable : disabled;
        case RadiusColumn:
            return on && c->geometry.kind == GeometrySpec::Kind::Sphere ? editable : disabled;
        case LinksColumn:
            return on && c->geometry.kind == GeometrySpec::Kind::Links ? editable : disabled;
        default:
            return disabled;
    }
}

QVariant LevelTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
        case RobotColumn:
            return tr("Robot");
        case PresentColumn:
            return tr("Present");
        case GeometryColumn:
            return tr("Geometry");
        case RadiusColumn:
            return tr("Radius");
        case LinksColumn:
            return tr("Links");
        case SpaceColumn:
            return tr("Space");
        default:
            return {};
    }
}

bool LevelTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || index.row() >= rowCount() || !(flags(index) & Qt::ItemIsEnabled))
        return false;
    const int robot = index.row();
    switch (index.column()) {
        case PresentColumn:
            return role == Qt::CheckStateRole &&
                   setPresent(robot, value.toInt() == static_cast<int>(Qt::Checked));
        case GeometryColumn:
            return role == Qt::EditRole && setGeometry(robot, value.toInt());
        case RadiusColumn:
            return role == Qt::EditRole && setRadius(robot, value.toDouble());
        case LinksColumn:
            return role == Qt::EditRole && setLinks(robot, value.toInt());
        case SpaceColumn:
            return role == Qt::EditRole && setSpace(robot, value.toInt());
        default:
            return false;
    }
}

bool LevelTableModel::setPresent(int robot, bool present) {
    const std::optional<ComponentSpec> before = component(robot);
    if (before.has_value() == present)
        return true;
    if (!present) {
        undo_->push(new SetComponentCommand(doc_, bundle_, level_, robot, std::nullopt));
        return true;
    }
    // The robot as it is on the next level keeps the step to that level admissible.
    std::optional<ComponentSpec> c = doc_->component(bundle_, level_ + 1, robot);
    if (!c) {
        c = ComponentSpec{};
        c->robot = robot;
        c->space = scene_->robots[robot].space;
    }
    undo_->push(new SetComponentCommand(doc_, bundle_, level_, robot, c));
    return true;
}

bool LevelTableModel::setGeometry(int robot, int kind) {
    std::optional<ComponentSpec> c = component(robot);
    if (!c || kind < 0 || kind >= rows_[robot].geometries.size())
        return false;
    GeometrySpec g;
    g.kind = static_cast<GeometrySpec::Kind>(kind);
    if (g.kind == GeometrySpec::Kind::Sphere)
        g.radius = rows_[robot].radius;
    if (g.kind == GeometrySpec::Kind::Links)
        g.links = rows_[robot].links;
    c->geometry = g;
    c->space = spaceFor(rows_[robot].spaces, c->space, g, scene_->robots[robot].model->dof());
    edit(robot, *c, 0);
    return true;
}

bool LevelTableModel::setRadius(int robot, double radius) {
    std::optional<ComponentSpec> c = component(robot);
    if (!c || c->geometry.kind != GeometrySpec::Kind::Sphere || radius < 0.0 || radius > kMaxRadius)
        return false;
    c->geometry.radius = radius;
    rows_[robot].radius = radius;
    edit(robot, *c, kRadiusMerge);
    return true;
}

bool LevelTableModel::setLinks(int robot, int links) {
    std::optional<ComponentSpec> c = component(robot);
    const int dof = scene_->robots[robot].model->dof();
    if (!c || c->geometry.kind != GeometrySpec::Kind::Links || links < 0 || links > dof)
        return false;
    c->geometry.links = links;
    c->space = spaceFor(rows_[robot].spaces, c->space, c->geometry, dof);
    rows_[robot].links = links;
    edit(robot, *c, kLinksMerge);
    return true;
}

bool LevelTableModel::setSpace(int robot, int choice) {
    std::optional<ComponentSpec> c = component(robot);
    if (!c || choice < 0 || choice >= static_cast<int>(rows_[robot].spaces.size()))
        return false;
    c->space = rows_[robot].spaces[choice];
    edit(robot, *c, 0);
    return true;
}

void LevelTableModel::edit(int robot, const ComponentSpec& component, int mergeKey) {
    // An unchanged component is no edit: nothing to undo.
    const std::optional<ComponentSpec> before = this->component(robot);
    if (before && sameComponent(*before, component))
        return;
    undo_->push(new SetComponentCommand(doc_, bundle_, level_, robot, component, mergeKey));
}

}  // namespace mex
