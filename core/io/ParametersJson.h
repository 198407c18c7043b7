#pragma once
/// \file ParametersJson.h
/// Explorer parameters as JSON, shared by the tree export and sessions so
/// both files name the parameters alike. Internal to core/io.

#include <nlohmann/json.hpp>

#include "scene/Scene.h"

namespace mex {

/// The "parameters" object of tree and session files.
inline nlohmann::json parametersToJson(const ExplorerParams& p) {
    return {{"minima_per_expansion", p.minimaPerExpansion},
            {"budget_seconds", p.budgetSeconds},
            {"budget_samples", p.budgetSamples},
            {"visibility", p.visibilityFactor},
            {"bias", p.biasFactor},
            {"perturbation", p.perturbationFactor},
            {"seed", p.seed},
            {"resolution", p.resolution},
            {"level_samples", p.levelSamples}};
}

}  // namespace mex
