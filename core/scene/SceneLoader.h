#pragma once
/// \file SceneLoader.h
/// Reads scene files (YAML). The format is described in README.md.

#include <string>

#include "scene/Diagnostics.h"
#include "scene/Scene.h"

namespace mex {

/// Loads the scene file at \p path: our YAML, or an OMPL.app problem when the
/// name ends in `.cfg` (OmplAppProblem.h). Relative paths inside it (URDF files,
/// meshes) are resolved against the file's folder. Fiber-bundle sequences are
/// read, not judged: whether one is admissible needs the bundle layer above
/// scene/, so callers run validateBundle (bundle/FiberBundle.h) on each.
/// Warnings (a missing visual mesh) are added to \p diagnostics; on any error
/// throws LoadError holding every message found, each as file:line:column.
Scene loadScene(const std::string& path, Diagnostics& diagnostics);

/// Same as loadScene() for YAML text already in memory; \p name stands for the
/// file in messages and \p baseDir resolves relative paths.
Scene loadSceneFromString(const std::string& text, const std::string& name,
                          const std::string& baseDir, Diagnostics& diagnostics);

}  // namespace mex
