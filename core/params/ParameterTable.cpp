#include "params/ParameterTable.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace mex {

namespace {

using Type = ParameterSpec::Type;

// Members are reached through small lambdas (no captures: they decay to the
// function pointers the table holds).
const std::vector<ParameterSpec> kTable = {
    {"minima", "minima_per_expansion", "--minima", "Minima (N)", Type::Integer, 1, 1000, 1, "", "",
     "N: at most this many new minima per expansion.", false,
     [](const ExplorerParams& p) { return double(p.minimaPerExpansion); },
     [](ExplorerParams& p, double v) { p.minimaPerExpansion = int(std::lround(v)); }},
    {"budget", "budget_seconds", "--budget", "Budget", Type::Real, 0, 1e6, 0.1, "s", "none",
     "t_b: seconds of one expansion: a cap under the stopping rule, the budget without it (when "
     "no sample budget is set); 0 sets no cap, or runs until cancelled.",
     false, [](const ExplorerParams& p) { return p.budgetSeconds; },
     [](ExplorerParams& p, double v) { p.budgetSeconds = v; }},
    {"samples", "budget_samples", "--samples", "Samples", Type::Integer, 0, 1e9, 100, "samples",
     "none (use time)",
     "Samples per expansion, reproducible on any machine; 0 uses the time budget.", false,
     [](const ExplorerParams& p) { return double(p.budgetSamples); },
     [](ExplorerParams& p, double v) { p.budgetSamples = int(std::lround(v)); }},
    {"saturation", "saturation", "--saturation", "Stop after quiet samples", Type::Integer, 0, 1e9,
     100, "samples", "off",
     "Stopping rule: sampling ends once start and goal are joined and the sparse roadmap took "
     "no new guard or connector for this many consecutive valid samples (useful cycles do not "
     "count). A "
     "sample budget overrides it; 0 turns it off.",
     false, [](const ExplorerParams& p) { return double(p.saturation); },
     [](ExplorerParams& p, double v) { p.saturation = int(std::lround(v)); }},
    {"sample_cap", "sample_cap", "--sample-cap", "Sample cap", Type::Integer, 0, 1e9, 1000,
     "samples", "none", "Most samples one expansion draws under the stopping rule; 0 sets no cap.",
     false, [](const ExplorerParams& p) { return double(p.sampleCap); },
     [](ExplorerParams& p, double v) { p.sampleCap = int(std::lround(v)); }},
    {"level_samples", "level_samples", "--level-samples", "Bundle's budget per level", Type::Flag,
     0, 1, 1, "", "",
     "Where the bundle lists samples per level, use those in place of 'samples' (when a sample "
     "budget is set).",
     false, [](const ExplorerParams& p) { return p.levelSamples ? 1.0 : 0.0; },
     [](ExplorerParams& p, double v) { p.levelSamples = v != 0.0; }},
    {"cycling", "show_cycling", "--cycling", "Show cycling minima", Type::Flag, 0, 1, 1, "", "",
     "List minima in which robots loop about each other or about an obstacle, or a robot "
     "turns a full turn about itself (marked as cycling); by default they are hidden.",
     false, [](const ExplorerParams& p) { return p.showCycling ? 1.0 : 0.0; },
     [](ExplorerParams& p, double v) { p.showCycling = v != 0.0; }},
    {"seed", "seed", "--seed", "Seed", Type::Integer, 0, 4294967295.0, 1, "", "",
     "Random seed of the exploration.", false,
     [](const ExplorerParams& p) { return double(p.seed); },
     [](ExplorerParams& p, double v) { p.seed = unsigned(std::llround(v)); }},
    {"visibility", "visibility", "--visibility", "Visibility \u03b4_S/\u03bc", Type::Real, 1e-6, 1,
     0.01, "\u00d7 \u03bc", "", "delta_S = factor * mu: visibility radius of the sparse graph.",
     false, [](const ExplorerParams& p) { return p.visibilityFactor; },
     [](ExplorerParams& p, double v) { p.visibilityFactor = v; }},
    {"bias", "bias", "--bias", "Bias \u03c1/\u03bc", Type::Real, 1e-9, 1, 0.01, "\u00d7 \u03bc", "",
     "rho = factor * mu: spread of base samples about the selected minimum.", false,
     [](const ExplorerParams& p) { return p.biasFactor; },
     [](ExplorerParams& p, double v) { p.biasFactor = v; }},
    {"perturbation", "perturbation", "--perturbation", "Perturbation \u03b5/\u03bc", Type::Real,
     1e-12, 1, 1e-4, "\u00d7 \u03bc", "", "epsilon = factor * mu: perturbation of base samples.",
     false, [](const ExplorerParams& p) { return p.perturbationFactor; },
     [](ExplorerParams& p, double v) { p.perturbationFactor = v; }},
    {"bridge", "bridge", "--bridge", "Bridge test \u03c3/\u03bc", Type::Real, 0, 1, 0.005,
     "\u00d7 \u03bc", "off",
     "Narrow passages: a sample in collision gets a partner about factor * mu away; when that "
     "collides too, their free midpoint is sampled (the bridge test). 0 turns it off.",
     false, [](const ExplorerParams& p) { return p.bridgeFactor; },
     [](ExplorerParams& p, double v) { p.bridgeFactor = v; }},
    {"resolution", "resolution", "--resolution", "Resolution", Type::Real, 1e-6, 0.5, 0.001,
     "\u00d7 extent", "",
     "Motion check step as a fraction of the space's extent; a change starts a new tree.", true,
     [](const ExplorerParams& p) { return p.resolution; },
     [](ExplorerParams& p, double v) { p.resolution = v; }},
};

}  // namespace

double ParameterSpec::defaultValue() const {
    return get(ExplorerParams());
}

std::string ParameterSpec::format(double value) const {
    if (type == Type::Flag)
        return value != 0.0 ? "true" : "false";
    if (type == Type::Integer)
        return std::to_string(std::llround(value));
    // The shortest text that reads back to the same double, without an
    // exponent where a person would write none ("60", not "6e+01").
    char buffer[32];
    const double size = std::fabs(value);
    const bool plain = size == 0.0 || (size >= 1e-4 && size < 1e15);
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
        if (std::strtod(buffer, nullptr) == value && (!plain || !std::strchr(buffer, 'e')))
            break;
    }
    return buffer;
}

std::string ParameterSpec::range() const {
    if (type == Type::Flag)
        return "true or false";
    return format(min) + " to " + format(max);
}

std::string ParameterSpec::check(double value, const std::string& name) const {
    if (type == Type::Flag)
        return value == 0.0 || value == 1.0 ? std::string()
                                            : "'" + name + "' must be true or false";
    if (!std::isfinite(value) || value < min || value > max)
        return "'" + name + "' must be from " + range() + (*unit ? std::string(" ") + unit : "") +
               ", not " + format(value);
    if (type == Type::Integer && value != std::floor(value))
        return "'" + name + "' must be a whole number, not " + format(value);
    return {};
}

double ParameterSpec::clamp(double value) const {
    if (!std::isfinite(value))
        return defaultValue();
    const double v = value < min ? min : value > max ? max : value;
    return type == Type::Real ? v : std::round(v);
}

const std::vector<ParameterSpec>& parameterTable() {
    return kTable;
}

namespace {
/// The entry whose name \p field equals \p name, or nullptr.
const ParameterSpec* findBy(const char* ParameterSpec::*field, const std::string& name) {
    for (const ParameterSpec& s : kTable)
        if (name == s.*field)
            return &s;
    return nullptr;
}
}  // namespace

const ParameterSpec* parameterByKey(const std::string& key) {
    return findBy(&ParameterSpec::key, key);
}

const ParameterSpec* parameterByJsonKey(const std::string& jsonKey) {
    return findBy(&ParameterSpec::jsonKey, jsonKey);
}

const ParameterSpec* parameterByFlag(const std::string& flag) {
    return findBy(&ParameterSpec::flag, flag);
}

std::string checkParameters(const ExplorerParams& params) {
    for (const ParameterSpec& s : kTable) {
        std::string why = s.check(s.get(params), s.key);
        if (!why.empty())
            return why;
    }
    return {};
}

}  // namespace mex
