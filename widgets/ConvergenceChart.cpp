#include "ConvergenceChart.h"

#include <QPainter>

#include <algorithm>

namespace mex {

ConvergenceChart::ConvergenceChart(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_OpaquePaintEvent);
    setToolTip(
        tr("Minima found and best cost over exploration time, one curve per expansion, "
           "coloured by level"));
}

void ConvergenceChart::clear() {
    curves_.clear();
    running_ = false;
    update();
}

double ConvergenceChart::explorationTime() const {
    return curves_.empty() ? 0.0 : curves_.back().end;
}

double ConvergenceChart::now() const {
    return curves_.back().start + clock_.nsecsElapsed() * 1e-9;
}

void ConvergenceChart::beginExpansion(int level, int dof) {
    ConvergenceCurve c;
    c.label = tr("level %1 (%2 dof)").arg(level + 1).arg(dof);
    c.colorIndex = level;
    c.start = c.end = explorationTime();
    curves_.push_back(c);
    clock_.start();
    running_ = true;
    update();
}

void ConvergenceChart::setElapsed(double elapsed) {
    if (!running_)
        return;
    curves_.back().end = std::max(curves_.back().end, curves_.back().start + elapsed);
    update();
}

void ConvergenceChart::addMinimum(double cost) {
    if (!running_)
        return;
    ConvergenceCurve& c = curves_.back();
    // Never before the last point: queued signals may overtake the clock.
    double t = std::max(now(), c.end);
    if (!c.minima.empty())
        t = std::max(t, c.minima.back().first);
    const int count = c.minima.empty() ? 1 : c.minima.back().second + 1;
    c.minima.emplace_back(t, count);
    if (c.cost.empty() || cost < c.cost.back().second)
        c.cost.emplace_back(t, cost);
    c.end = t;
    update();
}

void ConvergenceChart::endExpansion(double seconds) {
    if (!running_)
        return;
    ConvergenceCurve& c = curves_.back();
    double last = c.start + seconds;
    if (!c.minima.empty())
        last = std::max(last, c.minima.back().first);
    c.end = std::max(c.end, last);
    running_ = false;
    update();
}

void ConvergenceChart::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    // The dock's title names the chart; its room goes to the curves.
    paintConvergence(p, QRectF(rect()), QString(), curves_);
}

}  // namespace mex
