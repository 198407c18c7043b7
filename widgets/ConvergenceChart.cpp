#include "ConvergenceChart.h"

#include <QPainter>

#include <algorithm>
#include <map>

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

void ConvergenceChart::restore(const std::vector<MinimumRecord>& records) {
    curves_.clear();
    running_ = false;
    std::map<int, std::vector<const MinimumRecord*>> byParent;
    for (const MinimumRecord& r : records)
        if (r.parent >= 0)
            byParent[r.parent].push_back(&r);
    std::vector<std::vector<const MinimumRecord*>> expansions;
    for (auto& [parent, children] : byParent) {
        std::stable_sort(children.begin(), children.end(),
                         [](const MinimumRecord* a, const MinimumRecord* b) {
                             return a->timeFound < b->timeFound;
                         });
        expansions.push_back(children);
    }
    std::stable_sort(expansions.begin(), expansions.end(), [](const auto& a, const auto& b) {
        return a.front()->timeFound < b.front()->timeFound;
    });
    for (const auto& children : expansions) {
        ConvergenceCurve c;
        const MinimumRecord& first = *children.front();
        c.label = tr("level %1 (%2 dof)").arg(first.level + 1).arg(first.dof);
        c.colorIndex = first.level;
        c.start = c.end = explorationTime();
        for (const MinimumRecord* r : children) {
            const double t = std::max(r->timeFound, c.end);
            c.minima.emplace_back(t, static_cast<int>(c.minima.size()) + 1);
            if (c.cost.empty() || r->cost < c.cost.back().second)
                c.cost.emplace_back(t, r->cost);
            c.end = t;
        }
        curves_.push_back(c);
    }
    update();
}

void ConvergenceChart::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    // The dock's title names the chart; its room goes to the curves.
    paintConvergence(p, QRectF(rect()), QString(), curves_);
}

}  // namespace mex
