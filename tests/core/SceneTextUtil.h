#pragma once
// Scene files as text, for the tests of edits that must keep a file's bytes:
// reading them, finding a bundle's lines, comparing what loads back.

#include <QtTest>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "scene/SceneLoader.h"

namespace mex::test {

/// Whether \p a and \p b are the same sequence (source locations aside).
inline bool sameBundle(const BundleSpec& a, const BundleSpec& b) {
    if (a.name != b.name || a.levels.size() != b.levels.size() || a.expected != b.expected ||
        a.samples != b.samples)
        return false;
    for (std::size_t k = 0; k < a.levels.size(); ++k) {
        const auto &ca = a.levels[k].components, &cb = b.levels[k].components;
        if (ca.size() != cb.size())
            return false;
        for (std::size_t i = 0; i < ca.size(); ++i)
            if (ca[i].robot != cb[i].robot || ca[i].geometry.kind != cb[i].geometry.kind ||
                ca[i].geometry.radius != cb[i].geometry.radius ||
                ca[i].geometry.links != cb[i].geometry.links || ca[i].space != cb[i].space)
                return false;
    }
    return true;
}

/// The bytes of the file \p path.
inline std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// The lines of \p text, without their breaks.
inline std::vector<std::string> linesOf(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    for (std::string line; std::getline(ss, line);)
        out.push_back(line);
    return out;
}

/// Lines [first, last) of bundle \p name's entry in \p lines, found by its
/// `- name:` line; the entry ends before the next dash at that column or the
/// next line at column 0. {0, 0} when there is none.
inline std::pair<std::size_t, std::size_t> blockOf(const std::vector<std::string>& lines,
                                                   const std::string& name) {
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::size_t dash = lines[i].find("- name: ");
        if (dash == std::string::npos || lines[i].find_first_not_of(' ') != dash)
            continue;
        std::string value = lines[i].substr(dash + 8);
        if (value.size() >= 2 && (value[0] == '\'' || value[0] == '"'))
            value = value.substr(1, value.size() - 2);
        if (value != name)
            continue;
        std::size_t end = i + 1;
        while (end < lines.size() && !lines[end].empty() && lines[end][0] == ' ' &&
               lines[end].find_first_not_of(' ') > dash)
            ++end;
        return {i, end};
    }
    return {0, 0};
}

/// A scene loaded from \p text as if it were the file \p path.
inline Scene loadAs(const std::string& text, const std::string& path) {
    Diagnostics d;
    return loadSceneFromString(text, path, path.substr(0, path.rfind('/')), d);
}

/// Every scene file in scenes/.
inline std::vector<std::string> shippedScenes() {
    std::vector<std::string> out;
    const QDir scenes(QString(MEX_SOURCE_DIR) + "/scenes");
    for (const QString& f : scenes.entryList({"*.yaml"}, QDir::Files))
        out.push_back(scenes.filePath(f).toStdString());
    return out;
}

/// The scene files the text edits are tried on: every shipped one, and the
/// tee as it shipped with per-level sample budgets (tests/data), so that
/// 'samples' lists are edited too (no shipped scene has them).
inline std::vector<std::string> editedScenes() {
    std::vector<std::string> out = shippedScenes();
    out.push_back(std::string(MEX_TEST_DATA) + "/solovey_tee_level_budgets.yaml");
    return out;
}

/// Two disk robots, for scenes written by the tests.
inline const char* const kRobots = R"(robots:
  - {name: a, shape: {type: disk, radius: 0.1}, space: R2, start: [0, 0], goal: [1, 0]}
  - {name: b, shape: {type: disk, radius: 0.1}, space: R2, start: [0, 1], goal: [1, 1]}
)";

/// A scene with comments everywhere, its bundles section in the middle.
inline const char* const kCommented = R"(# A scene with comments everywhere.
name: commented
workspace: {min: [-2, -2, -1], max: [2, 2, 1]}
# the robots
robots:
  - {name: a, shape: {type: disk, radius: 0.1}, space: R2, start: [0, 0], goal: [1, 0]}
  - {name: b, shape: {type: disk, radius: 0.1}, space: R2, start: [0, 1], goal: [1, 1]}
bundles:   # the sequences
  # the first one
  - name: one
# a column-0 comment inside the list
    levels:
      - [a]   # just a

  - name: two
    levels: [[b]]

# explorer settings follow
explorer: {minima: 3}
# trailing comment
)";

}  // namespace mex::test
