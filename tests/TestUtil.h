#pragma once
// Helpers shared by the test suites.

#include <QtTest>
#include <string>
#include <vector>

#include "scene/SceneLoader.h"

namespace mex::test {

/// Absolute path of a file in the source tree.
inline std::string sourcePath(const std::string& rel) {
    return std::string(MEX_SOURCE_DIR) + "/" + rel;
}

/// Absolute path of a file in tests/data.
inline std::string dataPath(const std::string& rel) {
    return std::string(MEX_TEST_DATA) + "/" + rel;
}

/// Whether ../shared (third-party test robots) is present.
inline bool haveShared() {
    return QFileInfo::exists(QString(MEX_SHARED_DIR) + "/robots");
}

/// Loads a scene from YAML text; fails the test with the messages if it does not load.
inline Scene sceneFromText(const std::string& yaml, const std::string& name = "test.yaml") {
    Diagnostics d;
    try {
        return loadSceneFromString(yaml, name, MEX_TEST_DATA, d);
    } catch (const LoadError& e) {
        qWarning("%s", e.what());
        throw;
    }
}

/// Which of two line robots (reals \p i and \p j of each waypoint) passes its
/// crossing parameter first (\p ci, \p cj), judged at the waypoint where the
/// first of them reaches it.
inline bool passesFirst(const std::vector<std::vector<double>>& p, int i, double ci, int j,
                        double cj) {
    for (const auto& x : p) {
        if (x[i] >= ci)
            return x[j] < cj;
        if (x[j] >= cj)
            return false;
    }
    return false;
}

}  // namespace mex::test
