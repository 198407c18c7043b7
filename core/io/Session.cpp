#include "io/Session.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/JsonExport.h"
#include "io/SceneFileEdit.h"
#include "io/TreeJson.h"
#include "scene/SceneLoader.h"

namespace mex {

namespace fs = std::filesystem;
using nlohmann::json;

std::string fileHash(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return {};
    std::stringstream bytes;
    bytes << in.rdbuf();
    return contentHash(bytes.str());
}

Session sessionOf(const Explorer& ex, int selected, std::vector<double> camera) {
    Session s;
    s.scenePath = ex.scene().path;
    // The hash of the text the explorer was built from: an edit made to the
    // file since must show as a change when the session is opened.
    s.sceneHash = ex.scene().contentHash;
    s.bundle = ex.bundle().name();
    std::string ignored;  // a bundle the explorer runs on always writes
    s.bundleYaml = bundlesToYaml({ex.bundle().spec()}, ex.scene(), &ignored);
    s.params = ex.params();
    s.nodes = ex.tree().nodes();
    s.selected = selected;
    s.camera = std::move(camera);
    return s;
}

std::string sessionToJson(const Session& s) {
    json j;
    j["format"] = "motion-explorer-session";
    j["version"] = s.version;
    j["scene"] = {{"path", s.scenePath}, {"hash", s.sceneHash}};
    j["bundle"] = s.bundle;
    if (!s.bundleYaml.empty())
        j["bundle_yaml"] = s.bundleYaml;
    j["parameters"] = parametersToJson(s.params);
    json nodes = json::array();
    for (const MinimumNode& n : s.nodes)
        nodes.push_back(nodeToJson(n));
    j["nodes"] = nodes;
    j["selected"] = s.selected;
    j["camera"] = s.camera;
    return j.dump(1) + "\n";
}

namespace {

/// Line and column of byte offset \p pos in \p text (1-based).
SourceLocation locate(const std::string& name, const std::string& text, size_t pos) {
    SourceLocation at{name, 1, 1};
    for (size_t i = 0; i < pos && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++at.line;
            at.column = 1;
        } else {
            ++at.column;
        }
    }
    return at;
}

[[noreturn]] void fail(const SourceLocation& where, const std::string& message) {
    Diagnostics d;
    d.error(where, message);
    throw LoadError(d);
}

}  // namespace

Session sessionFromJson(const std::string& text, const std::string& name) {
    const SourceLocation file{name, 0, 0};
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        fail(locate(name, text, e.byte > 0 ? e.byte - 1 : 0),
             std::string("not a valid session file (JSON syntax error; truncated?): ") + e.what());
    } catch (const json::exception& e) {  // e.g. a number too large for a double (found by fuzzing)
        fail(file, std::string("not a valid session file: ") + e.what());
    }
    try {
        if (!j.is_object() || j.value("format", "") != "motion-explorer-session")
            fail(file,
                 "not a Motion Explorer session (field 'format' is not "
                 "\"motion-explorer-session\")");
        Session s;
        s.version = j.at("version").get<int>();
        if (s.version > Session::kVersion)
            fail(file, "session format version " + std::to_string(s.version) +
                           " is newer than this program reads (" +
                           std::to_string(Session::kVersion) + "); update Motion Explorer");
        if (s.version < 1)
            fail(file, "field 'version' must be at least 1");
        s.scenePath = j.at("scene").at("path").get<std::string>();
        s.sceneHash = j.at("scene").value("hash", "");
        s.bundle = j.at("bundle").get<std::string>();
        s.bundleYaml = j.value("bundle_yaml", std::string());
        s.params = parametersFromJson(j.at("parameters"), file, s.warnings);
        const json& nodes = j.at("nodes");
        if (!nodes.is_array() || nodes.empty())
            fail(file, "field 'nodes' must list the tree, root first");
        for (size_t i = 0; i < nodes.size(); ++i) {
            const json& jn = nodes[i];
            MinimumNode n;
            n.id = jn.at("id").get<int>();
            n.parent = jn.at("parent").get<int>();
            n.level = jn.at("level").get<int>();
            n.cost = jn.at("cost").get<double>();
            n.timeFound = jn.value("time_found", 0.0);
            n.samplesWhenFound = jn.value("samples_when_found", 0L);
            n.expansions = jn.value("expansions", 0);
            n.cycling = jn.value("cycling", false);
            n.joined = jn.value("joined", -1);
            n.path = jn.at("waypoints").get<Path>();
            const std::string where = "node " + std::to_string(i) + ": ";
            if (n.id != static_cast<int>(i))
                fail(file, where + "field 'id' must equal its position in 'nodes'");
            if (i == 0 && (n.parent != -1 || n.level != -1))
                fail(file, where + "the first node must be the root");
            if (i > 0) {
                if (n.parent < 0 || n.parent >= n.id)
                    fail(file, where + "field 'parent' must name an earlier node");
                if (n.level != s.nodes[n.parent].level + 1)
                    fail(file, where + "field 'level' must be one more than its parent's");
                if (n.path.size() < 2)
                    fail(file, where + "field 'waypoints' needs at least start and goal");
                for (const auto& w : n.path)
                    if (w.size() != n.path.front().size() || w.empty())
                        fail(file,
                             where + "field 'waypoints' mixes configurations of different sizes");
                if (!(n.cost >= 0))
                    fail(file, where + "field 'cost' must not be negative");
                // Taken out of the tree: kept so that ids stay positions.
                if (n.joined < 0)
                    s.nodes[n.parent].children.push_back(n.id);
            }
            s.nodes.push_back(std::move(n));
        }
        for (const MinimumNode& n : s.nodes)
            if (n.joined >= 0 && (n.joined >= static_cast<int>(s.nodes.size()) ||
                                  n.joined == n.id || s.nodes[n.joined].parent != n.parent ||
                                  s.nodes[n.joined].joined >= 0 || !n.children.empty()))
                fail(file, "node " + std::to_string(n.id) +
                               ": field 'joined' must name a listed sibling, and a minimum "
                               "taken out has no children");
        s.selected = j.value("selected", -1);
        if (s.selected < -1 || s.selected >= static_cast<int>(s.nodes.size()))
            fail(file, "field 'selected' names no node");
        s.camera = j.value("camera", std::vector<double>{});
        if (!s.camera.empty() && s.camera.size() != 9)
            fail(file, "field 'camera' must hold 9 numbers");
        return s;
    } catch (const json::exception& e) {
        fail(file, std::string("session field missing or of the wrong type: ") + e.what());
    }
}

Session loadSession(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        fail({path, 0, 0}, "cannot open session file");
    std::stringstream ss;
    ss << in.rdbuf();
    return sessionFromJson(ss.str(), path);
}

bool sessionBundle(const Session& s, const Scene& scene, const std::string& sessionName,
                   BundleSpec* out, Diagnostics& d, SessionBundleSource* source) {
    const BundleSpec* named = scene.bundle(s.bundle);
    BundleSpec full = scene.fullBundle();
    if (!named && full.name == s.bundle)
        named = &full;
    std::string ignored;
    if (named &&
        (s.bundleYaml.empty() || bundlesToYaml({*named}, scene, &ignored) == s.bundleYaml)) {
        *out = *named;
        if (source)
            *source = SessionBundleSource::Scene;
        return true;
    }
    const SourceLocation where{sessionName, 0, 0};
    if (s.bundleYaml.empty()) {
        d.error(where, "the scene " + scene.path + " has no bundle '" + s.bundle + "'");
        return false;
    }
    // The scene file as it is now with the session's bundle in place of its
    // own: the loader resolves robot names and checks admissibility as for
    // any scene file.
    std::ifstream in(scene.path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) {
        d.error({scene.path, 0, 0}, "cannot open scene file");
        return false;
    }
    std::string merged = text.str();
    const TextSection section = findBundlesSection(merged);
    if (section.found()) {
        merged.replace(section.begin, section.end - section.begin, s.bundleYaml);
    } else {
        if (!merged.empty() && merged.back() != '\n')
            merged += '\n';
        merged += s.bundleYaml;
    }
    const std::string name = sessionName + " (bundle '" + s.bundle + "' on " + scene.path + ")";
    try {
        Diagnostics warnings;
        const Scene withBundle = loadSceneFromString(
            merged, name, fs::absolute(scene.path).parent_path().string(), warnings);
        const BundleSpec* b = withBundle.bundle(s.bundle);
        if (!b) {
            d.error(where, "field 'bundle_yaml' holds no bundle named '" + s.bundle + "'");
            return false;
        }
        *out = *b;
    } catch (const LoadError& e) {
        for (const auto& m : e.diagnostics().all())
            d.error(m.where, m.message);
        return false;
    }
    if (source)
        *source = SessionBundleSource::Session;
    return true;
}

bool saveSession(const Session& session, const std::string& path, std::string* error) {
    return writeFileAtomically(path, sessionToJson(session), error);
}

}  // namespace mex
