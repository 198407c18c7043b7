#include "ViewLegend.h"

#include <QEvent>
#include <QFontMetrics>
#include <QPainter>

#include <algorithm>

namespace mex {

namespace {
constexpr int kMargin = 8;   ///< From the view's edges.
constexpr int kPad = 6;      ///< Inside the box.
constexpr int kSample = 22;  ///< Width of one colour's sample.
constexpr int kGap = 6;      ///< Between the samples and the text.
}  // namespace

ViewLegend::ViewLegend(QWidget* view) : QWidget(view) {
    setObjectName(QStringLiteral("viewLegend"));
    setAttribute(Qt::WA_TransparentForMouseEvents);  // the view keeps its mouse
    view->installEventFilter(this);
    hide();
}

void ViewLegend::setEntries(const std::vector<Entry>& entries) {
    entries_ = entries;
    setWanted(wanted_);
    updateGeometry();
    place();
    update();
}

void ViewLegend::setWanted(bool on) {
    wanted_ = on;
    setVisible(on && !entries_.empty());
    if (isVisible())
        place();
}

QSize ViewLegend::sizeHint() const {
    const QFontMetrics fm(font());
    int width = 0;
    for (const Entry& e : entries_) {
        const int samples = std::max<int>(1, static_cast<int>(e.colors.size()));
        width = std::max(width, samples * kSample + kGap + fm.horizontalAdvance(e.text));
    }
    const int lines = static_cast<int>(entries_.size());
    return {width + 2 * kPad, lines * (fm.height() + 2) + 2 * kPad};
}

void ViewLegend::place() {
    if (!parentWidget())
        return;
    const QSize s = sizeHint();
    const QRect area = parentWidget()->rect();
    setGeometry(QRect(QPoint(area.right() - kMargin - s.width() + 1, area.top() + kMargin), s));
    raise();
}

bool ViewLegend::eventFilter(QObject* watched, QEvent* event) {
    if (watched == parentWidget() && event->type() == QEvent::Resize)
        place();
    return QWidget::eventFilter(watched, event);
}

void ViewLegend::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setPen(QColor(0, 0, 0, 60));
    p.setBrush(QColor(255, 255, 255, 215));
    p.drawRoundedRect(rect().adjusted(0, 0, -1, -1), 4, 4);
    const QFontMetrics fm(font());
    int y = kPad;
    for (const Entry& e : entries_) {
        const int mid = y + fm.height() / 2;
        int x = kPad;
        for (const QColor& c : e.colors) {
            const QRect box(x + 3, mid - 5, kSample - 6, 10);
            switch (e.style) {
                case Style::Line:
                case Style::Dashed: {
                    QPen pen(c, 3.0);
                    if (e.style == Style::Dashed)
                        pen.setStyle(Qt::DashLine);
                    p.setPen(pen);
                    p.drawLine(QPoint(x + 2, mid), QPoint(x + kSample - 4, mid));
                    break;
                }
                case Style::Solid: {
                    QColor fill = c;
                    fill.setAlpha(110);
                    p.setPen(c);
                    p.setBrush(fill);
                    p.drawRect(box);
                    break;
                }
                case Style::Hatched:
                    p.setPen(c);
                    p.setBrush(QBrush(c, Qt::BDiagPattern));
                    p.drawRect(box);
                    break;
                case Style::Swatch:
                    p.setPen(Qt::NoPen);
                    p.setBrush(c);
                    p.drawRect(box.adjusted(3, 0, -3, 0));
                    break;
            }
            x += kSample;
        }
        if (e.colors.empty())
            x += kSample;
        p.setPen(QColor(30, 30, 30));
        p.drawText(QPoint(x + kGap - 4, y + fm.ascent()), e.text);
        y += fm.height() + 2;
    }
}

}  // namespace mex
