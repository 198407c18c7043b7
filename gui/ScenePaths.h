#pragma once
/// \file ScenePaths.h
/// Where the application finds its bundled scenes, installed or in the source tree.

#include <QString>

namespace mex {

/// The default scene: `../share/motion-explorer/scenes/default.yaml` next to
/// the executable if installed, else the source tree's `scenes/default.yaml`;
/// empty if neither exists.
QString defaultScenePath();

/// The folder of the bundled scenes (same search as defaultScenePath()), or
/// an empty string if there is none.
QString scenesDirectory();

}  // namespace mex
