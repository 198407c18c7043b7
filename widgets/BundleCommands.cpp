#include "BundleCommands.h"

#include <QCoreApplication>
#include <algorithm>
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

bool sameComponent(const ComponentSpec& a, const ComponentSpec& b) {
    return a.robot == b.robot && a.geometry.kind == b.geometry.kind &&
           a.geometry.radius == b.geometry.radius && a.geometry.links == b.geometry.links &&
           a.space == b.space;
}

// --- BundleDocument ---

BundleDocument::BundleDocument(QObject* parent) : QObject(parent) {}

void BundleDocument::reset(std::vector<BundleSpec> bundles) {
    bundles_ = std::move(bundles);
    emit bundlesChanged();
}

int BundleDocument::indexOf(const std::string& name) const {
    for (int i = 0; i < count(); ++i)
        if (bundles_[i].name == name)
            return i;
    return -1;
}

std::optional<ComponentSpec> BundleDocument::component(int bundle, int level, int robot) const {
    for (const ComponentSpec& c : bundles_.at(bundle).levels.at(level).components)
        if (c.robot == robot)
            return c;
    return std::nullopt;
}

void BundleDocument::insertBundle(int index, BundleSpec spec) {
    bundles_.insert(bundles_.begin() + index, std::move(spec));
    emit bundlesChanged();
    emit edited(index, -1);
}

BundleSpec BundleDocument::takeBundle(int index) {
    BundleSpec spec = std::move(bundles_.at(index));
    bundles_.erase(bundles_.begin() + index);
    emit bundlesChanged();
    return spec;
}

void BundleDocument::setName(int bundle, const std::string& name) {
    bundles_.at(bundle).name = name;
    emit bundlesChanged();
    emit edited(bundle, -1);
}

void BundleDocument::insertLevel(int bundle, int position, LevelSpec level) {
    auto& levels = bundles_.at(bundle).levels;
    levels.insert(levels.begin() + position, std::move(level));
    emit edited(bundle, position);
}

LevelSpec BundleDocument::takeLevel(int bundle, int position) {
    auto& levels = bundles_.at(bundle).levels;
    LevelSpec level = std::move(levels.at(position));
    levels.erase(levels.begin() + position);
    emit edited(bundle, std::min(position, static_cast<int>(levels.size()) - 1));
    return level;
}

void BundleDocument::moveLevel(int bundle, int from, int to) {
    BundleSpec& b = bundles_.at(bundle);
    auto move = [&](auto& v) {
        auto item = std::move(v.at(from));
        v.erase(v.begin() + from);
        v.insert(v.begin() + to, std::move(item));
    };
    move(b.levels);
    for (std::vector<int>* perLevel : {&b.expected, &b.samples})
        if (perLevel->size() == b.levels.size())
            move(*perLevel);
    emit edited(bundle, to);
}

void BundleDocument::setPerLevel(int bundle, std::vector<int> expected, std::vector<int> samples) {
    bundles_.at(bundle).expected = std::move(expected);
    bundles_.at(bundle).samples = std::move(samples);
    emit edited(bundle, -1);
}

void BundleDocument::setComponent(int bundle, int level, int robot,
                                  const std::optional<ComponentSpec>& component) {
    auto& cs = bundles_.at(bundle).levels.at(level).components;
    cs.erase(std::remove_if(cs.begin(), cs.end(),
                            [robot](const ComponentSpec& c) { return c.robot == robot; }),
             cs.end());
    if (component) {
        auto pos = cs.begin();
        while (pos != cs.end() && pos->robot < robot)
            ++pos;
        ComponentSpec c = *component;
        c.robot = robot;
        cs.insert(pos, c);
    }
    emit edited(bundle, level);
}

// --- AddBundleCommand ---

AddBundleCommand::AddBundleCommand(BundleDocument* doc, int index, BundleSpec spec)
    : doc_(doc), index_(index), spec_(std::move(spec)) {
    setText(tr("new sequence '%1'").arg(QString::fromStdString(spec_.name)));
}

void AddBundleCommand::redo() {
    doc_->insertBundle(index_, spec_);
}

void AddBundleCommand::undo() {
    spec_ = doc_->takeBundle(index_);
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

// --- AddLevelCommand ---

AddLevelCommand::AddLevelCommand(BundleDocument* doc, int bundle, int position, LevelSpec level)
    : doc_(doc),
      bundle_(bundle),
      position_(position),
      level_(std::move(level)),
      expected_(doc->bundle(bundle).expected),
      samples_(doc->bundle(bundle).samples) {
    setText(tr("add level %1").arg(position + 1));
}

void AddLevelCommand::redo() {
    if (!expected_.empty() || !samples_.empty())
        doc_->setPerLevel(bundle_, {}, {});
    doc_->insertLevel(bundle_, position_, level_);
}

void AddLevelCommand::undo() {
    doc_->takeLevel(bundle_, position_);
    if (!expected_.empty() || !samples_.empty())
        doc_->setPerLevel(bundle_, expected_, samples_);
}

// --- RemoveLevelCommand ---

RemoveLevelCommand::RemoveLevelCommand(BundleDocument* doc, int bundle, int position)
    : doc_(doc),
      bundle_(bundle),
      position_(position),
      level_(doc->bundle(bundle).levels.at(position)),
      expected_(doc->bundle(bundle).expected),
      samples_(doc->bundle(bundle).samples) {
    setText(tr("remove level %1").arg(position + 1));
}

void RemoveLevelCommand::redo() {
    if (!expected_.empty() || !samples_.empty())
        doc_->setPerLevel(bundle_, {}, {});
    doc_->takeLevel(bundle_, position_);
}

void RemoveLevelCommand::undo() {
    doc_->insertLevel(bundle_, position_, level_);
    if (!expected_.empty() || !samples_.empty())
        doc_->setPerLevel(bundle_, expected_, samples_);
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
