#include "FiberBundleEditor.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableWidget>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <exception>

#include "bundle/FiberBundle.h"
#include "io/JsonExport.h"
#include "io/SceneFileEdit.h"

namespace mex {

namespace {

enum Column { RobotColumn, PresentColumn, GeometryColumn, RadiusColumn, LinksColumn, SpaceColumn };

/// Merge keys of SetComponentCommand: spin-box steps on one component merge.
constexpr int kRadiusMerge = 1;
constexpr int kLinksMerge = 2;

/// The spaces robot space \p own projects onto (itself first, then by size).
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

/// Joints the geometry \p g of a robot with \p dof joints moves.
int geometryJoints(const GeometrySpec& g, int dof) {
    switch (g.kind) {
        case GeometrySpec::Kind::Full:
            return dof;
        case GeometrySpec::Kind::Links:
            return g.links;
        case GeometrySpec::Kind::Sphere:
            return 0;
    }
    return dof;
}

/// Whether space \p s fits geometry \p g (as many joints; a sphere needs a moving base).
bool spaceFits(const SpaceSpec& s, const GeometrySpec& g, int dof) {
    if (std::max(0, s.joints) != geometryJoints(g, dof))
        return false;
    return g.kind != GeometrySpec::Kind::Sphere || s.hasMovingBase();
}

/// \p current if it fits \p g, otherwise the first of \p offered that does (or \p current).
SpaceSpec spaceFor(const std::vector<SpaceSpec>& offered, const SpaceSpec& current,
                   const GeometrySpec& g, int dof) {
    if (spaceFits(current, g, dof))
        return current;
    for (const SpaceSpec& s : offered)
        if (spaceFits(s, g, dof))
            return s;
    return current;
}

/// Whether \p spec is admissible on \p scene; \p message gets the first problem.
bool checkBundle(const Scene& scene, const BundleSpec& spec, QString* message) {
    for (std::size_t k = 0; k < spec.levels.size(); ++k)
        if (spec.levels[k].components.empty()) {
            *message = QStringLiteral("bundle '%1', level %2 has no robots")
                           .arg(QString::fromStdString(spec.name))
                           .arg(k + 1);
            return false;
        }
    Diagnostics d;
    try {
        if (FiberBundle::build(scene, spec, d)) {
            *message = FiberBundleEditor::tr("admissible");
            return true;
        }
    } catch (const std::exception& e) {
        *message = QString::fromStdString(e.what());
        return false;
    }
    for (const Diagnostic& m : d.all())
        if (m.severity == Diagnostic::Severity::Error) {
            *message = QString::fromStdString(m.message);
            return false;
        }
    *message = FiberBundleEditor::tr("not admissible");
    return false;
}

QString componentSummary(const Scene& scene, const ComponentSpec& c) {
    const Robot& r = scene.robots[c.robot];
    QString text = QString::fromStdString(r.name);
    if (c.geometry.kind == GeometrySpec::Kind::Full && c.space == r.space)
        return text;
    QString g;
    switch (c.geometry.kind) {
        case GeometrySpec::Kind::Full:
            g = QStringLiteral("full");
            break;
        case GeometrySpec::Kind::Sphere:
            g = c.geometry.radius > 0 ? QStringLiteral("sphere %1").arg(c.geometry.radius)
                                      : QStringLiteral("sphere");
            break;
        case GeometrySpec::Kind::Links:
            g = QStringLiteral("links %1").arg(c.geometry.links);
            break;
    }
    return text + QStringLiteral(" [%1, %2]").arg(g, QString::fromStdString(c.space.name()));
}

}  // namespace

FiberBundleEditor::FiberBundleEditor(QWidget* parent)
    : QWidget(parent), doc_(new BundleDocument(this)), undo_(new QUndoStack(this)) {
    bundleCombo_ = new QComboBox(this);
    bundleCombo_->setObjectName(QStringLiteral("bundleCombo"));
    bundleCombo_->setToolTip(tr("The scene's fiber-bundle sequences"));
    nameEdit_ = new QLineEdit(this);
    nameEdit_->setObjectName(QStringLiteral("nameEdit"));
    nameEdit_->setToolTip(tr("Name of the sequence (Enter renames it)"));
    newButton_ = new QPushButton(tr("New"), this);
    newButton_->setObjectName(QStringLiteral("newBundleButton"));
    newButton_->setToolTip(tr("A new sequence holding only the full problem"));

    levelList_ = new QListWidget(this);
    levelList_->setObjectName(QStringLiteral("levelList"));
    levelList_->setToolTip(tr("Levels, base first; the last is the full problem"));
    addButton_ = new QPushButton(tr("Add"), this);
    addButton_->setObjectName(QStringLiteral("addLevelButton"));
    addButton_->setToolTip(tr("Insert a copy of the selected level before it"));
    removeButton_ = new QPushButton(tr("Remove"), this);
    removeButton_->setObjectName(QStringLiteral("removeLevelButton"));
    upButton_ = new QPushButton(tr("Up"), this);
    upButton_->setObjectName(QStringLiteral("upButton"));
    downButton_ = new QPushButton(tr("Down"), this);
    downButton_->setObjectName(QStringLiteral("downButton"));

    table_ = new QTableWidget(0, 6, this);
    table_->setObjectName(QStringLiteral("componentTable"));
    table_->setHorizontalHeaderLabels(
        {tr("Robot"), tr("Present"), tr("Geometry"), tr("Radius"), tr("Links"), tr("Space")});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->verticalHeader()->hide();
    table_->setSelectionMode(QAbstractItemView::NoSelection);

    admissibility_ = new QLabel(this);
    admissibility_->setObjectName(QStringLiteral("admissibilityLabel"));
    admissibility_->setWordWrap(true);
    admissibility_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    QAction* undoAction = undo_->createUndoAction(this, tr("Undo"));
    undoAction->setShortcut(QKeySequence::Undo);
    undoAction->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    QAction* redoAction = undo_->createRedoAction(this, tr("Redo"));
    redoAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    redoAction->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    addAction(undoAction);
    addAction(redoAction);
    auto* undoButton = new QToolButton(this);
    undoButton->setObjectName(QStringLiteral("undoButton"));
    undoButton->setDefaultAction(undoAction);
    auto* redoButton = new QToolButton(this);
    redoButton->setObjectName(QStringLiteral("redoButton"));
    redoButton->setDefaultAction(redoAction);
    applyButton_ = new QPushButton(tr("Apply"), this);
    applyButton_->setObjectName(QStringLiteral("applyButton"));
    applyButton_->setToolTip(tr("Explore with this sequence"));
    saveButton_ = new QPushButton(tr("Save"), this);
    saveButton_->setObjectName(QStringLiteral("saveButton"));
    saveButton_->setToolTip(tr("Write every sequence into the scene file"));
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("statusLabel"));
    status_->setWordWrap(true);

    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Sequence"), this));
    top->addWidget(bundleCombo_, 1);
    top->addWidget(nameEdit_, 1);
    top->addWidget(newButton_);
    auto* levelButtons = new QVBoxLayout;
    for (QPushButton* b : {addButton_, removeButton_, upButton_, downButton_})
        levelButtons->addWidget(b);
    levelButtons->addStretch(1);
    auto* levels = new QHBoxLayout;
    levels->addWidget(levelList_, 1);
    levels->addLayout(levelButtons);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(undoButton);
    bottom->addWidget(redoButton);
    bottom->addStretch(1);
    bottom->addWidget(applyButton_);
    bottom->addWidget(saveButton_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addLayout(levels, 1);
    layout->addWidget(table_, 2);
    layout->addWidget(admissibility_);
    layout->addLayout(bottom);
    layout->addWidget(status_);

    connect(bundleCombo_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            &FiberBundleEditor::selectBundle);
    connect(nameEdit_, &QLineEdit::editingFinished, this, &FiberBundleEditor::renameBundle);
    connect(newButton_, &QPushButton::clicked, this, &FiberBundleEditor::newBundle);
    connect(levelList_, &QListWidget::currentRowChanged, this, [this](int row) {
        if (row < 0)
            return;
        level_ = row;
        refreshRows();
    });
    connect(addButton_, &QPushButton::clicked, this, &FiberBundleEditor::addLevel);
    connect(removeButton_, &QPushButton::clicked, this, &FiberBundleEditor::removeLevel);
    connect(upButton_, &QPushButton::clicked, this, [this] { moveLevel(-1); });
    connect(downButton_, &QPushButton::clicked, this, [this] { moveLevel(+1); });
    connect(applyButton_, &QPushButton::clicked, this, &FiberBundleEditor::apply);
    connect(saveButton_, &QPushButton::clicked, this, &FiberBundleEditor::save);
    connect(doc_, &BundleDocument::edited, this, &FiberBundleEditor::onEdited);
    connect(doc_, &BundleDocument::bundlesChanged, this, &FiberBundleEditor::onBundlesChanged);
    refresh();
}

void FiberBundleEditor::setScene(const Scene& scene, const QString& scenePath) {
    scene_ = scene;
    scenePath_ = scenePath;
    undo_->clear();
    std::vector<BundleSpec> bundles = scene.bundles;
    if (bundles.empty() && !scene.robots.empty())
        bundles.push_back(scene.fullBundle());
    // The editor's invariant (and the loader's): every sequence ends with the full problem.
    const LevelSpec full = scene.fullBundle().levels.front();
    for (BundleSpec& b : bundles) {
        bool isFull =
            !b.levels.empty() && b.levels.back().components.size() == full.components.size();
        for (std::size_t i = 0; isFull && i < full.components.size(); ++i)
            isFull = sameComponent(b.levels.back().components[i], full.components[i]);
        if (!isFull)
            b.levels.push_back(full);
    }
    current_ = bundles.empty() ? -1 : 0;
    level_ = 0;
    buildRows();
    showStatus(QString(), false);
    doc_->reset(std::move(bundles));
    undo_->setClean();
}

BundleSpec FiberBundleEditor::currentBundle() const {
    if (current_ < 0 || current_ >= doc_->count())
        return {};
    return doc_->bundle(current_);
}

QUndoStack* FiberBundleEditor::undoStack() {
    return undo_;
}

bool FiberBundleEditor::isAdmissible() const {
    return admissible_;
}

QString FiberBundleEditor::admissibilityMessage() const {
    return message_;
}

void FiberBundleEditor::buildRows() {
    table_->clearContents();
    table_->setRowCount(static_cast<int>(scene_.robots.size()));
    rows_.clear();
    for (int i = 0; i < static_cast<int>(scene_.robots.size()); ++i) {
        const Robot& robot = scene_.robots[i];
        const SpaceKind k = robot.space.kind;
        const bool planar = k == SpaceKind::R2 || k == SpaceKind::SE2 || k == SpaceKind::SE2Rn;
        RobotRow row;
        auto* name = new QTableWidgetItem(QString::fromStdString(robot.name));
        name->setFlags(Qt::ItemIsEnabled);
        table_->setItem(i, RobotColumn, name);
        row.present = new QCheckBox(table_);
        row.present->setToolTip(tr("Whether the robot is on this level"));
        row.geometry = new QComboBox(table_);
        row.geometry->addItems({tr("full"), planar ? tr("disk") : tr("sphere"), tr("first links")});
        row.radius = new QDoubleSpinBox(table_);
        row.radius->setRange(0.0, 1000.0);
        row.radius->setDecimals(4);
        row.radius->setSingleStep(0.01);
        row.radius->setSpecialValueText(tr("largest"));
        row.radius->setKeyboardTracking(false);
        row.radius->setToolTip(tr("Proxy radius; 'largest' fits the largest one inside the robot"));
        row.links = new QSpinBox(table_);
        row.links->setRange(0, robot.model->dof());
        row.links->setKeyboardTracking(false);
        row.links->setToolTip(tr("Number of joints kept (root and the links they move)"));
        row.space = new QComboBox(table_);
        row.space->setToolTip(tr("Spaces that are projections of the robot's own space"));
        row.spaces = offeredSpaces(robot.space);
        for (const SpaceSpec& s : row.spaces)
            row.space->addItem(QString::fromStdString(s.name()));
        table_->setCellWidget(i, PresentColumn, row.present);
        table_->setCellWidget(i, GeometryColumn, row.geometry);
        table_->setCellWidget(i, RadiusColumn, row.radius);
        table_->setCellWidget(i, LinksColumn, row.links);
        table_->setCellWidget(i, SpaceColumn, row.space);
        connect(row.present, &QCheckBox::toggled, this, [this, i](bool on) { setPresent(i, on); });
        connect(row.geometry, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
                [this, i] { setGeometry(i); });
        connect(row.radius, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
                [this, i] { setRadius(i); });
        connect(row.links, QOverload<int>::of(&QSpinBox::valueChanged), this,
                [this, i] { setLinks(i); });
        connect(row.space, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
                [this, i] { setSpace(i); });
        rows_.push_back(row);
    }
}

void FiberBundleEditor::selectBundle(int index) {
    if (index < 0 || index >= doc_->count() || index == current_)
        return;
    current_ = index;
    level_ = 0;
    refresh();
    emit changed();
}

bool FiberBundleEditor::selectBundleNamed(const std::string& name) {
    for (int i = 0; i < doc_->count(); ++i)
        if (doc_->bundle(i).name == name) {
            selectBundle(i);
            return true;
        }
    return false;
}

void FiberBundleEditor::onEdited(int bundle, int level) {
    if (bundle != current_) {
        current_ = bundle;
        level_ = 0;
    }
    if (level >= 0)
        level_ = level;
    refresh();
    emit changed();
}

void FiberBundleEditor::onBundlesChanged() {
    {
        const QSignalBlocker block(bundleCombo_);
        bundleCombo_->clear();
        for (const BundleSpec& b : doc_->bundles())
            bundleCombo_->addItem(QString::fromStdString(b.name));
    }
    current_ = std::min(current_, doc_->count() - 1);
    if (current_ < 0 && doc_->count() > 0)
        current_ = 0;
    refresh();
    emit changed();
}

int FiberBundleEditor::lastLevel() const {
    if (current_ < 0)
        return -1;
    return static_cast<int>(doc_->bundle(current_).levels.size()) - 1;
}

void FiberBundleEditor::refresh() {
    const bool have = current_ >= 0;
    level_ = std::clamp(level_, 0, std::max(0, lastLevel()));
    {
        const QSignalBlocker block(bundleCombo_);
        bundleCombo_->setCurrentIndex(current_);
    }
    nameEdit_->setText(have ? QString::fromStdString(doc_->bundle(current_).name) : QString());
    nameEdit_->setEnabled(have);
    newButton_->setEnabled(!scene_.robots.empty());
    refreshLevels();
    refreshRows();
    checkAdmissibility();
}

void FiberBundleEditor::refreshLevels() {
    const QSignalBlocker block(levelList_);
    levelList_->clear();
    if (current_ < 0)
        return;
    const BundleSpec& b = doc_->bundle(current_);
    for (int k = 0; k < static_cast<int>(b.levels.size()); ++k) {
        QString text;
        if (k == lastLevel()) {
            text = tr("%1: full problem").arg(k + 1);
        } else {
            QStringList parts;
            for (const ComponentSpec& c : b.levels[k].components)
                parts << componentSummary(scene_, c);
            text = QStringLiteral("%1: %2").arg(k + 1).arg(parts.isEmpty() ? tr("(no robots)")
                                                                           : parts.join(", "));
        }
        levelList_->addItem(text);
    }
    levelList_->setCurrentRow(level_);
}

void FiberBundleEditor::refreshRows() {
    const bool have = current_ >= 0 && lastLevel() >= 0;
    const bool editable = have && level_ < lastLevel();
    addButton_->setEnabled(have);
    removeButton_->setEnabled(editable);
    upButton_->setEnabled(editable && level_ > 0);
    downButton_->setEnabled(editable && level_ + 1 < lastLevel());
    for (int i = 0; i < static_cast<int>(rows_.size()); ++i) {
        RobotRow& row = rows_[i];
        const std::optional<ComponentSpec> c =
            have ? doc_->component(current_, level_, i) : std::nullopt;
        const QSignalBlocker b1(row.present), b2(row.geometry), b3(row.radius), b4(row.links),
            b5(row.space);
        row.present->setChecked(c.has_value());
        row.present->setEnabled(editable);
        const bool on = editable && c.has_value();
        const GeometrySpec g = c ? c->geometry : GeometrySpec{};
        row.geometry->setCurrentIndex(static_cast<int>(g.kind));
        row.geometry->setEnabled(on);
        if (g.kind == GeometrySpec::Kind::Sphere && row.radius->value() != g.radius)
            row.radius->setValue(g.radius);
        row.radius->setEnabled(on && g.kind == GeometrySpec::Kind::Sphere);
        if (g.kind == GeometrySpec::Kind::Links && row.links->value() != g.links)
            row.links->setValue(g.links);
        row.links->setEnabled(on && g.kind == GeometrySpec::Kind::Links);
        int space = -1;
        const SpaceSpec s = c ? c->space : scene_.robots[i].space;
        for (int j = 0; j < static_cast<int>(row.spaces.size()); ++j)
            if (row.spaces[j] == s)
                space = j;
        row.space->setCurrentIndex(space);
        row.space->setEnabled(on);
    }
}

void FiberBundleEditor::checkAdmissibility() {
    if (current_ < 0) {
        admissible_ = false;
        message_ = tr("no scene");
    } else {
        admissible_ = checkBundle(scene_, doc_->bundle(current_), &message_);
    }
    admissibility_->setText(message_);
    admissibility_->setStyleSheet(admissible_ ? QStringLiteral("color: #1a7f37;")
                                              : QStringLiteral("color: #cf222e;"));
    applyButton_->setEnabled(admissible_);
    saveButton_->setEnabled(current_ >= 0 && !scenePath_.isEmpty());
}

void FiberBundleEditor::newBundle() {
    if (scene_.robots.empty())
        return;
    std::string name;
    for (int n = 1; name.empty() || doc_->indexOf(name) >= 0; ++n)
        name = "sequence-" + std::to_string(n);
    BundleSpec spec = scene_.fullBundle();
    spec.name = name;
    undo_->push(new AddBundleCommand(doc_, doc_->count(), spec));
    nameEdit_->setFocus();
    nameEdit_->selectAll();
}

void FiberBundleEditor::renameBundle() {
    if (current_ < 0)
        return;
    const std::string old = doc_->bundle(current_).name;
    const std::string name = nameEdit_->text().trimmed().toStdString();
    if (name == old)
        return;
    if (name.empty() || doc_->indexOf(name) >= 0) {
        showStatus(
            name.empty()
                ? tr("a sequence needs a name")
                : tr("a sequence called '%1' exists already").arg(QString::fromStdString(name)),
            true);
        nameEdit_->setText(QString::fromStdString(old));
        return;
    }
    undo_->push(new RenameBundleCommand(doc_, current_, name));
}

void FiberBundleEditor::addLevel() {
    if (current_ < 0 || lastLevel() < 0)
        return;
    // A copy of the selected level, inserted before it: admissible as long as that level is.
    const LevelSpec copy = doc_->bundle(current_).levels[level_];
    undo_->push(new AddLevelCommand(doc_, current_, level_, copy));
}

void FiberBundleEditor::removeLevel() {
    if (current_ < 0 || level_ >= lastLevel())
        return;
    undo_->push(new RemoveLevelCommand(doc_, current_, level_));
}

void FiberBundleEditor::moveLevel(int delta) {
    const int to = level_ + delta;
    if (current_ < 0 || level_ >= lastLevel() || to < 0 || to >= lastLevel())
        return;
    undo_->push(new MoveLevelCommand(doc_, current_, level_, to));
}

void FiberBundleEditor::setPresent(int robot, bool present) {
    if (current_ < 0 || level_ >= lastLevel())
        return;
    if (!present) {
        undo_->push(new SetComponentCommand(doc_, current_, level_, robot, std::nullopt));
        return;
    }
    // The robot as it is on the next level keeps the step to that level admissible.
    std::optional<ComponentSpec> c = doc_->component(current_, level_ + 1, robot);
    if (!c) {
        c = ComponentSpec{};
        c->robot = robot;
        c->space = scene_.robots[robot].space;
    }
    undo_->push(new SetComponentCommand(doc_, current_, level_, robot, c));
}

void FiberBundleEditor::setGeometry(int robot) {
    if (current_ < 0 || level_ >= lastLevel())
        return;
    std::optional<ComponentSpec> c = doc_->component(current_, level_, robot);
    if (!c)
        return;
    const RobotRow& row = rows_[robot];
    GeometrySpec g;
    g.kind = static_cast<GeometrySpec::Kind>(row.geometry->currentIndex());
    if (g.kind == GeometrySpec::Kind::Sphere)
        g.radius = row.radius->value();
    if (g.kind == GeometrySpec::Kind::Links)
        g.links = row.links->value();
    c->geometry = g;
    c->space = spaceFor(row.spaces, c->space, g, scene_.robots[robot].model->dof());
    editComponent(robot, *c, 0);
}

void FiberBundleEditor::setRadius(int robot) {
    if (current_ < 0 || level_ >= lastLevel())
        return;
    std::optional<ComponentSpec> c = doc_->component(current_, level_, robot);
    if (!c || c->geometry.kind != GeometrySpec::Kind::Sphere)
        return;
    c->geometry.radius = rows_[robot].radius->value();
    editComponent(robot, *c, kRadiusMerge);
}

void FiberBundleEditor::setLinks(int robot) {
    if (current_ < 0 || level_ >= lastLevel())
        return;
    std::optional<ComponentSpec> c = doc_->component(current_, level_, robot);
    if (!c || c->geometry.kind != GeometrySpec::Kind::Links)
        return;
    c->geometry.links = rows_[robot].links->value();
    c->space =
        spaceFor(rows_[robot].spaces, c->space, c->geometry, scene_.robots[robot].model->dof());
    editComponent(robot, *c, kLinksMerge);
}

void FiberBundleEditor::setSpace(int robot) {
    if (current_ < 0 || level_ >= lastLevel())
        return;
    std::optional<ComponentSpec> c = doc_->component(current_, level_, robot);
    const int index = rows_[robot].space->currentIndex();
    if (!c || index < 0)
        return;
    c->space = rows_[robot].spaces[index];
    editComponent(robot, *c, 0);
}

void FiberBundleEditor::editComponent(int robot, const ComponentSpec& component, int mergeKey) {
    const std::optional<ComponentSpec> before = doc_->component(current_, level_, robot);
    if (before && sameComponent(*before, component))
        return;
    undo_->push(new SetComponentCommand(doc_, current_, level_, robot, component, mergeKey));
}

void FiberBundleEditor::apply() {
    if (!admissible_)
        return;
    emit applyRequested(currentBundle());
}

void FiberBundleEditor::save() {
    if (scenePath_.isEmpty()) {
        showStatus(tr("no scene file to save into"), true);
        return;
    }
    for (const BundleSpec& b : doc_->bundles()) {
        QString message;
        if (!checkBundle(scene_, b, &message)) {
            showStatus(tr("not saved: sequence '%1' is not admissible: %2")
                           .arg(QString::fromStdString(b.name), message),
                       true);
            return;
        }
    }
    QFile file(scenePath_);
    if (!file.open(QIODevice::ReadOnly)) {
        showStatus(tr("not saved: cannot read %1: %2").arg(scenePath_, file.errorString()), true);
        return;
    }
    const QByteArray bytes = file.readAll();
    file.close();
    std::string error;
    const std::string text =
        replaceBundles(std::string(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                       doc_->bundles(), scene_, &error);
    if (text.empty()) {
        showStatus(tr("not saved: %1").arg(QString::fromStdString(error)), true);
        return;
    }
    if (!writeFileAtomically(scenePath_.toStdString(), text, &error)) {
        showStatus(tr("not saved: %1").arg(QString::fromStdString(error)), true);
        return;
    }
    undo_->setClean();
    showStatus(tr("saved to %1").arg(scenePath_), false);
    emit saved(scenePath_);
}

void FiberBundleEditor::showStatus(const QString& text, bool error) {
    status_->setText(text);
    status_->setStyleSheet(error ? QStringLiteral("color: #cf222e;") : QString());
}

}  // namespace mex
