#pragma once
/// \file Commands.h
/// The sub-commands of motion-explorer-cli. Each returns the process exit code.

#include <string>
#include <vector>

namespace mex::cli {

/// `check SCENE`: prints robots, bundles and start/goal validity per level.
int check(const std::vector<std::string>& args);

/// `explore SCENE [...]`: expands nodes and prints / writes the tree.
int explore(const std::vector<std::string>& args);

/// `bench [SCENE...] [...]`: explorer against the baselines, and collision throughput.
int bench(const std::vector<std::string>& args);

/// `bench --fidelity [--seeds K] [--json FILE] [--markdown FILE]`: the
/// explorer's minima on constructed problems against their known classes.
int benchFidelity(const std::vector<std::string>& args);

/// `suggest SCENE [--top K] [--samples N] [--seed N]`: fiber-bundle
/// sequences proposed from the scene's structure, ranked by trial explorations.
int suggest(const std::vector<std::string>& args);

/// The shipped scenes folder (installed, or the source tree's).
std::string scenesDir();

}  // namespace mex::cli
