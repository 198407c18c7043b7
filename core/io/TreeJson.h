#pragma once
/// \file TreeJson.h
/// The JSON pieces that tree exports and sessions share — the parameters
/// object and one tree node — so that both files name them alike. Internal
/// to core/io.

#include <nlohmann/json.hpp>

#include <string>

#include "minima/LocalMinimaTree.h"
#include "params/ExplorerParams.h"
#include "scene/Diagnostics.h"

namespace mex {

/// The "parameters" object: every parameter of the table by its session key.
nlohmann::json parametersToJson(const ExplorerParams& params);

/// Reads a "parameters" object. A missing parameter keeps its default (older
/// files lack some); a value out of range is clamped into range with a
/// warning at \p where, so that a file written by an older version with a
/// looser range still opens with its tree. Throws nlohmann::json::exception
/// for values of the wrong type.
ExplorerParams parametersFromJson(const nlohmann::json& j, const SourceLocation& where,
                                  Diagnostics& warnings);

/// One node of the tree with its path.
nlohmann::json nodeToJson(const MinimumNode& node);

}  // namespace mex
