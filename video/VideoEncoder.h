#pragma once
/// \file VideoEncoder.h
/// Writes frames to a video file through the FFmpeg libraries Debian ships
/// (libavformat, libavcodec, libswscale): MP4 (H.264, or MPEG-4 part 2
/// where no H.264 encoder is built in) or animated GIF, chosen by the file's
/// extension. No Qt: frames come as rows of RGBA bytes, so the encoder
/// serves any front end that can read its pixels back.

#include <cstdint>
#include <memory>
#include <string>

namespace mex {

/// One video file being written. Open it, add frames of the size it was
/// opened with, finish it; a file not finished is removed when the encoder
/// goes, so a failed recording leaves no half-written video behind.
class VideoEncoder {
  public:
    VideoEncoder();
    ~VideoEncoder();
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    /// Whether \p path ends in an extension the encoder writes (.mp4, .gif).
    static bool supports(const std::string& path);

    /// Opens \p path for frames of \p width x \p height pixels at \p fps
    /// frames per second. MP4 needs even sizes: an odd width or height loses
    /// its last column or row. False with \p error set (naming the file) if
    /// the extension, the size or the file is not usable.
    bool open(const std::string& path, int width, int height, int fps, std::string* error);

    /// Adds one frame: \p height rows of \p width RGBA pixels, \p stride
    /// bytes apart, top row first (QImage::Format_RGBA8888's layout).
    bool addFrame(const std::uint8_t* rgba, int stride, std::string* error);

    /// Flushes the encoder and closes the file.
    bool finish(std::string* error);

    /// Frames added so far.
    int frames() const;
    /// Name of the codec in use ("libx264", "mpeg4", "gif"); empty if not open.
    std::string codecName() const;

  private:
    struct State;
    std::unique_ptr<State> s_;
};

}  // namespace mex
