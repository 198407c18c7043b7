#pragma once
/// \file ConvergencePlot.h
/// The convergence picture: minima found and best cost over exploration
/// time, one curve per level (and per baseline). A painter over a QPainter,
/// so that the live dock (ConvergenceChart) and `motion-explorer-cli bench
/// --plot` (PNG files) draw the same chart. Needs QtGui only.

#include <QColor>
#include <QPainter>
#include <QRectF>
#include <QSize>
#include <QString>

#include <utility>
#include <vector>

namespace mex {

/// One curve: what one level (or one baseline run) found over time.
struct ConvergenceCurve {
    QString label;                                ///< Legend text ("level 2 (4 dof)").
    int colorIndex = 0;                           ///< Index into convergenceColor() (the level).
    bool baseline = false;                        ///< Drawn dashed, not in the cost panel.
    double start = 0.0;                           ///< Seconds at which the curve starts.
    double end = 0.0;                             ///< Seconds at which it stops (>= start).
    std::vector<std::pair<double, int>> minima;   ///< (seconds, minima so far), ascending.
    std::vector<std::pair<double, double>> cost;  ///< (seconds, best cost so far), ascending.
};

/// Colour of curve \p index (levels in order; shared by the legend and tests).
QColor convergenceColor(int index);

/// Paints the chart into \p rect: a title (none if empty), a "minima found" step panel
/// above a "best cost" step panel, a shared time axis and a legend. An empty
/// \p curves gives the axes and a hint. Axes take only as many tick labels
/// as fit their length, so that none overlaps another however small the
/// rect; \p tickLabels, when given, receives the box of each one drawn.
void paintConvergence(QPainter& painter, const QRectF& rect, const QString& title,
                      const std::vector<ConvergenceCurve>& curves,
                      std::vector<QRectF>* tickLabels = nullptr);

/// Renders the chart to the PNG file \p path at \p size (white background).
/// False with \p error when the file cannot be written.
bool writeConvergencePng(const QString& path, const QString& title,
                         const std::vector<ConvergenceCurve>& curves, QSize size, QString* error);

}  // namespace mex
