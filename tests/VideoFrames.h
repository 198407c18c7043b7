#pragma once
// Reads a video file back through FFmpeg's libraries, so that tests can
// check what the recorder wrote: its codec, size and every frame's pixels.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libswscale/swscale.h>
}

#include <QImage>
#include <QString>
#include <cstring>
#include <vector>

namespace mex::test {

/// What a video file holds.
struct VideoFrames {
    QString codec;               ///< Decoder name ("h264", "gif", ...).
    std::vector<QImage> frames;  ///< Every frame, decoded to RGB888.
    double fps = 0.0;            ///< The stream's frame rate.
    int packets = 0;             ///< Packets of the video stream in the file.
    QString error;               ///< Why it could not be read; empty if it was.
};

/// Decodes every frame of \p path.
inline VideoFrames readVideo(const QString& path) {
    VideoFrames out;
    AVFormatContext* format = nullptr;
    const QByteArray file = path.toLocal8Bit();
    if (avformat_open_input(&format, file.constData(), nullptr, nullptr) < 0) {
        out.error = "cannot open " + path;
        return out;
    }
    AVCodecContext* codec = nullptr;
    AVFrame* frame = av_frame_alloc();
    AVPacket* packet = av_packet_alloc();
    SwsContext* scaler = nullptr;
    const AVCodec* decoder = nullptr;
    const int stream = avformat_find_stream_info(format, nullptr) < 0
                           ? -1
                           : av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
    if (stream < 0 || !decoder) {
        out.error = "no video stream in " + path;
    } else {
        codec = avcodec_alloc_context3(decoder);
        avcodec_parameters_to_context(codec, format->streams[stream]->codecpar);
        if (avcodec_open2(codec, decoder, nullptr) < 0)
            out.error = "cannot decode " + path;
        out.codec = decoder->name;
        out.fps = av_q2d(format->streams[stream]->avg_frame_rate);
    }
    auto drain = [&] {
        while (avcodec_receive_frame(codec, frame) >= 0) {
            scaler = sws_getCachedContext(scaler, frame->width, frame->height,
                                          static_cast<AVPixelFormat>(frame->format), frame->width,
                                          frame->height, AV_PIX_FMT_RGB24, SWS_POINT, nullptr,
                                          nullptr, nullptr);
            // libswscale writes whole blocks past a row's end: into a padded
            // buffer first, then row by row into the image.
            uint8_t* dst[4] = {nullptr, nullptr, nullptr, nullptr};
            int dstStride[4] = {0, 0, 0, 0};
            if (av_image_alloc(dst, dstStride, frame->width, frame->height + 1, AV_PIX_FMT_RGB24,
                               64) < 0)
                break;
            sws_scale(scaler, frame->data, frame->linesize, 0, frame->height, dst, dstStride);
            QImage image(frame->width, frame->height, QImage::Format_RGB888);
            for (int y = 0; y < frame->height; ++y)
                memcpy(image.scanLine(y), dst[0] + y * dstStride[0], 3 * frame->width);
            av_freep(&dst[0]);
            out.frames.push_back(image);
        }
    };
    if (out.error.isEmpty()) {
        while (av_read_frame(format, packet) >= 0) {
            if (packet->stream_index == stream) {
                ++out.packets;
                // A full decoder takes the packet once its frames are out.
                while (avcodec_send_packet(codec, packet) == AVERROR(EAGAIN))
                    drain();
                drain();
            }
            av_packet_unref(packet);
        }
        avcodec_send_packet(codec, nullptr);
        drain();
    }
    sws_freeContext(scaler);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
    return out;
}

}  // namespace mex::test
