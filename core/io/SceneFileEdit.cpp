#include "io/SceneFileEdit.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <set>

namespace mex {

namespace {

bool isReservedWord(const std::string& s) {
    static const std::set<std::string> words = {"true", "false", "yes", "no",   "on",
                                                "off",  "y",     "n",   "null", "~"};
    std::string lower;
    for (char c : s)
        lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return words.count(lower) > 0;
}

/// \p s as a YAML scalar: plain when that reads back as the same string in
/// flow and block context, quoted otherwise.
std::string scalar(const std::string& s) {
    bool plain = !s.empty() && !isReservedWord(s);
    for (std::size_t i = 0; plain && i < s.size(); ++i) {
        const char c = s[i];
        const bool letter = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
        const bool other = (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '/';
        plain = letter || (i > 0 && other);
    }
    if (plain)
        return s;
    bool control = false;
    for (char c : s)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
            control = true;
    if (!control) {
        std::string q = "'";
        for (char c : s)
            q += c == '\'' ? std::string("''") : std::string(1, c);
        return q + "'";
    }
    std::string q = "\"";
    for (char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            q += '\\';
            q += c;
        } else if (u < 0x20 || u == 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", u);
            q += buf;
        } else {
            q += c;
        }
    }
    return q + "\"";
}

/// The shortest decimal text that reads back as \p v.
std::string number(double v) {
    char buf[32];
    for (int precision = 1; precision <= 17; ++precision) {
        std::snprintf(buf, sizeof buf, "%.*g", precision, v);
        if (std::strtod(buf, nullptr) == v)
            break;
    }
    return buf;
}

/// Whether \p level is the full problem of \p scene, as the loader decides it.
bool isFullLevel(const LevelSpec& level, const Scene& scene) {
    if (level.components.size() != scene.robots.size())
        return false;
    for (const ComponentSpec& c : level.components)
        if (c.robot < 0 || c.robot >= static_cast<int>(scene.robots.size()) ||
            c.geometry.kind != GeometrySpec::Kind::Full || c.space != scene.robots[c.robot].space)
            return false;
    return true;
}

std::string geometryText(const GeometrySpec& g) {
    switch (g.kind) {
        case GeometrySpec::Kind::Full:
            return "full";
        case GeometrySpec::Kind::Sphere:
            return g.radius > 0 ? "{sphere: " + number(g.radius) + "}" : "sphere";
        case GeometrySpec::Kind::Links:
            return "{links: " + std::to_string(g.links) + "}";
    }
    return "full";
}

std::string componentText(const ComponentSpec& c, const Robot& robot) {
    const bool full = c.geometry.kind == GeometrySpec::Kind::Full;
    if (full && c.space == robot.space)
        return scalar(robot.name);
    std::string t = "{robot: " + scalar(robot.name);
    if (!full)
        t += ", geometry: " + geometryText(c.geometry);
    t += ", space: " + c.space.name() + "}";
    return t;
}

/// Sets \p error to \p message and returns the empty string that signals failure.
std::string fail(std::string* error, const std::string& message) {
    if (error)
        *error = message;
    return {};
}

bool blankLine(const std::string& text, std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i)
        if (text[i] != ' ' && text[i] != '\t' && text[i] != '\r')
            return false;
    return true;
}

}  // namespace

TextSection findBundlesSection(const std::string& text) {
    TextSection section;
    const std::string key = "bundles:";
    std::size_t contentEnd = std::string::npos;  // end of the section's last content line
    for (std::size_t pos = 0; pos < text.size();) {
        const std::size_t nl = text.find('\n', pos);
        const std::size_t lineEnd = nl == std::string::npos ? text.size() : nl + 1;
        const std::size_t textEnd = nl == std::string::npos ? text.size() : nl;
        if (!section.found()) {
            if (text.compare(pos, key.size(), key) == 0) {
                const std::size_t after = pos + key.size();
                const char next = after < text.size() ? text[after] : '\n';
                if (next == ' ' || next == '\t' || next == '\r' || next == '\n') {
                    section.begin = pos;
                    contentEnd = lineEnd;
                }
            }
        } else {
            const char first = text[pos];
            const bool marker =
                text.compare(pos, 3, "---") == 0 || text.compare(pos, 3, "...") == 0;
            if (first == ' ' || first == '\t' || (first == '-' && !marker)) {
                if (!blankLine(text, pos, textEnd))
                    contentEnd = lineEnd;
            } else if (first != '#' && first != '\n' && first != '\r') {
                break;  // a top-level key or a document marker
            }
        }
        pos = lineEnd;
    }
    if (section.found())
        section.end = contentEnd;
    return section;
}

std::string bundlesToYaml(const std::vector<BundleSpec>& bundles, const Scene& scene,
                          std::string* error, const std::string& eol) {
    if (bundles.empty())
        return "bundles: []" + eol;
    std::string out = "bundles:" + eol;
    std::set<std::string> names;
    const int robots = static_cast<int>(scene.robots.size());
    for (const BundleSpec& b : bundles) {
        const std::string who = "bundle '" + b.name + "'";
        if (b.name.empty())
            return fail(error, "a bundle has no name");
        if (!names.insert(b.name).second)
            return fail(error, "duplicate bundle name '" + b.name + "'");
        std::vector<LevelSpec> levels = b.levels;
        if (!levels.empty() && isFullLevel(levels.back(), scene))
            levels.pop_back();
        out += "  - name: " + scalar(b.name) + eol;
        out += "    levels:";
        out += levels.empty() ? " []" + eol : eol;
        for (std::size_t k = 0; k < levels.size(); ++k) {
            const std::string where = who + ", level " + std::to_string(k + 1);
            if (levels[k].components.empty())
                return fail(error, where + " has no robots");
            out += "      - [";
            for (std::size_t i = 0; i < levels[k].components.size(); ++i) {
                const ComponentSpec& c = levels[k].components[i];
                if (c.robot < 0 || c.robot >= robots)
                    return fail(error, where + " names robot " + std::to_string(c.robot) +
                                           ", which the scene does not have");
                out += (i ? ", " : "") + componentText(c, scene.robots[c.robot]);
            }
            out += "]" + eol;
        }
        // The loader appends the full problem unless the last written level is it.
        const bool appended = levels.empty() || !isFullLevel(levels.back(), scene);
        const std::size_t loaded = levels.size() + (appended ? 1 : 0);
        struct PerLevel {
            const char* key;
            const char* noun;
            const std::vector<int>* values;
        };
        for (const PerLevel& list : {PerLevel{"expected", "counts", &b.expected},
                                     PerLevel{"samples", "budgets", &b.samples}}) {
            const std::vector<int>* values = list.values;
            const std::string key = list.key;
            if (values->empty())
                continue;
            if (values->size() != loaded)
                return fail(error, who + ": '" + key + "' has " + std::to_string(values->size()) +
                                       " " + list.noun + " for " + std::to_string(loaded) +
                                       " levels");
            out += "    " + key + ": [";
            for (std::size_t i = 0; i < values->size(); ++i)
                out += (i ? ", " : "") + std::to_string((*values)[i]);
            out += "]" + eol;
        }
    }
    return out;
}

std::string replaceBundles(const std::string& sceneText, const std::vector<BundleSpec>& bundles,
                           const Scene& scene, std::string* error) {
    const TextSection section = findBundlesSection(sceneText);
    const std::size_t firstBreak = sceneText.find('\n');
    const std::string eol =
        firstBreak != std::string::npos && firstBreak > 0 && sceneText[firstBreak - 1] == '\r'
            ? "\r\n"
            : "\n";
    std::string result;
    if (section.found()) {
        const std::string yaml = bundlesToYaml(bundles, scene, error, eol);
        if (yaml.empty())
            return {};
        result = sceneText.substr(0, section.begin) + yaml + sceneText.substr(section.end);
    } else if (bundles.empty()) {
        result = sceneText;
    } else {
        const std::string yaml = bundlesToYaml(bundles, scene, error, eol);
        if (yaml.empty())
            return {};
        result = sceneText;
        if (!result.empty() && result.back() != '\n')
            result += eol;
        result += yaml;
    }
    try {
        const YAML::Node root = YAML::Load(result);
        if (!root.IsMap())
            return fail(error, "the scene file is not a YAML map");
        const YAML::Node written = root["bundles"];
        if (!bundles.empty() || section.found()) {
            if (!written || !written.IsSequence() || written.size() != bundles.size())
                return fail(error, "the bundles written do not read back as a list of " +
                                       std::to_string(bundles.size()));
            for (std::size_t i = 0; i < bundles.size(); ++i)
                if (!written[i].IsMap() || !written[i]["name"] ||
                    written[i]["name"].as<std::string>() != bundles[i].name)
                    return fail(error, "bundle '" + bundles[i].name + "' does not read back");
        }
    } catch (const YAML::Exception& e) {
        return fail(error, std::string("the edited scene is not valid YAML: ") + e.what());
    }
    return result;
}

}  // namespace mex
