#pragma once
/// \file ConvergenceChart.h
/// The live convergence dock: minima found and best cost over exploration
/// time, one curve per expansion, coloured by the level it grows. Fed by the
/// main window from the worker's signals; paints with paintConvergence().

#include <QElapsedTimer>
#include <QWidget>

#include <vector>

#include "ConvergencePlot.h"
#include "explorer/Snapshots.h"

namespace mex {

/// A QWidget showing the convergence of the expansions made so far.
class ConvergenceChart : public QWidget {
    Q_OBJECT
  public:
    /// An empty chart.
    explicit ConvergenceChart(QWidget* parent = nullptr);

    /// Forgets every curve (a new tree).
    void clear();
    /// An expansion growing level \p level (0-based, \p dof degrees of
    /// freedom) started; its curve begins where the last one ended.
    void beginExpansion(int level, int dof);
    /// The running expansion is \p elapsed seconds old (extends its curve).
    void setElapsed(double elapsed);
    /// The running expansion found a minimum of cost \p cost just now.
    void addMinimum(double cost);
    /// The running expansion ended after \p seconds.
    void endExpansion(double seconds);
    /// Draws what a saved tree tells of its expansions (a reopened session):
    /// one curve per node that has children, in the order their first
    /// minima were found, each minimum at the exploration time it was
    /// found. Sessions keep no expansion's end, so a curve ends at its last
    /// minimum. Replaces every curve; \p records may hold the root.
    void restore(const std::vector<MinimumRecord>& records);

    /// The curves drawn, oldest first.
    const std::vector<ConvergenceCurve>& curves() const { return curves_; }
    /// Seconds of exploration shown (the sum of the expansions' durations).
    double explorationTime() const;
    /// Whether an expansion is running.
    bool isRunning() const { return running_; }

    QSize sizeHint() const override { return {520, 300}; }
    QSize minimumSizeHint() const override { return {240, 160}; }

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    double now() const;

    std::vector<ConvergenceCurve> curves_;
    QElapsedTimer clock_;  ///< Since the running expansion began.
    bool running_ = false;
};

}  // namespace mex
