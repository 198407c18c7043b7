#pragma once
/// \file VideoRecorder.h
/// Records the playback of a minimum, as the 3D view draws it, into an MP4
/// or animated GIF (video/VideoEncoder): the application's File > Record
/// Video and the headless `--video` mode.

#include <QString>

#include <functional>

namespace mex {

class PathInterpolator;
class SceneView;

/// How a recording is timed.
struct VideoSettings {
    int fps = 25;          ///< Frames per second (1 to 120).
    double seconds = 0.0;  ///< Length of the video; 0: the path's playback length at 1x.
    /// Told each frame's fraction of the path before the frame renders (so
    /// that compared minima move with it); may be empty.
    std::function<void(double)> atMoment;
};

/// Plays \p path from start to goal in \p view and writes one rendered frame
/// per 1/fps s of the recording to \p outPath (.mp4 or .gif), at the view's
/// size in physical pixels. Runs in the calling (GUI) thread: the frames come
/// from the view's GL context. \p progress, when given, is told the fraction
/// done after each frame and cancels the recording by returning false (no
/// file is left then). The view is left at the path's start. False with
/// \p error set if the file cannot be written or the view gives no frame.
bool recordPath(SceneView& view, const PathInterpolator& path, const QString& outPath,
                const VideoSettings& settings, QString* error,
                const std::function<bool(double)>& progress = {});

}  // namespace mex
