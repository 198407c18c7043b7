#pragma once
// Helpers shared by the test suites.

#include <QtTest>
#include <string>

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

}  // namespace mex::test
