#include "minima/LocalMinimaTree.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <stdexcept>

namespace mex {

LocalMinimaTree::LocalMinimaTree() {
    nodes_.push_back(MinimumNode{});
}

LocalMinimaTree::LocalMinimaTree(std::vector<MinimumNode> nodes) : nodes_(std::move(nodes)) {
    if (nodes_.empty())
        nodes_.push_back(MinimumNode{});
}

int LocalMinimaTree::add(int parent, int level, Path path, double cost, double timeFound,
                         long samples) {
    MinimumNode n;
    n.id = size();
    n.parent = parent;
    n.level = level;
    n.cost = cost;
    n.timeFound = timeFound;
    n.samplesWhenFound = samples;
    n.path = std::move(path);
    nodes_.push_back(std::move(n));
    nodes_[parent].children.push_back(nodes_.back().id);
    return nodes_.back().id;
}

void LocalMinimaTree::takeOut(int id, int into) {
    MinimumNode& n = nodes_.at(id);
    if (n.parent < 0 || !n.children.empty() || n.expansions > 0 || n.joined >= 0 ||
        nodes_.at(into).parent != n.parent || into == id)
        throw std::logic_error("LocalMinimaTree::takeOut: node " + std::to_string(id) +
                               " cannot join node " + std::to_string(into));
    std::vector<int>& siblings = nodes_[n.parent].children;
    siblings.erase(std::find(siblings.begin(), siblings.end(), id));
    n.joined = into;
}

std::vector<int> LocalMinimaTree::onLevel(int level) const {
    std::vector<int> ids;
    for (const auto& n : nodes_)
        if (n.level == level && n.joined < 0)
            ids.push_back(n.id);
    return ids;
}

int LocalMinimaTree::select(const std::vector<int>& childIndices) const {
    int id = 0;
    for (int i : childIndices) {
        const auto& c = nodes_[id].children;
        if (i < 0 || i >= static_cast<int>(c.size()))
            return -1;
        id = c[i];
    }
    return id;
}

int LocalMinimaTree::cheapestChild(int id) const {
    int best = -1;
    for (int c : nodes_[id].children)
        if (best < 0 || nodes_[c].cost < nodes_[best].cost)
            best = c;
    return best;
}

std::string LocalMinimaTree::format() const {
    std::string out;
    std::function<void(int, const std::string&, const std::string&)> visit =
        [&](int id, const std::string& indent, const std::string& label) {
            const MinimumNode& n = nodes_[id];
            char line[160];
            if (n.parent < 0)
                std::snprintf(line, sizeof line, "root (%zu minima on level 1)\n",
                              n.children.size());
            else
                std::snprintf(line, sizeof line, "%sp%s  level %d  cost %.4f  found %.3f s%s\n",
                              indent.c_str(), label.c_str(), n.level + 1, n.cost, n.timeFound,
                              n.cycling ? "  (cycling)" : "");
            out += line;
            for (size_t i = 0; i < n.children.size(); ++i)
                visit(n.children[i], indent + "  ",
                      (n.parent < 0 ? "" : label + ".") + std::to_string(i));
        };
    visit(0, "", "");
    return out;
}

}  // namespace mex
