#pragma once
/// \file OmplAppProblem.h
/// Reads OMPL.app's problem files (`.cfg`): one rigid mesh robot among mesh
/// obstacles, planar (SE2) or spatial (SE3), placed exactly as OMPL.app
/// places them.
///
/// The `[problem]` section names the robot and world meshes (relative to the
/// file), `start.x/.y/.theta` and `goal.*` for planar problems, or
/// `start.x/.y/.z` with an axis-angle `start.axis.x/.y/.z` and `start.theta`
/// for spatial ones, and the bounds `volume.min.*`, `volume.max.*` (inferred
/// from the world's bounding box when absent, as OMPL.app does). Meshes are
/// read as assimp reads them by default (MeshAxes::Assimp), and the robot is
/// moved by the mean of its vertices (its z kept for planar problems), as
/// OMPL.app's geometry does: the robot's frame is that mean, and a planar
/// robot's `base` lifts it back to the mean's height. `[benchmark]` and `[planner]` are ignored; other
/// sections and unknown keys are warnings.

#include <string>

#include "scene/Diagnostics.h"
#include "scene/Scene.h"

namespace mex {

/// Whether \p path names an OMPL.app problem file (extension `.cfg`, any case).
bool isOmplAppProblem(const std::string& path);

/// Reads OMPL.app problem text; \p name stands for the file in messages and
/// \p baseDir resolves the mesh paths. The scene has the robot `robot`, the
/// obstacle `world` and the full problem as its only bundle. Warnings go to
/// \p diagnostics; on any error throws LoadError with every message found,
/// each naming the file, the line and the key.
Scene loadOmplAppProblemFromString(const std::string& text, const std::string& name,
                                   const std::string& baseDir, Diagnostics& diagnostics);

}  // namespace mex
