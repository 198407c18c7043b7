#pragma once
/// \file ExplorerParams.h
/// The explorer's parameters (paper section 4 defaults). Their names, ranges,
/// units and documentation are declared once, in ParameterTable.h.

namespace mex {

/// Explorer parameters. Factors multiply the measure mu of the level's space,
/// as the paper defines them.
struct ExplorerParams {
    int minimaPerExpansion = 5;        ///< N.
    double budgetSeconds = 1.0;        ///< t_b; 0 (with no sample budget) = until cancelled.
    int budgetSamples = 0;             ///< Sample budget per expansion; 0 = none.
    double visibilityFactor = 0.15;    ///< delta_S = factor * mu.
    double biasFactor = 0.05;          ///< rho = factor * mu.
    double perturbationFactor = 1e-3;  ///< epsilon = factor * mu.
    unsigned seed = 1;                 ///< Random seed of an exploration.
    /// Motion check step, fraction of the space's extent. Fixed when an
    /// explorer builds its levels: changing it means a new explorer.
    double resolution = 0.01;
    /// Whether a bundle's per-level budgets (BundleSpec::samples) replace
    /// budgetSamples on their levels; false makes budgetSamples apply to all.
    bool levelSamples = true;
    /// Whether cycling minima (robots looping about each other or an
    /// obstacle, minima/Cycling.h) are listed, marked; false hides them.
    bool showCycling = false;
};

}  // namespace mex
