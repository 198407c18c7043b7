#pragma once
/// \file SceneWriter.h
/// Writes a Scene back as a scene file that loadScene() reads into an equal
/// scene (robots, obstacles, bundles, parameters).

#include <string>

#include "scene/Scene.h"

namespace mex {

/// YAML text of \p scene. URDF and mesh paths are written as given in the
/// scene (absolute after loading), so the text loads from any folder.
std::string sceneToYaml(const Scene& scene);

}  // namespace mex
