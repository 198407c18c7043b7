#pragma once
/// \file BundleSections.h
/// The bundle sections of a scene file: each entry of `bundles:` with its
/// levels, their components and the geometry each robot has there. Internal
/// to the scene loader, like YamlReader.h.

#include <string>
#include <vector>

#include "scene/Scene.h"
#include "scene/YamlReader.h"

namespace mex {

/// Reads fiber-bundle sequences into Scene::bundles. Only what the file says
/// is checked here (names, robots that exist, spaces that parse); whether a
/// sequence is admissible is decided where bundles are built (validateBundle
/// in bundle/FiberBundle.h), since that needs the geometry of every level.
class BundleSections {
  public:
    /// Reads with \p reader into \p scene, whose robots must be read already;
    /// both must outlive this object.
    BundleSections(YamlReader& reader, Scene& scene) : r_(reader), s_(scene) {}

    /// One entry of `bundles:`; the full problem is appended as its last level
    /// when the file leaves it out. Appended to the scene only if it reads.
    void bundle(const YAML::Node& n);

  private:
    /// One whole number of \p what per level, each at least \p least.
    bool wholeNumbers(const YAML::Node& n, const std::string& field, const std::string& what,
                      size_t levels, int least, std::vector<int>& out);
    /// Whether \p level is the full problem: every robot, full geometry, its own space.
    bool sameAsFull(const LevelSpec& level) const;
    /// One robot of a level, as a bare name or a `{robot, geometry, space}` map;
    /// \p what names the level in messages.
    bool component(const YAML::Node& cn, const std::string& what, LevelSpec& level);
    /// The `geometry:` of a component: full, sphere, {sphere: R} or {links: K}.
    bool geometry(const YAML::Node& g, const std::string& what, ComponentSpec& c);

    YamlReader& r_;
    Scene& s_;
};

}  // namespace mex
