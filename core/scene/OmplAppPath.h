#pragma once
/// \file OmplAppPath.h
/// Reads the solution paths OMPL.app writes (`.path` files), in either of the
/// two forms OMPL prints a geometric path:
/// - state by state: `Compound state [ RealVectorState [x y] SO2State [yaw] ]`
///   (SE3: `RealVectorState [x y z] SO3State [qx qy qz qw]`), one block per state;
/// - as a matrix: one state per line, its reals separated by blanks.

#include <string>
#include <vector>

#include "scene/Diagnostics.h"

namespace mex {

/// The states of the path in \p text, each with the reals of a flat layout
/// in the order written (SE2: x, y, yaw; SE3: x, y, z, qx, qy, qz, qw, which
/// is SpaceSpec's flat layout). Every state must hold \p reals numbers. On any
/// error (a state of another size, a word that is no number, an unclosed
/// bracket, no state at all) throws LoadError naming \p name and the line.
std::vector<std::vector<double>> readOmplAppPath(const std::string& text, const std::string& name,
                                                 int reals);

/// readOmplAppPath() on the file at \p path; a file that cannot be opened is a LoadError.
std::vector<std::vector<double>> loadOmplAppPath(const std::string& path, int reals);

}  // namespace mex
