#pragma once
/// \file SceneSections.h
/// The scene sections of a scene file: `workspace:`, `explorer:`, each entry
/// of `robots:` and `obstacles:`. Internal to the scene loader, like YamlReader.h.

#include <set>
#include <string>
#include <vector>

#include "scene/Scene.h"
#include "scene/YamlReader.h"

namespace mex {

/// Reads the scene sections into a Scene, reporting through a YamlReader. The
/// loader calls them in the order they depend on each other: the workspace before the
/// robots, whose start and goal must lie inside it.
class SceneSections {
  public:
    /// Reads with \p reader into \p scene; both must outlive this object.
    SceneSections(YamlReader& reader, Scene& scene) : r_(reader), s_(scene) {}

    /// The `workspace:` map (min and max corners).
    void workspace(const YAML::Node& n);
    /// The `explorer:` map: every key, range and meaning from the parameter table.
    void explorer(const YAML::Node& n);
    /// One entry of `robots:`; appended to the scene only if it is usable.
    void robot(const YAML::Node& n);
    /// One entry of `obstacles:`; appended to the scene only if it is usable.
    void obstacle(const YAML::Node& n);

  private:
    /// Robots and obstacles share one namespace: the GUI and messages name both alike.
    bool uniqueName(const YAML::Node& n, const std::string& name);
    /// Reads `mesh:` with its `scale:` and `mesh_axes:` from the map \p n into \p out.
    bool mesh(const YAML::Node& n, const std::string& what, Shape& out);
    /// Reads a start or goal and checks it against the workspace and joint limits.
    bool configuration(const YAML::Node& n, const std::string& field, Robot& rb,
                       std::vector<double>& out);

    YamlReader& r_;
    Scene& s_;
    std::set<std::string> names_;
};

}  // namespace mex
