#pragma once
/// \file SceneWriter.h
/// The one writer of the scene format: a whole Scene as a scene file that
/// loadScene() reads into an equal scene (robots, obstacles, bundles,
/// parameters), and the `bundles:` section or one entry of it, which
/// SceneFileEdit.h splices into a file's own text.

#include <string>
#include <vector>

#include "scene/Scene.h"

namespace mex {

/// YAML text of \p scene. URDF and mesh paths are written as given in the
/// scene (absolute after loading), so the text loads from any folder, or,
/// when \p folder is given, relative to that folder (where the text will be
/// saved), so that the file moves with its meshes. Its
/// `bundles:` section is bundlesToYaml(scene.bundles); throws
/// std::invalid_argument with that function's message when a bundle cannot be
/// written (never for a scene that was loaded).
std::string sceneToYaml(const Scene& scene, const std::string& folder = "");

/// One entry of `bundles:` for \p bundle: a `- name:` line at \p indent, then
/// `levels:` with one flow list per level, then `expected:` and `samples:` when
/// not empty. A robot in full with its own space is written by its bare name.
/// A final full problem of \p scene is left out, since the loader appends it
/// (kept when the level before it is the full problem too, so that the level
/// count reads back the same). Every line ends with \p eol. Returns an empty
/// string and sets \p error when the bundle cannot be written (no name, a level
/// without robots, a robot index outside \p scene, `expected` or `samples` not
/// counting every level the loader will read, the full problem included).
std::string bundleToYaml(const BundleSpec& bundle, const Scene& scene, std::string* error,
                         const std::string& eol = "\n", const std::string& indent = "  ");

/// The `bundles:` section for \p bundles: a `bundles:` line and bundleToYaml()
/// of each (`bundles: []` when there are none). Returns an empty string and
/// sets \p error when a bundle cannot be written or two share a name.
std::string bundlesToYaml(const std::vector<BundleSpec>& bundles, const Scene& scene,
                          std::string* error, const std::string& eol = "\n");

}  // namespace mex
