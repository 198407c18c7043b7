#include "FiberBundleEditor.h"

#include <QAction>
#include <QComboBox>
#include <QFile>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableView>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <memory>

#include "BundleCommands.h"
#include "BundleSummary.h"
#include "ChoiceDelegate.h"
#include "LevelTableModel.h"
#include "SpinBoxDelegate.h"

namespace mex {

FiberBundleEditor::FiberBundleEditor(QWidget* parent)
    : QWidget(parent),
      doc_(new BundleDocument(this)),
      undo_(new QUndoStack(this)),
      model_(new LevelTableModel(doc_, undo_, this)) {
    // Tests find the widgets by object name.
    const auto button = [this](const QString& text, const char* name, const QString& tip) {
        auto* b = new QPushButton(text, this);
        b->setObjectName(QLatin1String(name));
        b->setToolTip(tip);
        return b;
    };
    bundleCombo_ = new QComboBox(this);
    bundleCombo_->setObjectName(QStringLiteral("bundleCombo"));
    bundleCombo_->setToolTip(tr("The scene's fiber-bundle sequences"));
    nameEdit_ = new QLineEdit(this);
    nameEdit_->setObjectName(QStringLiteral("nameEdit"));
    nameEdit_->setToolTip(tr("Name of the sequence (Enter renames it)"));
    newButton_ =
        button(tr("New"), "newBundleButton", tr("A new sequence holding only the full problem"));
    deleteButton_ = button(tr("Delete"), "deleteBundleButton",
                           tr("Delete this sequence (undoable; Save removes it from the file)"));
    exploredLabel_ = new QLabel(this);
    exploredLabel_->setObjectName(QStringLiteral("exploredLabel"));
    exploredLabel_->setWordWrap(true);
    exploredLabel_->setStyleSheet(QStringLiteral("color: #9a6700;"));
    exploredLabel_->hide();
    suggestButton_ = button(tr("Suggest..."), "suggestButton",
                            tr("Sequences proposed from the scene, ranked by trial explorations"));

    levelList_ = new QListWidget(this);
    levelList_->setObjectName(QStringLiteral("levelList"));
    levelList_->setToolTip(tr("Levels, base first; the last is the full problem"));
    addButton_ =
        button(tr("Add"), "addLevelButton",
               tr("Insert a copy of the selected level before it, to change: a level that repeats "
                  "the one below it is not admissible"));
    removeButton_ = button(tr("Remove"), "removeLevelButton", QString());
    upButton_ = button(tr("Up"), "upButton", QString());
    downButton_ = button(tr("Down"), "downButton", QString());

    table_ = new QTableView(this);
    table_->setObjectName(QStringLiteral("componentTable"));
    table_->setModel(model_);
    auto* choices = new ChoiceDelegate(this);
    table_->setItemDelegateForColumn(LevelTableModel::GeometryColumn, choices);
    table_->setItemDelegateForColumn(LevelTableModel::SpaceColumn, choices);
    table_->setItemDelegateForColumn(LevelTableModel::RadiusColumn,
                                     new SpinBoxDelegate(4, 0.01, tr("largest"), this));
    table_->setItemDelegateForColumn(LevelTableModel::LinksColumn,
                                     new SpinBoxDelegate(0, 1.0, QString(), this));
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->verticalHeader()->hide();
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    // One click opens a cell's editor, as the cell widgets did; opening one on
    // every current-cell change instead would let arrow keys change values.
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                            QAbstractItemView::AnyKeyPressed);
    connect(table_, &QTableView::clicked, this, [this](const QModelIndex& i) {
        if (model_->flags(i) & Qt::ItemIsEditable)
            table_->edit(i);
    });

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
    applyButton_ = button(tr("Apply"), "applyButton", tr("Explore with this sequence"));
    saveButton_ = button(tr("Save"), "saveButton", tr("Write the edited sequences into the file"));
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("statusLabel"));
    status_->setWordWrap(true);

    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Sequence"), this));
    top->addWidget(bundleCombo_, 1);
    top->addWidget(nameEdit_, 1);
    top->addWidget(newButton_);
    top->addWidget(deleteButton_);
    top->addWidget(suggestButton_);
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
    layout->addWidget(exploredLabel_);
    layout->addLayout(levels, 1);
    layout->addWidget(table_, 2);
    layout->addWidget(admissibility_);
    layout->addLayout(bottom);
    layout->addWidget(status_);

    connect(bundleCombo_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            &FiberBundleEditor::selectBundle);
    connect(nameEdit_, &QLineEdit::editingFinished, this, &FiberBundleEditor::renameBundle);
    connect(newButton_, &QPushButton::clicked, this, &FiberBundleEditor::newBundle);
    connect(deleteButton_, &QPushButton::clicked, this, &FiberBundleEditor::deleteBundle);
    connect(suggestButton_, &QPushButton::clicked, this, &FiberBundleEditor::suggestRequested);
    connect(levelList_, &QListWidget::currentRowChanged, this, [this](int row) {
        if (row < 0)
            return;
        level_ = row;
        refreshTable();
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
    scene_ = std::make_shared<const Scene>(scene);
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
    model_->setScene(scene_);
    showStatus(QString(), false);
    inFile_ = bundles;
    doc_->reset(std::move(bundles));
    inFileKeys_ = doc_->origins();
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
    refreshExplored();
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
    newButton_->setEnabled(!scene_->robots.empty());
    deleteButton_->setEnabled(doc_->count() > 1);  // the editor always holds one
    refreshLevels();
    refreshTable();
    checkAdmissibility();
}

void FiberBundleEditor::refreshLevels() {
    const QSignalBlocker block(levelList_);
    levelList_->clear();
    if (current_ < 0)
        return;
    const BundleSpec& b = doc_->bundle(current_);
    for (int k = 0; k < static_cast<int>(b.levels.size()); ++k)
        levelList_->addItem(levelSummary(*scene_, b, k));
    levelList_->setCurrentRow(level_);
}

void FiberBundleEditor::refreshTable() {
    const bool have = current_ >= 0 && lastLevel() >= 0;
    const bool editable = have && level_ < lastLevel();
    addButton_->setEnabled(have);
    removeButton_->setEnabled(editable);
    upButton_->setEnabled(editable && level_ > 0);
    downButton_->setEnabled(editable && level_ + 1 < lastLevel());
    model_->showLevel(have ? current_ : -1, level_);
}

void FiberBundleEditor::checkAdmissibility() {
    if (current_ < 0) {
        admissible_ = false;
        message_ = tr("no scene");
    } else {
        admissible_ = checkBundle(*scene_, doc_->bundle(current_), &message_);
    }
    admissibility_->setText(message_);
    admissibility_->setStyleSheet(admissible_ ? QStringLiteral("color: #1a7f37;")
                                              : QStringLiteral("color: #cf222e;"));
    applyButton_->setEnabled(admissible_);
    refreshExplored();
    saveButton_->setEnabled(current_ >= 0 && !scenePath_.isEmpty());
}

void FiberBundleEditor::newBundle() {
    if (scene_->robots.empty())
        return;
    std::string name;
    for (int n = 1; name.empty() || doc_->indexOf(name) >= 0; ++n)
        name = "sequence-" + std::to_string(n);
    BundleSpec spec = scene_->fullBundle();
    spec.name = name;
    undo_->push(new AddBundleCommand(doc_, doc_->count(), spec));
    nameEdit_->setFocus();
    nameEdit_->selectAll();
}

void FiberBundleEditor::addSequence(const BundleSpec& proposed) {
    BundleSpec spec = proposed;
    for (int n = 2; doc_->indexOf(spec.name) >= 0; ++n)
        spec.name = proposed.name + " " + std::to_string(n);
    undo_->push(new AddBundleCommand(doc_, doc_->count(), spec));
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

void FiberBundleEditor::apply() {
    if (!admissible_)
        return;
    emit applyRequested(currentBundle());
}

void FiberBundleEditor::showStatus(const QString& text, bool error) {
    status_->setText(text);
    status_->setStyleSheet(error ? QStringLiteral("color: #cf222e;") : QString());
}

}  // namespace mex
