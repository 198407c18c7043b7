#include "BundleCommands.h"

#include <QCoreApplication>
#include <utility>

namespace mex {

namespace {

bool sameOptional(const std::optional<ComponentSpec>& a, const std::optional<ComponentSpec>& b) {
    if (a.has_value() != b.has_value())
        return false;
    return !a || sameComponent(*a, *b);
}

QString tr(const char* text) {
    return QCoreApplication::translate("BundleCommands", text);
}

}  // namespace

// --- BundleCommand, AddBundleCommand, DeleteBundleCommand ---

BundleCommand::BundleCommand(Direction direction, BundleDocument* doc, int index, BundleSpec spec)
    : direction_(direction), doc_(doc), index_(index), spec_(std::move(spec)) {}

void BundleCommand::redo() {
    direction_ == Direction::Insert ? insert() : remove();
}

void BundleCommand::undo() {
    direction_ == Direction::Insert ? remove() : insert();
}

void BundleCommand::insert() {
    doc_->insertBundle(index_, spec_, origin_);
}

void BundleCommand::remove() {
    // Saved in between, it is an entry of the file now: insert() puts that back.
    spec_ = doc_->takeBundle(index_, &origin_);
}

AddBundleCommand::AddBundleCommand(BundleDocument* doc, int index, BundleSpec spec)
    : BundleCommand(Direction::Insert, doc, index, spec) {  // a copy: spec names it below
    setText(tr("new sequence '%1'").arg(QString::fromStdString(spec.name)));
}

DeleteBundleCommand::DeleteBundleCommand(BundleDocument* doc, int index)
    : BundleCommand(Direction::Remove, doc, index, doc->bundle(index)) {
    setText(tr("delete sequence '%1'").arg(QString::fromStdString(doc->bundle(index).name)));
}

// --- RenameBundleCommand ---

RenameBundleCommand::RenameBundleCommand(BundleDocument* doc, int bundle, std::string name)
    : doc_(doc), bundle_(bundle), before_(doc->bundle(bundle).name), after_(std::move(name)) {
    setText(tr("rename sequence to '%1'").arg(QString::fromStdString(after_)));
}

void RenameBundleCommand::redo() {
    doc_->setName(bundle_, after_);
}

void RenameBundleCommand::undo() {
    doc_->setName(bundle_, before_);
}

// --- LevelCommand, AddLevelCommand, RemoveLevelCommand ---

LevelCommand::LevelCommand(Direction direction, BundleDocument* doc, int bundle, int position,
                           LevelSpec level)
    : direction_(direction),
      doc_(doc),
      bundle_(bundle),
      position_(position),
      level_(std::move(level)),
      expected_(doc->bundle(bundle).expected),
      samples_(doc->bundle(bundle).samples) {}

void LevelCommand::redo() {
    // Only touch the lists when there are some: an empty edit would still
    // emit edited() and is not part of the state to restore. A removed level
    // takes its entry along; an inserted one has none, which the loader does
    // not allow (one entry per level), so then the lists are dropped.
    const std::size_t levels = doc_->bundle(bundle_).levels.size();
    const auto without = [&](std::vector<int> list) {
        if (direction_ == Direction::Insert || list.size() != levels)
            return std::vector<int>{};
        list.erase(list.begin() + position_);
        return list;
    };
    if (!expected_.empty() || !samples_.empty())
        doc_->setPerLevel(bundle_, without(expected_), without(samples_));
    if (direction_ == Direction::Insert)
        insertLevel();
    else
        removeLevel();
}

void LevelCommand::undo() {
    if (direction_ == Direction::Insert)
        removeLevel();
    else
        insertLevel();
    if (!expected_.empty() || !samples_.empty())
        doc_->setPerLevel(bundle_, expected_, samples_);
}

void LevelCommand::insertLevel() {
    doc_->insertLevel(bundle_, position_, level_);
}

void LevelCommand::removeLevel() {
    level_ = doc_->takeLevel(bundle_, position_);
}

AddLevelCommand::AddLevelCommand(BundleDocument* doc, int bundle, int position, LevelSpec level)
    : LevelCommand(Direction::Insert, doc, bundle, position, std::move(level)) {
    setText(tr("add level %1").arg(position + 1));
}

RemoveLevelCommand::RemoveLevelCommand(BundleDocument* doc, int bundle, int position)
    : LevelCommand(Direction::Remove, doc, bundle, position,
                   doc->bundle(bundle).levels.at(position)) {
    setText(tr("remove level %1").arg(position + 1));
}

// --- MoveLevelCommand ---

MoveLevelCommand::MoveLevelCommand(BundleDocument* doc, int bundle, int from, int to)
    : doc_(doc), bundle_(bundle), from_(from), to_(to) {
    setText(tr("move level %1 to %2").arg(from + 1).arg(to + 1));
}

void MoveLevelCommand::redo() {
    doc_->moveLevel(bundle_, from_, to_);
}

void MoveLevelCommand::undo() {
    doc_->moveLevel(bundle_, to_, from_);
}

// --- SetComponentCommand ---

SetComponentCommand::SetComponentCommand(BundleDocument* doc, int bundle, int level, int robot,
                                         std::optional<ComponentSpec> after, int mergeKey)
    : doc_(doc),
      bundle_(bundle),
      level_(level),
      robot_(robot),
      mergeKey_(mergeKey),
      before_(doc->component(bundle, level, robot)),
      after_(std::move(after)) {
    if (!after_)
        setText(tr("remove robot from level %1").arg(level + 1));
    else if (!before_)
        setText(tr("add robot to level %1").arg(level + 1));
    else
        setText(tr("edit robot on level %1").arg(level + 1));
}

void SetComponentCommand::redo() {
    doc_->setComponent(bundle_, level_, robot_, after_);
}

void SetComponentCommand::undo() {
    doc_->setComponent(bundle_, level_, robot_, before_);
}

bool SetComponentCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = dynamic_cast<const SetComponentCommand*>(other);
    if (!o || mergeKey_ == 0 || o->mergeKey_ != mergeKey_ || o->doc_ != doc_ ||
        o->bundle_ != bundle_ || o->level_ != level_ || o->robot_ != robot_)
        return false;
    after_ = o->after_;
    setObsolete(sameOptional(before_, after_));
    return true;
}

}  // namespace mex
