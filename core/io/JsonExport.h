#pragma once
/// \file JsonExport.h
/// The local-minima tree as JSON: scene, bundle, parameters, and every node
/// with its parent, level, cost, time found and waypoints.

#include <string>

#include "explorer/Explorer.h"

namespace mex {

/// JSON text for the explorer's current tree (format version 1).
std::string treeToJson(const Explorer& explorer);

/// Writes treeToJson() to \p path atomically (temporary file, then rename).
/// Returns false and sets \p error on failure.
bool writeTreeJson(const Explorer& explorer, const std::string& path, std::string* error);

/// Writes \p text to \p path through a temporary file in the same folder and
/// a rename, so a crash never leaves a half-written file behind.
bool writeFileAtomically(const std::string& path, const std::string& text, std::string* error);

}  // namespace mex
