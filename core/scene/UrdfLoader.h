#pragma once
/// \file UrdfLoader.h
/// Reads a URDF file (urdfdom) into a RobotModel, loading meshes through assimp.

#include <memory>
#include <string>

#include "kinematics/RobotModel.h"
#include "scene/Diagnostics.h"

namespace mex {

/// Loads \p path. Mesh paths are resolved relative to the URDF file
/// ("package://name/..." is looked up in the URDF's folder and its parents).
/// A missing visual mesh is a warning and the link keeps its other geometry;
/// a missing collision mesh, an unsupported joint type or a parse error is an
/// error at \p where. Returns nullptr after an error.
std::shared_ptr<RobotModel> loadUrdf(const std::string& path, const SourceLocation& where,
                                     Diagnostics& diagnostics);

}  // namespace mex
