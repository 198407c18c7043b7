#include "VideoEncoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace mex {

namespace {

std::string lowerExtension(const std::string& path) {
    const size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || path.find_first_of("/\\", dot) != std::string::npos)
        return {};
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

std::string avError(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {0};
    av_strerror(code, text, sizeof text);
    return text;
}

}  // namespace

struct VideoEncoder::State {
    std::string path;
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVStream* stream = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* scaler = nullptr;
    /// The caller's pixels, copied into rows that libswscale may read past
    /// (its vector code reads whole blocks beyond a row's end).
    std::uint8_t* rgba[4] = {nullptr, nullptr, nullptr, nullptr};
    int rgbaStride[4] = {0, 0, 0, 0};
    int width = 0, height = 0, frames = 0;
    bool headerWritten = false, finished = false;

    ~State() {
        const bool written = format && format->pb;
        sws_freeContext(scaler);
        av_freep(&rgba[0]);
        av_packet_free(&packet);
        av_frame_free(&frame);
        avcodec_free_context(&codec);
        if (written)
            avio_closep(&format->pb);
        avformat_free_context(format);
        if (written && !finished)
            std::remove(path.c_str());
    }

    /// Sends \p f (null: flush) and writes every packet the encoder gives back.
    bool encode(const AVFrame* f, std::string* error) {
        int rc = avcodec_send_frame(codec, f);
        if (rc < 0) {
            *error = path + ": error: encoding a frame failed: " + avError(rc);
            return false;
        }
        while ((rc = avcodec_receive_packet(codec, packet)) >= 0) {
            // One frame time each: MP4's edit list ends at the last sample's
            // end, and a last sample of no duration would be cut off.
            if (packet->duration <= 0)
                packet->duration = 1;
            av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
            packet->stream_index = stream->index;
            rc = av_interleaved_write_frame(format, packet);
            if (rc < 0) {
                *error = path + ": error: writing the video failed: " + avError(rc);
                return false;
            }
        }
        if (rc != AVERROR(EAGAIN) && rc != AVERROR_EOF) {
            *error = path + ": error: encoding failed: " + avError(rc);
            return false;
        }
        return true;
    }
};

VideoEncoder::VideoEncoder() = default;
VideoEncoder::~VideoEncoder() = default;

bool VideoEncoder::supports(const std::string& path) {
    const std::string ext = lowerExtension(path);
    return ext == "mp4" || ext == "gif";
}

bool VideoEncoder::open(const std::string& path, int width, int height, int fps,
                        std::string* error) {
    av_log_set_level(AV_LOG_ERROR);  // x264 reports its settings at info level
    s_ = std::make_unique<State>();
    s_->path = path;
    const std::string ext = lowerExtension(path);
    if (!supports(path)) {
        *error = path + ": error: cannot write '." + ext +
                 "' videos; the file name must end in .mp4 or .gif";
        return false;
    }
    const bool gif = ext == "gif";
    if (!gif) {  // 4:2:0 chroma halves both sides
        width &= ~1;
        height &= ~1;
    }
    if (width < 2 || height < 2 || fps < 1 || fps > 120) {
        *error = path + ": error: a video needs at least 2x2 pixels and 1 to 120 frames per second";
        return false;
    }
    s_->width = width;
    s_->height = height;
    int rc =
        avformat_alloc_output_context2(&s_->format, nullptr, gif ? "gif" : "mp4", path.c_str());
    if (rc < 0 || !s_->format) {
        *error = path + ": error: FFmpeg has no " + ext + " writer: " + avError(rc);
        return false;
    }
    const AVCodec* codec =
        gif ? avcodec_find_encoder(AV_CODEC_ID_GIF) : avcodec_find_encoder_by_name("libx264");
    if (!codec && !gif)
        codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
    if (!codec) {
        *error = path + ": error: FFmpeg's libavcodec has no " + (gif ? "GIF" : "MP4") + " encoder";
        return false;
    }
    s_->stream = avformat_new_stream(s_->format, nullptr);
    s_->codec = avcodec_alloc_context3(codec);
    s_->frame = av_frame_alloc();
    s_->packet = av_packet_alloc();
    if (!s_->stream || !s_->codec || !s_->frame || !s_->packet) {
        *error = path + ": error: out of memory";
        return false;
    }
    AVCodecContext* c = s_->codec;
    c->width = width;
    c->height = height;
    c->time_base = AVRational{1, fps};
    c->framerate = AVRational{fps, 1};
    c->pix_fmt = gif ? AV_PIX_FMT_RGB8 : AV_PIX_FMT_YUV420P;
    if (!gif) {
        c->gop_size = fps;
        c->max_b_frames =
            0;  // every frame decodes on its own timestamp, none dropped by edit lists
        if (std::string(codec->name) == "libx264") {
            // Fast and nearly lossless for flat-shaded scenes; yuv420p plays everywhere.
            av_opt_set(c->priv_data, "preset", "veryfast", 0);
            av_opt_set(c->priv_data, "crf", "18", 0);
        } else {
            c->bit_rate = static_cast<int64_t>(width) * height * fps / 4;
        }
    }
    if (s_->format->oformat->flags & AVFMT_GLOBALHEADER)
        c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    rc = avcodec_open2(c, codec, nullptr);
    if (rc < 0) {
        *error = path + ": error: cannot start the " + codec->name + " encoder: " + avError(rc);
        return false;
    }
    avcodec_parameters_from_context(s_->stream->codecpar, c);
    s_->stream->time_base = c->time_base;
    s_->frame->format = c->pix_fmt;
    s_->frame->width = width;
    s_->frame->height = height;
    if (av_frame_get_buffer(s_->frame, 0) < 0) {
        *error = path + ": error: out of memory";
        return false;
    }
    // A fixed (Bayer) dither for GIF's 256 colours: a pixel that does not
    // change keeps its colour, so the GIF writer stores only what moved.
    s_->scaler = sws_alloc_context();
    if (s_->scaler) {
        av_opt_set_int(s_->scaler, "srcw", width, 0);
        av_opt_set_int(s_->scaler, "srch", height, 0);
        av_opt_set_int(s_->scaler, "src_format", AV_PIX_FMT_RGBA, 0);
        av_opt_set_int(s_->scaler, "dstw", width, 0);
        av_opt_set_int(s_->scaler, "dsth", height, 0);
        av_opt_set_int(s_->scaler, "dst_format", c->pix_fmt, 0);
        av_opt_set_int(s_->scaler, "sws_flags", SWS_POINT, 0);
        av_opt_set(s_->scaler, "sws_dither", "bayer", 0);
        if (sws_init_context(s_->scaler, nullptr, nullptr) < 0) {
            sws_freeContext(s_->scaler);
            s_->scaler = nullptr;
        }
    }
    if (!s_->scaler) {
        *error = path + ": error: FFmpeg's libswscale cannot convert RGBA frames";
        return false;
    }
    if (av_image_alloc(s_->rgba, s_->rgbaStride, width, height + 1, AV_PIX_FMT_RGBA, 64) < 0) {
        *error = path + ": error: out of memory";
        return false;
    }
    rc = avio_open(&s_->format->pb, path.c_str(), AVIO_FLAG_WRITE);
    if (rc < 0) {
        *error = path + ": error: cannot write the file: " + avError(rc);
        return false;
    }
    rc = avformat_write_header(s_->format, nullptr);
    if (rc < 0) {
        *error = path + ": error: cannot write the video header: " + avError(rc);
        return false;
    }
    s_->headerWritten = true;
    return true;
}

bool VideoEncoder::addFrame(const std::uint8_t* rgba, int stride, std::string* error) {
    if (!s_ || !s_->headerWritten || s_->finished) {
        *error = "video: error: no video is open";
        return false;
    }
    if (av_frame_make_writable(s_->frame) < 0) {
        *error = s_->path + ": error: out of memory";
        return false;
    }
    av_image_copy_plane(s_->rgba[0], s_->rgbaStride[0], rgba, stride, 4 * s_->width, s_->height);
    sws_scale(s_->scaler, s_->rgba, s_->rgbaStride, 0, s_->height, s_->frame->data,
              s_->frame->linesize);
    s_->frame->pts = s_->frames;
    if (!s_->encode(s_->frame, error))
        return false;
    ++s_->frames;
    return true;
}

bool VideoEncoder::finish(std::string* error) {
    if (!s_ || !s_->headerWritten || s_->finished) {
        *error = "video: error: no video is open";
        return false;
    }
    if (s_->frames == 0) {
        *error = s_->path + ": error: a video needs at least one frame";
        return false;
    }
    if (!s_->encode(nullptr, error))
        return false;
    const int rc = av_write_trailer(s_->format);
    if (rc < 0) {
        *error = s_->path + ": error: cannot finish the video: " + avError(rc);
        return false;
    }
    if (avio_closep(&s_->format->pb) < 0) {
        *error = s_->path + ": error: cannot close the file";
        return false;
    }
    s_->finished = true;
    return true;
}

int VideoEncoder::frames() const {
    return s_ ? s_->frames : 0;
}

std::string VideoEncoder::codecName() const {
    return s_ && s_->codec && s_->codec->codec ? s_->codec->codec->name : "";
}

}  // namespace mex
