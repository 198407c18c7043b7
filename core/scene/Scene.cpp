#include "scene/Scene.h"

#include <cinttypes>
#include <cstdio>

namespace mex {

std::string contentHash(const std::string& bytes) {
    std::uint64_t h = 1469598103934665603ull;
    for (const char c : bytes) {
        h ^= static_cast<unsigned char>(c);
        h *= 1099511628211ull;
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016" PRIx64, h);
    return hex;
}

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
