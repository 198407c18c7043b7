#pragma once
/// \file BundleSummary.h
/// What the fiber-bundle editor tells about a sequence in words: the core's
/// verdict on it and a line per level. Apart from the editor so that the
/// wording has one home and the editor only lays it out.

#include <QString>

#include "scene/Scene.h"

namespace mex {

/// Whether \p spec is admissible on \p scene by the core's validation
/// (FiberBundle::build); \p message gets "admissible" or the first problem.
/// A level without robots is refused first: the scene file cannot hold one.
bool checkBundle(const Scene& scene, const BundleSpec& spec, QString* message);

/// The level list's line for level \p level of \p spec: its number, then its
/// robots, each with geometry and space where they differ from the robot's
/// own ("1: a [sphere, R2], b"); the last level reads "full problem".
QString levelSummary(const Scene& scene, const BundleSpec& spec, int level);

}  // namespace mex
