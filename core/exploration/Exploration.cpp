#include "exploration/Exploration.h"

#include <filesystem>

#include "scene/SceneLoader.h"

namespace mex {

namespace fs = std::filesystem;

namespace {

/// Loads \p path and checks every bundle, keeping every message; nullptr on failure.
std::shared_ptr<const Scene> load(const std::string& path, Diagnostics& diagnostics) {
    std::shared_ptr<const Scene> scene = loadSceneFile(path, diagnostics);
    if (!scene)
        return nullptr;
    // Every bundle of the file is checked when it is opened, so that a bad
    // one is reported at once, not when a user first picks it.
    bool admissible = true;
    for (const BundleSpec& b : scene->bundles)
        admissible = validateBundle(*scene, b, diagnostics) && admissible;
    return admissible ? scene : nullptr;
}

}  // namespace

std::shared_ptr<const Scene> loadSceneFile(const std::string& path, Diagnostics& diagnostics) {
    try {
        return std::make_shared<const Scene>(loadScene(path, diagnostics));
    } catch (const LoadError& e) {
        for (const Diagnostic& m : e.diagnostics().all())
            (m.severity == Diagnostic::Severity::Error ? diagnostics.error(m.where, m.message)
                                                       : diagnostics.warning(m.where, m.message));
    } catch (const std::exception& e) {  // e.g. a mesh importer's own failure
        diagnostics.error({path, 0, 0}, e.what());
    }
    return nullptr;
}

std::unique_ptr<Explorer> Exploration::makeExplorer(std::string* error, int* invalid) const {
    auto explorer = std::make_unique<Explorer>(scene, bundle, params);
    if (!nodes.empty() && !explorer->restoreTree(nodes, error, invalid)) {
        if (error && !sessionPath.empty())
            *error = sessionPath + ": error: " + *error;
        return nullptr;
    }
    return explorer;
}

bool openBundle(std::shared_ptr<const Scene> scene, const BundleSpec& spec, Exploration* out,
                Diagnostics& diagnostics) {
    auto bundle = FiberBundle::build(*scene, spec, diagnostics);
    if (!bundle)
        return false;
    Exploration e;
    e.params = scene->params;
    e.scene = std::move(scene);
    e.spec = spec;
    e.bundle = std::move(bundle);
    *out = std::move(e);
    return true;
}

bool openScene(const std::string& path, const std::string& bundleName, Exploration* out,
               Diagnostics& diagnostics) {
    std::shared_ptr<const Scene> scene = load(path, diagnostics);
    if (!scene)
        return false;
    const BundleSpec* spec = scene->bundle(bundleName);
    if (!spec) {
        diagnostics.error({scene->path, 0, 0}, "no bundle named '" + bundleName + "'");
        return false;
    }
    return openBundle(scene, *spec, out, diagnostics);
}

std::string sessionScenePath(const Session& session, const std::string& sessionPath) {
    fs::path p(session.scenePath);
    if (p.is_relative())
        p = fs::absolute(sessionPath).parent_path() / p;
    return p.lexically_normal().string();
}

bool openSession(const Session& session, const std::string& sessionPath, Exploration* out,
                 Diagnostics& diagnostics, const std::string& bundleName) {
    for (const Diagnostic& m : session.warnings.all())
        diagnostics.warning(m.where, m.message);
    const std::string scenePath = sessionScenePath(session, sessionPath);
    if (!fs::is_regular_file(scenePath)) {
        diagnostics.error({sessionPath, 0, 0}, "its scene file " + scenePath + " does not exist");
        return false;
    }
    std::shared_ptr<const Scene> scene = load(scenePath, diagnostics);
    if (!scene)
        return false;
    if (!session.sceneHash.empty() && session.sceneHash != scene->contentHash)
        diagnostics.warning({scenePath, 0, 0},
                            "the scene file changed since the session " + sessionPath +
                                " was saved; its minima are checked against the scene as it "
                                "is now");
    BundleSpec spec;
    SessionBundleSource source = SessionBundleSource::Scene;
    if (!bundleName.empty()) {
        const BundleSpec* named = scene->bundle(bundleName);
        if (!named) {
            diagnostics.error({scene->path, 0, 0}, "no bundle named '" + bundleName + "'");
            return false;
        }
        spec = *named;
    } else if (!sessionBundle(session, *scene, sessionPath, &spec, diagnostics, &source)) {
        return false;
    }
    Exploration e;
    if (!openBundle(scene, spec, &e, diagnostics))
        return false;
    e.params = session.params;
    e.nodes = session.nodes;
    e.selected = session.selected;
    e.camera = session.camera;
    e.sessionPath = sessionPath;
    e.bundleSource = source;
    *out = std::move(e);
    return true;
}

bool openSessionFile(const std::string& path, Exploration* out, Diagnostics& diagnostics,
                     const std::string& bundleName) {
    Session s;
    try {
        s = loadSession(path);
    } catch (const LoadError& e) {
        for (const Diagnostic& m : e.diagnostics().all())
            diagnostics.error(m.where, m.message);
        return false;
    }
    return openSession(s, path, out, diagnostics, bundleName);
}

bool parseChildPath(const std::string& text, std::vector<int>* out) {
    out->clear();
    size_t from = 0;
    while (from <= text.size()) {
        const size_t to = std::min(text.find('/', from), text.size());
        const std::string part = text.substr(from, to - from);
        if (part.empty() || part.size() > 6 ||
            part.find_first_not_of("0123456789") != std::string::npos)
            return false;
        out->push_back(std::stoi(part));
        from = to + 1;
    }
    return !out->empty();
}

int expandAlong(Explorer& explorer, const std::vector<int>& path, const ExplorerParams& params,
                std::string* error,
                const std::function<void(int, const ExpansionResult&)>& onExpanded) {
    int node = 0;
    for (size_t i = 0; i < path.size(); ++i) {
        if (explorer.tree().node(node).children.empty()) {
            const ExpansionResult r = explorer.expand(node, params);
            if (onExpanded)
                onExpanded(node, r);
        }
        const std::vector<int>& children = explorer.tree().node(node).children;
        if (path[i] >= static_cast<int>(children.size())) {
            if (error)
                *error = "node " + std::to_string(node) + " has no child " +
                         std::to_string(path[i]) + " (it has " + std::to_string(children.size()) +
                         ")";
            return -1;
        }
        node = children[path[i]];
    }
    return node;
}

}  // namespace mex
