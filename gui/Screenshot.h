#pragma once
/// \file Screenshot.h
/// The headless `--screenshot` mode: render a scene once and write a PNG.

#include <QSize>
#include <QString>

namespace mex {

/// Loads \p scenePath, shows it in a SceneView of \p size pixels, waits until
/// the view has drawn a frame, and writes the frame to \p outPath as PNG.
/// With \p expandPath ("I/J/...") the scene's first bundle is explored
/// first, synchronously: expand the root and take its child I, expand that
/// and take its child J, and so on; the last node taken is drawn as the
/// selected minimum (ribbon, siblings, robots half way along it).
/// Messages go to standard error. Returns the process exit status: 0 on
/// success, 1 if the scene cannot be loaded or drawn or the file written.
/// Needs a QApplication.
int renderScreenshot(const QString& scenePath, const QString& outPath, const QSize& size,
                     const QString& expandPath = QString());

/// Parses "WxH" (e.g. "1280x800"); an invalid size if malformed or outside
/// 16..16384 pixels per side.
QSize parseSize(const QString& text);

}  // namespace mex
