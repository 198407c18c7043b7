#pragma once
/// \file HeadlessRender.h
/// The headless modes: `--screenshot` renders a scene once and writes a PNG;
/// `--video` plays a minimum and writes an MP4 or animated GIF.

#include <QSize>
#include <QString>

namespace mex {

/// Loads \p scenePath, shows it in a SceneView of \p size pixels, waits until
/// the view has drawn a frame, and writes the frame to \p outPath as PNG.
/// With \p expandPath ("I/J/...") the scene's first bundle is explored
/// first, synchronously: expand the root and take its child I, expand that
/// and take its child J, and so on; the last node taken is drawn as the
/// selected minimum (ribbon, siblings, robots half way along it). With
/// \p compare ("K,L,...") its siblings K, L, ... (children of the same
/// parent) are drawn compared with it, as Ctrl-click does in the tree.
/// Messages go to standard error. Returns the process exit status: 0 on
/// success, 1 if the scene cannot be loaded or drawn or the file written.
/// Needs a QApplication.
int renderScreenshot(const QString& scenePath, const QString& outPath, const QSize& size,
                     const QString& expandPath = QString(), const QString& compare = QString());

/// As renderScreenshot, but plays the minimum that \p expandPath reaches
/// from start to goal and writes it to \p outPath (.mp4 or .gif) at \p fps
/// frames per second, as long as its playback at 1x, the minima of
/// \p compare moving with it. Exit status 2 if \p expandPath reaches no
/// minimum (the root has no path to play).
int renderVideo(const QString& scenePath, const QString& outPath, const QSize& size,
                const QString& expandPath, int fps, const QString& compare = QString());

/// Parses "WxH" (e.g. "1280x800"); an invalid size if malformed or outside
/// 16..16384 pixels per side.
QSize parseSize(const QString& text);

}  // namespace mex
