#pragma once
/// \file MeshLoader.h
/// Loads STL, DAE and OBJ files through assimp, once per file and scale.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "geometry/Shape.h"

namespace mex {

/// Loads the triangles of \p path scaled by \p scale, flattening the file's
/// node hierarchy, its axes taken as \p axes says. Results are cached, so a
/// mesh used by many links or robots is read and stored once. Thread-safe.
/// Returns nullptr and sets \p error when the file is missing or holds no
/// triangles.
std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path, const Eigen::Vector3d& scale,
                                             std::string* error, MeshAxes axes = MeshAxes::File);

}  // namespace mex
