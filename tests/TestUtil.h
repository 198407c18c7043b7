#pragma once
// Helpers shared by the test suites.

#include <QTemporaryDir>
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

/// A writable copy of the file \p from as \p name in \p dir, replacing an
/// older one; empty if it cannot be made.
inline QString fileCopy(const QTemporaryDir& dir, const QString& from, const QString& name) {
    const QString to = dir.filePath(name);
    QFile::remove(to);
    if (!QFile::copy(from, to))
        return {};
    QFile::setPermissions(to, QFile::permissions(to) | QFileDevice::WriteOwner);
    return to;
}

/// A writable copy of the shipped scene \p shipped (relative to scenes/) as
/// \p name in \p dir (fileCopy). Tests that edit or save a scene work on
/// such a copy.
inline QString sceneCopy(const QTemporaryDir& dir, const QString& shipped, const QString& name) {
    return fileCopy(dir, QStringLiteral(MEX_SOURCE_DIR "/scenes/") + shipped, name);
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

/// Two disks that must swap places in a corridor too narrow for them to
/// pass each other: a level whose roadmap never joins start and goal.
inline Scene corridorTooNarrow() {
    return sceneFromText(R"(
workspace: {min: [-1, -0.2, -1], max: [1, 0.2, 1]}
robots:
  - {name: a, shape: {type: disk, radius: 0.15}, space: R2, start: [-0.7, 0], goal: [0.7, 0]}
  - {name: b, shape: {type: disk, radius: 0.15}, space: R2, start: [0.7, 0], goal: [-0.7, 0]}
obstacles:
  - {name: top, shape: {type: box, size: [3, 0.2, 1]}, pose: {xyz: [0, 0.28, 0]}}
  - {name: bottom, shape: {type: box, size: [3, 0.2, 1]}, pose: {xyz: [0, -0.28, 0]}}
)");
}

}  // namespace mex::test
