#pragma once
/// \file ExplorerParams.h
/// The explorer's parameters (paper section 4 defaults). Their names, ranges,
/// units and documentation are declared once, in ParameterTable.h.

namespace mex {

/// Explorer parameters. Factors multiply the measure mu of the level's space,
/// as the paper defines them.
struct ExplorerParams {
    int minimaPerExpansion = 5;  ///< N.
    /// t_b in seconds. With a stopping rule it caps an expansion; without
    /// one (and no sample budget) it is the budget; 0 = no cap / until cancelled.
    double budgetSeconds = 60.0;
    int budgetSamples = 0;  ///< Fixed sample budget per expansion; 0 = none.
    /// Stopping rule (SPARS's, less its cycles): sampling ends once start and
    /// goal are joined and the sparse roadmap took no guard or connector for
    /// this many consecutive valid samples (useful cycles are taken but do
    /// not reset the count). 0 = off. A sample budget overrides it.
    int saturation = 1000;
    /// Most samples an expansion draws under the stopping rule; 0 = no cap.
    int sampleCap = 200000;
    double visibilityFactor = 0.15;    ///< delta_S = factor * mu.
    double biasFactor = 0.05;          ///< rho = factor * mu.
    double perturbationFactor = 1e-3;  ///< epsilon = factor * mu.
    /// Bridge test for narrow passages: a sample in collision gets a partner
    /// at distance ~ factor * mu; if that collides too, their free midpoint
    /// is taken. 0 = off, the default: in the corridor cases it added few
    /// free samples (914 against 854 in 200000 draws, factor 0.02).
    double bridgeFactor = 0.0;
    unsigned seed = 1;  ///< Random seed of an exploration.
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
