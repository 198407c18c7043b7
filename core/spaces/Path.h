#pragma once
/// \file Path.h
/// A path on one level of a fiber bundle.

#include <vector>

namespace mex {

/// A path on one level: configurations in the level's flat layout (see
/// LevelSpace), start first. Straight motions join consecutive waypoints.
using Path = std::vector<std::vector<double>>;

}  // namespace mex
