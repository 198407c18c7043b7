#include "scene/Scene.h"

namespace mex {

int Scene::robotIndex(const std::string& n) const {
    for (int i = 0; i < static_cast<int>(robots.size()); ++i)
        if (robots[i].name == n)
            return i;
    return -1;
}

const BundleSpec* Scene::bundle(const std::string& n) const {
    if (bundles.empty())
        return nullptr;
    if (n.empty())
        return &bundles.front();
    for (const auto& b : bundles)
        if (b.name == n)
            return &b;
    return nullptr;
}

BundleSpec Scene::fullBundle() const {
    BundleSpec b;
    b.name = "full";
    LevelSpec level;
    for (int i = 0; i < static_cast<int>(robots.size()); ++i) {
        ComponentSpec c;
        c.robot = i;
        c.space = robots[i].space;
        c.where = robots[i].where;
        level.components.push_back(c);
    }
    b.levels.push_back(level);
    return b;
}

}  // namespace mex
