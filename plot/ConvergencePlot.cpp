#include "ConvergencePlot.h"

#include <QFontMetricsF>
#include <QImage>
#include <QPainterPath>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace mex {

namespace {

constexpr double kPad = 10.0;
constexpr double kLeft = 48.0;  ///< Least room for the y tick labels.

/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about \p ticks
/// intervals over \p range.
double niceStep(double range, int ticks) {
    if (!(range > 0))
        return 1.0;
    const double raw = range / ticks;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / mag;
    return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

QString tickText(double v, double step) {
    const int decimals = step >= 1 ? 0 : std::min(6, int(std::ceil(-std::log10(step))));
    return QString::number(v, 'f', decimals);
}

/// Maps data coordinates into a panel's plot area.
struct Axes {
    QRectF area;
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    QPointF map(double x, double y) const {
        return {area.left() + (x - x0) / (x1 - x0) * area.width(),
                area.bottom() - (y - y0) / (y1 - y0) * area.height()};
    }
};

/// The tick step for [\p lo, \p hi] drawn over \p pixels: as fine as about
/// \p most intervals, coarser until ticks are \p gap pixels apart (a label
/// and its spacing); \p integral keeps it on whole numbers (minima counts).
double fittingStep(double lo, double hi, double pixels, double gap, int most, bool integral) {
    const double range = hi - lo;
    for (int ticks = most; ticks >= 1; --ticks) {
        double step = niceStep(range, ticks);
        if (integral)
            step = std::max(1.0, std::round(step));
        if (range <= 0 || step / range * pixels >= gap)
            return step;
    }
    // Not even two ticks fit: one past the range leaves the lower one alone.
    return integral ? std::max(1.0, std::ceil(range)) : 2.0 * std::max(range, 1e-12);
}

/// The y tick values of [\p lo, \p hi] at \p step.
std::vector<double> ticksOf(double lo, double hi, double step) {
    std::vector<double> t;
    for (double y = std::ceil(lo / step) * step; y <= hi + 1e-9 * step; y += step)
        t.push_back(y);
    return t;
}

/// Frame, horizontal grid and y labels (\p ticks at \p step) of one panel.
void drawPanel(QPainter& p, const Axes& a, const QString& yTitle, const std::vector<double>& ticks,
               double step, std::vector<QRectF>* boxes) {
    const QFontMetricsF fm(p.font());
    for (double y : ticks) {
        const QPointF l = a.map(a.x0, y);
        p.setPen(QPen(QColor(225, 225, 225), 1));
        p.drawLine(l, QPointF(a.area.right(), l.y()));
        p.setPen(QColor(90, 90, 90));
        const QString t = tickText(y, step);
        const QPointF at(a.area.left() - 6 - fm.horizontalAdvance(t), l.y() + fm.ascent() / 2.5);
        p.drawText(at, t);
        if (boxes)
            boxes->push_back(QRectF(at.x(), at.y() - fm.ascent(), fm.horizontalAdvance(t),
                                    fm.ascent() + fm.descent()));
    }
    p.setPen(QPen(QColor(120, 120, 120), 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(a.area);
    // The panel's name inside its top-left corner: fits however flat the dock.
    p.setPen(QColor(60, 60, 60));
    p.drawText(QPointF(a.area.left() + 6, a.area.top() + 3 + fm.ascent()), yTitle);
}

/// A step curve through \p points (x ascending), held from \p start at
/// \p before (if given) and to \p end after the last point.
template <typename T>
QPainterPath stepPath(const Axes& a, const std::vector<std::pair<double, T>>& points, double start,
                      double end, const T* before) {
    QPainterPath path;
    if (points.empty() && !before)
        return path;
    double y = before ? double(*before) : double(points.front().second);
    path.moveTo(a.map(before ? start : points.front().first, y));
    for (const auto& [t, v] : points) {
        path.lineTo(a.map(t, y));
        y = double(v);
        path.lineTo(a.map(t, y));
    }
    path.lineTo(a.map(std::max(end, points.empty() ? start : points.back().first), y));
    return path;
}

}  // namespace

QColor convergenceColor(int index) {
    // Distinguishable in colour and in grey (Okabe-Ito, without yellow).
    static const QColor colors[] = {QColor(0, 114, 178),  QColor(213, 94, 0),
                                    QColor(0, 158, 115),  QColor(204, 121, 167),
                                    QColor(86, 180, 233), QColor(230, 159, 0)};
    const int n = int(sizeof(colors) / sizeof(colors[0]));
    return colors[((index % n) + n) % n];
}

void paintConvergence(QPainter& p, const QRectF& rect, const QString& title,
                      const std::vector<ConvergenceCurve>& curves,
                      std::vector<QRectF>* tickLabels) {
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    QFont font = p.font();
    font.setPixelSize(12);
    p.setFont(font);
    const QFontMetricsF fm(font);

    // Title, then the legend, wrapped to the width.
    double y = rect.top() + kPad;
    if (!title.isEmpty()) {
        QFont bold = font;
        bold.setBold(true);
        bold.setPixelSize(14);
        p.setFont(bold);
        p.setPen(QColor(30, 30, 30));
        p.drawText(QPointF(rect.left() + kPad, y + QFontMetricsF(bold).ascent()), title);
        y += QFontMetricsF(bold).height() + 4;
        p.setFont(font);
    }
    double x = rect.left() + kLeft;
    QStringList shown;  // one legend entry per label (a level expanded twice)
    for (const ConvergenceCurve& c : curves) {
        if (shown.contains(c.label))
            continue;
        shown << c.label;
        const double w = 26 + fm.horizontalAdvance(c.label) + 16;
        if (x + w > rect.right() - kPad && x > rect.left() + kLeft) {
            x = rect.left() + kLeft;
            y += fm.height() + 2;
        }
        QPen pen(convergenceColor(c.colorIndex), 2.5);
        if (c.baseline)
            pen.setStyle(Qt::DashLine);
        p.setPen(pen);
        const double mid = y + fm.height() / 2;
        p.drawLine(QPointF(x, mid), QPointF(x + 20, mid));
        p.setPen(QColor(40, 40, 40));
        p.drawText(QPointF(x + 26, y + fm.ascent()), c.label);
        x += w;
    }
    y += fm.height() + 8;

    // Data ranges.
    double tMax = 0, costLo = 0, costHi = 0;
    int nMax = 1;
    bool haveCost = false;
    for (const ConvergenceCurve& c : curves) {
        tMax = std::max(tMax, c.end);
        for (const auto& [t, n] : c.minima) {
            tMax = std::max(tMax, t);
            nMax = std::max(nMax, n);
        }
        if (c.baseline)
            continue;
        for (const auto& [t, v] : c.cost) {
            costLo = haveCost ? std::min(costLo, v) : v;
            costHi = haveCost ? std::max(costHi, v) : v;
            haveCost = true;
        }
    }
    if (!(tMax > 0))
        tMax = 1.0;
    if (!haveCost || costHi - costLo < 1e-9 * std::max(1.0, std::abs(costHi))) {
        const double m = haveCost ? costLo : 1.0;
        costLo = m * 0.9;
        costHi = m * 1.1;
    } else {
        const double pad = 0.08 * (costHi - costLo);
        costLo -= pad;
        costHi += 2.5 * pad;
    }

    const double bottom = rect.bottom() - kPad - 2 * fm.height() - 4;
    const double gap = fm.height();
    const double h = std::max(20.0, (bottom - y - gap) / 2);
    // A label's height and as much again between two: then they never touch.
    const double rowGap = 1.8 * fm.height();
    const double nTop = nMax * 1.25;
    const double nStep = fittingStep(0, nTop, h, rowGap, 4, true);
    const double cStep = fittingStep(costLo, costHi, h, rowGap, 4, false);
    const std::vector<double> nTicks = ticksOf(0, nTop, nStep);
    const std::vector<double> cTicks = ticksOf(costLo, costHi, cStep);
    // Wide enough for the widest y label (costs in the thousands).
    double widest = 0;
    for (double v : nTicks)
        widest = std::max(widest, fm.horizontalAdvance(tickText(v, nStep)));
    for (double v : cTicks)
        widest = std::max(widest, fm.horizontalAdvance(tickText(v, cStep)));
    const double left = rect.left() + std::max(kLeft, widest + 12);
    const double right = rect.right() - kPad - 4;
    // Time labels: as many as fit side by side, with room between them.
    const double width = std::max(1.0, right - left);
    double tStep = 1.0;
    for (int ticks = 6; ticks >= 1; --ticks) {
        tStep = niceStep(tMax, ticks);
        const double shownMax = std::ceil(tMax / tStep - 1e-9) * tStep;
        const double label = fm.horizontalAdvance(tickText(shownMax, tStep)) + 12;
        if (tStep / shownMax * width >= label)
            break;
    }
    tMax = std::ceil(tMax / tStep - 1e-9) * tStep;
    // Head room above the curves for the panel names.
    Axes top{QRectF(left, y, right - left, h), 0, tMax, 0, nTop};
    Axes low{QRectF(left, y + h + gap, right - left, h), 0, tMax, costLo, costHi};
    // A cost label at the panel's foot would sit on the first time label.
    std::vector<double> costTicks;
    for (double v : cTicks)
        if (low.map(0, v).y() < low.area.bottom() - 0.7 * fm.height())
            costTicks.push_back(v);
    drawPanel(p, top, QStringLiteral("minima found"), nTicks, nStep, tickLabels);
    drawPanel(p, low, QStringLiteral("best cost"), costTicks, cStep, tickLabels);

    // Shared time axis under the lower panel.
    p.setPen(QColor(90, 90, 90));
    for (double t = 0; t <= tMax + 1e-9 * tStep; t += tStep) {
        const QPointF b = low.map(t, costLo);
        p.drawLine(b, b + QPointF(0, 4));
        const QString s = tickText(t, tStep);
        const QPointF at(b.x() - fm.horizontalAdvance(s) / 2, b.y() + 4 + fm.ascent());
        p.drawText(at, s);
        if (tickLabels)
            tickLabels->push_back(QRectF(at.x(), at.y() - fm.ascent(), fm.horizontalAdvance(s),
                                         fm.ascent() + fm.descent()));
    }
    const QString xTitle = QStringLiteral("exploration time (s)");
    p.drawText(QPointF(low.area.center().x() - fm.horizontalAdvance(xTitle) / 2,
                       low.area.bottom() + 6 + fm.height() + fm.ascent()),
               xTitle);

    if (curves.empty()) {
        p.setPen(QColor(140, 140, 140));
        const QString hint = QStringLiteral("expand a minimum to see the explorer converge");
        p.drawText(top.area, Qt::AlignCenter, hint);
    }

    // Curves, clipped to their panels.
    const int zero = 0;
    for (const ConvergenceCurve& c : curves) {
        QPen pen(convergenceColor(c.colorIndex), 2.0);
        if (c.baseline)
            pen.setStyle(Qt::DashLine);
        p.setBrush(Qt::NoBrush);
        p.setClipRect(top.area.adjusted(-3, -3, 3, 3));
        p.setPen(pen);
        p.drawPath(stepPath(top, c.minima, c.start, c.end, &zero));
        p.setBrush(convergenceColor(c.colorIndex));
        for (const auto& [t, n] : c.minima)
            p.drawEllipse(top.map(t, n), 3.0, 3.0);
        if (c.baseline || c.cost.empty())
            continue;
        p.setClipRect(low.area.adjusted(-3, -3, 3, 3));
        p.setBrush(Qt::NoBrush);
        p.drawPath(stepPath<double>(low, c.cost, c.start, c.end, nullptr));
    }
    p.restore();
}

bool writeConvergencePng(const QString& path, const QString& title,
                         const std::vector<ConvergenceCurve>& curves, QSize size, QString* error) {
    QImage image(size, QImage::Format_RGB32);
    image.fill(Qt::white);
    {
        QPainter p(&image);
        paintConvergence(p, QRectF(QPointF(0, 0), QSizeF(size)), title, curves);
    }
    if (!image.save(path, "PNG")) {
        if (error)
            *error = path + QStringLiteral(": cannot write the PNG file");
        return false;
    }
    return true;
}

}  // namespace mex
