// H.264 in fragmented MP4 via libavformat/libavcodec/libswscale (see video_encoder.hpp).
#include "capture/video_encoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <stdexcept>

#include "capture/av_error.hpp"
#include "core/error.hpp"

namespace bs::capture {

struct VideoEncoder::Impl {
  AVFormatContext* fmt = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* pkt = nullptr;
  SwsContext* sws = nullptr;
  int w = 0, h = 0;
  // A write failed (a full disk): nothing more is written; the fragments so far stay playable
  // (players decode a cut last fragment up to the cut).
  bool broken = false;

  ~Impl() {
    sws_freeContext(sws);
    av_packet_free(&pkt);
    av_frame_free(&frame);
    avcodec_free_context(&enc);
    if (fmt) {
      if (fmt->pb) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
    }
  }

  void drain(const std::string& path) {
    for (;;) {
      int r = avcodec_receive_packet(enc, pkt);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      if (r < 0) throw std::runtime_error(path + ": encoder error: " + av_error(r));
      av_packet_rescale_ts(pkt, enc->time_base, stream->time_base);
      pkt->stream_index = stream->index;
      r = av_interleaved_write_frame(fmt, pkt);
      if (r < 0) {
        broken = true;
        throw InputError(path + ": write failed (" + av_error(r) + ")");
      }
      if (fmt->pb->error < 0) {
        broken = true;
        throw InputError(path + ": write failed (" + av_error(fmt->pb->error) + ")");
      }
    }
  }
};

VideoEncoder::VideoEncoder(const std::string& path, const VideoSettings& s)
    : impl_(std::make_unique<Impl>()), path_(path) {
  if (s.width % 2 || s.height % 2)
    throw InputError(path + ": H.264 video (yuv420p) needs an even width and height, got " +
                     std::to_string(s.width) + " x " + std::to_string(s.height) +
                     " (set render.width/render.height or --width/--height to even values)");
  av_log_set_level(AV_LOG_ERROR);  // libx264 prints its settings and statistics at INFO level
  auto& d = *impl_;
  d.w = s.width;
  d.h = s.height;
  int r = avformat_alloc_output_context2(&d.fmt, nullptr, "mp4", path.c_str());
  if (r < 0 || !d.fmt) throw InputError(path + ": cannot create an MP4 muxer: " + av_error(r));
  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (!codec) codec = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!codec) throw InputError(path + ": no H.264 encoder in this FFmpeg build (libx264 missing)");
  d.stream = avformat_new_stream(d.fmt, nullptr);
  d.enc = avcodec_alloc_context3(codec);
  const AVRational rate = av_d2q(s.fps, 1000000);
  d.enc->width = s.width;
  d.enc->height = s.height;
  d.enc->time_base = av_inv_q(rate);
  d.enc->framerate = rate;
  d.enc->pix_fmt = AV_PIX_FMT_YUV420P;
  d.enc->gop_size = std::max(1, static_cast<int>(std::lround(s.fps)));
  d.enc->thread_count = s.threads;
  d.enc->color_range = AVCOL_RANGE_MPEG;
  d.enc->colorspace = AVCOL_SPC_BT709;
  d.enc->color_primaries = AVCOL_PRI_BT709;
  d.enc->color_trc = AVCOL_TRC_BT709;
  if (d.fmt->oformat->flags & AVFMT_GLOBALHEADER) d.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* opts = nullptr;
  av_dict_set(&opts, "preset", s.preset.c_str(), 0);
  av_dict_set(&opts, "crf", std::to_string(s.crf).c_str(), 0);
  r = avcodec_open2(d.enc, codec, &opts);
  av_dict_free(&opts);
  if (r < 0)
    throw InputError(path + ": cannot open the H.264 encoder (preset '" + s.preset + "', crf " +
                     std::to_string(s.crf) + "): " + av_error(r));
  avcodec_parameters_from_context(d.stream->codecpar, d.enc);
  d.stream->time_base = d.enc->time_base;
  d.stream->avg_frame_rate = rate;
  r = avio_open(&d.fmt->pb, path.c_str(), AVIO_FLAG_WRITE);
  if (r < 0) throw InputError(path + ": cannot write (" + av_error(r) + ")");
  AVDictionary* mux = nullptr;
  av_dict_set(&mux, "movflags", "frag_keyframe+empty_moov+default_base_moof", 0);
  d.fmt->flags |= AVFMT_FLAG_FLUSH_PACKETS;  // each finished fragment reaches the file at once
  r = avformat_write_header(d.fmt, &mux);
  av_dict_free(&mux);
  if (r < 0) throw InputError(path + ": cannot write the MP4 header (" + av_error(r) + ")");
  avio_flush(d.fmt->pb);
  if (d.fmt->pb->error < 0)
    throw InputError(path + ": write failed (" + av_error(d.fmt->pb->error) + ")");
  d.frame = av_frame_alloc();
  d.frame->format = AV_PIX_FMT_YUV420P;
  d.frame->width = s.width;
  d.frame->height = s.height;
  d.frame->color_range = AVCOL_RANGE_MPEG;
  d.frame->colorspace = AVCOL_SPC_BT709;
  if (av_frame_get_buffer(d.frame, 0) < 0) throw std::runtime_error("out of memory (video frame)");
  d.pkt = av_packet_alloc();
  d.sws = sws_getContext(s.width, s.height, AV_PIX_FMT_RGBA, s.width, s.height, AV_PIX_FMT_YUV420P,
                         SWS_BICUBIC | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
  if (!d.sws) throw std::runtime_error("swscale: cannot convert RGBA to yuv420p");
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(d.sws, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
}

VideoEncoder::~VideoEncoder() {
  if (!finished_) {
    try {
      finish();
    } catch (...) {
    }
  }
}

void VideoEncoder::add(const render::Image& img) {
  auto& d = *impl_;
  if (finished_) throw std::logic_error("VideoEncoder::add after finish");
  if (img.width != d.w || img.height != d.h)
    throw std::runtime_error(path_ + ": frame size differs from the video size");
  if (av_frame_make_writable(d.frame) < 0) throw std::runtime_error("video frame not writable");
  const uint8_t* src[1] = {img.rgba.data()};
  const int stride[1] = {4 * img.width};
  sws_scale(d.sws, src, stride, 0, img.height, d.frame->data, d.frame->linesize);
  d.frame->pts = frames_;
  int r = avcodec_send_frame(d.enc, d.frame);
  if (r < 0) throw std::runtime_error(path_ + ": encoder rejected a frame: " + av_error(r));
  d.drain(path_);
  ++frames_;
}

void VideoEncoder::finish() {
  if (finished_) return;
  finished_ = true;
  auto& d = *impl_;
  // After a failed write (a full disk) nothing more is written: a fragmented MP4 needs no
  // trailer to play.
  auto stop_writing = [&] {
    d.broken = true;
    avio_closep(&d.fmt->pb);
  };
  if (d.broken) return stop_writing();
  int r = avcodec_send_frame(d.enc, nullptr);  // flush
  if (r < 0 && r != AVERROR_EOF) throw std::runtime_error(path_ + ": flush: " + av_error(r));
  try {
    d.drain(path_);
  } catch (const InputError&) {
    stop_writing();
    throw;
  }
  r = av_write_trailer(d.fmt);
  if (r >= 0) {
    avio_flush(d.fmt->pb);
    r = d.fmt->pb->error;
  }
  if (r < 0) {
    stop_writing();
    throw InputError(path_ + ": write failed (" + av_error(r) + ")");
  }
  r = avio_closep(&d.fmt->pb);
  if (r < 0) throw InputError(path_ + ": write failed (" + av_error(r) + ")");
}

}  // namespace bs::capture
