#include "BundleDocument.h"

#include <algorithm>
#include <utility>

namespace mex {

bool sameComponent(const ComponentSpec& a, const ComponentSpec& b) {
    return a.robot == b.robot && a.geometry.kind == b.geometry.kind &&
           a.geometry.radius == b.geometry.radius && a.geometry.links == b.geometry.links &&
           a.space == b.space;
}

BundleDocument::BundleDocument(QObject* parent) : QObject(parent) {}

void BundleDocument::reset(std::vector<BundleSpec> bundles) {
    bundles_ = std::move(bundles);
    origins_.assign(bundles_.size(), -1);
    nextKey_ = 0;
    markSaved();
    emit bundlesChanged();
}

void BundleDocument::markSaved() {
    for (int& key : origins_)
        if (key < 0)
            key = nextKey_++;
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

void BundleDocument::insertBundle(int index, BundleSpec spec, int origin) {
    bundles_.insert(bundles_.begin() + index, std::move(spec));
    origins_.insert(origins_.begin() + index, origin);
    emit bundlesChanged();
    emit edited(index, -1);
}

BundleSpec BundleDocument::takeBundle(int index, int* origin) {
    BundleSpec spec = std::move(bundles_.at(index));
    if (origin)
        *origin = origins_.at(index);
    bundles_.erase(bundles_.begin() + index);
    origins_.erase(origins_.begin() + index);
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

}  // namespace mex
