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

}  // namespace mex::cli
