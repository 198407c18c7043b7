#include "io/JsonExport.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/TreeJson.h"

namespace mex {

std::string treeToJson(const Explorer& explorer) {
    using nlohmann::json;
    const Scene& scene = explorer.scene();
    const ExplorerParams& p = explorer.params();
    json j;
    j["format"] = "motion-explorer-tree";
    j["version"] = 1;
    j["scene"] = {{"name", scene.name}, {"path", scene.path}};
    json levels = json::array();
    for (const Level& l : explorer.bundle().levels())
        levels.push_back({{"index", l.index},
                          {"dof", l.dof()},
                          {"reals", l.reals()},
                          {"components", l.describe(scene)}});
    j["bundle"] = {{"name", explorer.bundle().name()}, {"levels", levels}};
    j["parameters"] = parametersToJson(p);
    // The tree as listed: a minimum taken out as of a sibling's class
    // (MinimumNode::joined) is no way to solve the problem. Ids are the
    // explorer's, so they skip it.
    json nodes = json::array();
    json joined = json::array();
    for (const MinimumNode& n : explorer.tree().nodes())
        if (n.joined < 0)
            nodes.push_back(nodeToJson(n));
        else
            joined.push_back({{"id", n.id}, {"into", n.joined}, {"cost", n.cost}});
    j["nodes"] = nodes;
    if (!joined.empty())
        j["joined"] = joined;
    return j.dump(1);
}

bool writeFileAtomically(const std::string& path, const std::string& text, std::string* error) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) {
            if (error)
                *error = "cannot write " + tmp;
            return false;
        }
        out << text;
        out.flush();
        if (!out) {
            if (error)
                *error = "write failed: " + tmp;
            return false;
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        if (error)
            *error = "cannot rename " + tmp + " to " + path + ": " + ec.message();
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

bool writeTreeJson(const Explorer& explorer, const std::string& path, std::string* error) {
    return writeFileAtomically(path, treeToJson(explorer) + "\n", error);
}

}  // namespace mex
