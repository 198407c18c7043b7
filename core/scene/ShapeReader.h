#pragma once
/// \file ShapeReader.h
/// Reads the `pose:`, `color:` and `shape:` maps that robots and obstacles
/// share. Internal to the scene loader, like YamlReader.h.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "geometry/Shape.h"
#include "scene/YamlReader.h"

namespace mex {

/// The pose at translation \p xyz turned by roll, pitch, yaw \p rpy (about
/// fixed x, y, z, as URDF writes them); a vector of another length counts as zero.
Eigen::Isometry3d fromXyzRpy(const std::vector<double>& xyz, const std::vector<double>& rpy);

/// A `{xyz: [..], rpy: [..]}` map into \p out; either key may be left out.
/// \p what names the map in messages.
bool readPose(YamlReader& r, const YAML::Node& n, const std::string& what, Eigen::Isometry3d& out);

/// Three or four components in [0, 1]; alpha defaults to opaque.
bool readColor(YamlReader& r, const YAML::Node& n, Color& out);

/// A primitive `shape:` map (disk, sphere, box, cylinder, capsule) into \p out.
bool readShape(YamlReader& r, const YAML::Node& n, const std::string& what, Shape& out);

}  // namespace mex
