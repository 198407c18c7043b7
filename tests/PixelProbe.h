#pragma once
// Pixel classification for the rendering tests. The rendered colours depend
// on lighting and blending, so they are matched by hue, not by value.

#include <QColor>
#include <QImage>
#include <QPointF>
#include <cstdlib>
#include <functional>

namespace mex::test {

using ColorClass = std::function<bool(QRgb)>;

/// A ghost of disk1 (orange, translucent over the light floor): red well
/// above blue, green in between. Ghosts take their robot's colour.
inline bool isOrangeTint(QRgb c) {
    return qRed(c) > qBlue(c) + 45 && qGreen(c) < qRed(c) - 15 && qGreen(c) > qBlue(c);
}
/// A ghost of disk2 (blue 0.2, 0.5, 0.95, translucent): blue well above red.
inline bool isBlueTint(QRgb c) {
    return qBlue(c) > qRed(c) + 45 && qBlue(c) > qGreen(c) + 10;
}
/// disk1's orange (0.95, 0.55, 0.1), lit: red high, green in between, blue low.
inline bool isOrange(QRgb c) {
    return qRed(c) > 120 && qGreen(c) > qRed(c) * 0.35 && qGreen(c) < qRed(c) * 0.8 &&
           qBlue(c) < qGreen(c) * 0.6;
}
/// The default ribbon purple (0.55, 0.1, 0.75), unlit.
inline bool isPurple(QRgb c) {
    return qBlue(c) > qGreen(c) + 60 && qRed(c) > qGreen(c) + 40;
}

/// Within \p tolerance (sum of channel differences) of \p c: for flat 2D
/// drawings, whose antialiased edges blend into the background.
inline ColorClass closeTo(const QColor& c, int tolerance = 40) {
    return [c, tolerance](QRgb p) {
        return std::abs(qRed(p) - c.red()) + std::abs(qGreen(p) - c.green()) +
                   std::abs(qBlue(p) - c.blue()) <
               tolerance;
    };
}

/// Number of pixels of class \p cls within \p radius pixels of \p centre.
inline int countNear(const QImage& image, QPointF centre, int radius, const ColorClass& cls) {
    int n = 0;
    const int cx = static_cast<int>(centre.x()), cy = static_cast<int>(centre.y());
    for (int y = cy - radius; y <= cy + radius; ++y)
        for (int x = cx - radius; x <= cx + radius; ++x)
            if (image.valid(x, y) && (x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius &&
                cls(image.pixel(x, y)))
                ++n;
    return n;
}

/// Number of pixels of class \p cls in the whole image.
inline int countAll(const QImage& image, const ColorClass& cls) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (cls(image.pixel(x, y)))
                ++n;
    return n;
}

}  // namespace mex::test
