#pragma once
/// \file CollisionChecker.h
/// Collision checking of one level's configurations: every present robot
/// against the obstacles, against each other, and against itself.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "bundle/Level.h"
#include "scene/Scene.h"

namespace mex {

struct CollisionGeometry;

/// Checks configurations of one level. Only the level's robots, with the
/// level's geometry, take part: an absent robot is never looked at.
/// Primitive pairs (sphere, disk, box) are decided analytically; everything
/// else goes to FCL with bounding volumes built once per mesh. isValid() is
/// safe to call from several threads at once.
class CollisionChecker {
  public:
    /// Prepares geometry for \p level of \p scene (both must outlive the checker).
    /// With \p erosion > 0 every robot shape is eroded by that fraction of its
    /// thinnest half extent (see eroded()); obstacles stay as they are, and
    /// the self-collision pairs are those of the full geometry, so every
    /// configuration valid for the full robots is valid here too.
    CollisionChecker(const Scene& scene, const Level& level, double erosion = 0.0);
    ~CollisionChecker();
    CollisionChecker(const CollisionChecker&) = delete;
    CollisionChecker& operator=(const CollisionChecker&) = delete;

    /// Whether configuration \p x (the level's flat layout) is collision-free.
    bool isValid(const double* x) const;
    /// Names of the first colliding pair at \p x ("disk1 / wall"), empty if free.
    std::string firstCollision(const double* x) const;
    /// Number of isValid() calls so far.
    std::uint64_t checks() const;
    /// Self-collision link pairs checked for the component of robot \p robot.
    int selfPairs(int robot) const;

  private:
    struct Body;
    struct Placed;
    bool collide(const double* x, std::string* who) const;

    const Scene& scene_;
    std::vector<std::unique_ptr<Body>> bodies_;
    std::vector<std::shared_ptr<const CollisionGeometry>> obstacles_;
    /// isValid() calls, counted in slots on separate cache lines: threads
    /// checking at once each bump their own slot (one shared counter cost
    /// more than a disk check, the line bouncing between the cores).
    struct alignas(64) Slot {
        std::atomic<std::uint64_t> n{0};
    };
    static constexpr size_t kSlots = 8;
    mutable std::array<Slot, kSlots> checks_;
};

}  // namespace mex
