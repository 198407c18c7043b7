#pragma once
/// \file BenchPlot.h
/// `bench --plot DIR`: one convergence chart (PNG) per scene, drawn by the
/// application's own chart painter (widgets/ConvergencePlot) offscreen.

#include <string>

#include "bench/Benchmark.h"

namespace mex::cli {

/// Whether this build can write plots (it was built with Qt).
bool canPlot();

/// Writes \p path: the levels of \p run one after the other on a shared time
/// axis, with the baselines \p a (OMPL restarts) and \p b (one level) on the
/// full problem. False with \p error on failure.
bool writeBenchPlot(const std::string& path, const std::string& title, const ExplorerRun& run,
                    const BaselineRun& a, const BaselineRun& b, std::string* error);

}  // namespace mex::cli
