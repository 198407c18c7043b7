#include "scene/SceneLoader.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene/BundleSections.h"
#include "scene/OmplAppProblem.h"
#include "scene/SceneSections.h"
#include "scene/YamlReader.h"

namespace fs = std::filesystem;

namespace mex {

namespace {

/// The top-level map. Sections are read in the order they depend on each
/// other, not the order of the file: start and goal are checked against the
/// workspace, and levels name robots.
void readRoot(YamlReader& r, const YAML::Node& root, Scene& s) {
    if (!r.checkMap(root, "the scene",
                    {"name", "workspace", "robots", "obstacles", "bundles", "explorer"}))
        return;
    SceneSections scene(r, s);
    if (root["name"])
        r.string(root["name"], "name", s.name);
    if (root["workspace"])
        scene.workspace(root["workspace"]);
    if (root["explorer"])
        scene.explorer(root["explorer"]);
    if (!root["robots"] || !root["robots"].IsSequence() || root["robots"].size() == 0) {
        r.error(root["robots"] ? root["robots"] : root,
                "the scene needs a non-empty list 'robots'");
    } else {
        for (const auto& n : root["robots"])
            scene.robot(n);
    }
    if (root["obstacles"]) {
        if (!root["obstacles"].IsSequence())
            r.error(root["obstacles"], "'obstacles' must be a list");
        else
            for (const auto& n : root["obstacles"])
                scene.obstacle(n);
    }
    // A robot that failed to read would turn into "names robot 'x', which does
    // not exist" on every level naming it: the first message is enough.
    if (root["bundles"] && !r.failed()) {
        if (!root["bundles"].IsSequence()) {
            r.error(root["bundles"], "'bundles' must be a list");
        } else {
            BundleSections bundles(r, s);
            for (const auto& n : root["bundles"])
                bundles.bundle(n);
        }
    }
    if (s.bundles.empty() && !s.robots.empty())
        s.bundles.push_back(s.fullBundle());
}

}  // namespace

Scene loadSceneFromString(const std::string& text, const std::string& name,
                          const std::string& baseDir, Diagnostics& diagnostics) {
    Diagnostics local;
    YamlReader reader(name, baseDir, local);
    Scene scene;
    scene.path = name;
    scene.contentHash = contentHash(text);
    scene.name = fs::path(name).stem().string();
    try {
        const YAML::Node root = YAML::Load(text);
        if (!root || root.IsNull()) {
            local.error({name, 1, 1}, "the scene file is empty");
        } else {
            readRoot(reader, root, scene);
        }
    } catch (const YAML::ParserException& e) {
        local.error({name, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
    } catch (const YAML::Exception& e) {
        local.error({name, e.mark.line + 1, e.mark.column + 1},
                    std::string("YAML error: ") + e.msg);
    } catch (const std::exception& e) {
        // Whatever a library throws on strange input becomes a message, not a crash.
        local.error({name, 0, 0}, std::string("cannot read the scene: ") + e.what());
    }
    diagnostics.append(local);
    if (local.hasErrors())
        throw LoadError(local);
    return scene;
}

Scene loadScene(const std::string& path, Diagnostics& diagnostics) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        Diagnostics d;
        d.error({path, 0, 0}, "cannot open scene file");
        throw LoadError(d);
    }
    std::stringstream ss;
    ss << in.rdbuf();
    const fs::path dir = fs::absolute(path).parent_path();
    if (isOmplAppProblem(path))
        return loadOmplAppProblemFromString(ss.str(), path, dir.string(), diagnostics);
    return loadSceneFromString(ss.str(), path, dir.string(), diagnostics);
}

}  // namespace mex
