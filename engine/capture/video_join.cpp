// MP4 parts joined by remuxing (see video_join.hpp).
#include "capture/video_join.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <system_error>

#include "capture/av_error.hpp"
#include "core/error.hpp"

namespace bs::capture {

namespace {

struct InputDeleter {
  void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
};
using Input = std::unique_ptr<AVFormatContext, InputDeleter>;

struct PacketDeleter {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};

// One part opened and checked: its video stream.
struct Part {
  Input fmt;
  int stream = -1;
};

Part open_part(const std::string& path) {
  AVFormatContext* f = nullptr;
  int r = avformat_open_input(&f, path.c_str(), nullptr, nullptr);
  if (r < 0) throw InputError(path + ": cannot open as a video (" + av_error(r) + ")");
  Part p{Input(f), -1};
  r = avformat_find_stream_info(f, nullptr);
  if (r < 0) throw InputError(path + ": cannot read the streams (" + av_error(r) + ")");
  int videos = 0;
  for (unsigned i = 0; i < f->nb_streams; ++i)
    if (f->streams[i]->codecpar->codec_type == AVMEDIA_TYPE_VIDEO) {
      p.stream = static_cast<int>(i);
      ++videos;
    }
  if (videos != 1 || f->nb_streams != 1)
    throw InputError(path + ": a part must hold exactly one video stream (it has " +
                     std::to_string(f->nb_streams) + " streams, " + std::to_string(videos) +
                     " video)");
  if (f->streams[p.stream]->codecpar->codec_id != AV_CODEC_ID_H264)
    throw InputError(path + ": not an H.264 video (a part of `buoyscope render`?)");
  return p;
}

// The codec header, size and rate of `b` must equal those of the first part `a`.
void check_same(const Part& a, const std::string& pa, const Part& b, const std::string& pb) {
  const AVStream* sa = a.fmt->streams[a.stream];
  const AVStream* sb = b.fmt->streams[b.stream];
  const AVCodecParameters* ca = sa->codecpar;
  const AVCodecParameters* cb = sb->codecpar;
  auto refuse = [&](const std::string& what) {
    throw InputError(pb + ": " + what + " differs from the first part " + pa +
                     " (join only parts of one render with the same settings)");
  };
  if (ca->width != cb->width || ca->height != cb->height)
    refuse("the size (" + std::to_string(cb->width) + " x " + std::to_string(cb->height) + " vs " +
           std::to_string(ca->width) + " x " + std::to_string(ca->height) + ")");
  if (ca->format != cb->format) refuse("the pixel format");
  if (av_cmp_q(sa->avg_frame_rate, sb->avg_frame_rate) != 0) refuse("the frame rate");
  if (ca->extradata_size != cb->extradata_size ||
      (ca->extradata_size > 0 &&
       std::memcmp(ca->extradata, cb->extradata, static_cast<size_t>(ca->extradata_size)) != 0))
    refuse("the H.264 header (encoder settings)");
}

}  // namespace

JoinResult join_videos(const std::vector<std::string>& parts, const std::string& out) {
  if (parts.empty()) throw InputError("join: no parts given");
  for (const auto& p : parts) {
    std::error_code ec;
    if (std::filesystem::equivalent(p, out, ec))
      throw InputError(out + ": the output is also one of the parts");
  }
  av_log_set_level(AV_LOG_ERROR);
  std::vector<Part> in;
  for (const auto& p : parts) {
    in.push_back(open_part(p));
    if (in.size() > 1) check_same(in.front(), parts.front(), in.back(), p);
  }
  const std::string tmp = out + ".tmp";
  AVFormatContext* o = nullptr;
  int r = avformat_alloc_output_context2(&o, nullptr, "mp4", tmp.c_str());
  if (r < 0 || !o) throw InputError(out + ": cannot create an MP4 muxer (" + av_error(r) + ")");
  struct OutCloser {
    AVFormatContext* o;
    std::string tmp;
    bool done = false;
    ~OutCloser() {
      if (o->pb) avio_closep(&o->pb);
      avformat_free_context(o);
      if (!done) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
      }
    }
  } closer{o, tmp};
  const AVStream* first = in.front().fmt->streams[in.front().stream];
  AVStream* os = avformat_new_stream(o, nullptr);
  if (!os || avcodec_parameters_copy(os->codecpar, first->codecpar) < 0)
    throw std::runtime_error("join: cannot set up the output stream");
  os->codecpar->codec_tag = 0;
  os->time_base = first->time_base;
  os->avg_frame_rate = first->avg_frame_rate;
  r = avio_open(&o->pb, tmp.c_str(), AVIO_FLAG_WRITE);
  if (r < 0) throw InputError(tmp + ": cannot write (" + av_error(r) + ")");
  AVDictionary* mux = nullptr;
  av_dict_set(&mux, "movflags", "frag_keyframe+empty_moov+default_base_moof", 0);
  r = avformat_write_header(o, &mux);
  av_dict_free(&mux);
  if (r < 0) throw InputError(tmp + ": cannot write the MP4 header (" + av_error(r) + ")");

  std::unique_ptr<AVPacket, PacketDeleter> pkt(av_packet_alloc());
  JoinResult res;
  // Each part is shifted so that its earliest presentation time follows the latest end of the
  // parts before it (in the output time base); decode order within a part is kept, and since
  // every part starts with a keyframe and has the same reorder delay, decode times stay
  // increasing across the seams.
  int64_t next_start = 0, first_start = 0;
  for (size_t i = 0; i < in.size(); ++i) {
    AVFormatContext* f = in[i].fmt.get();
    const AVStream* s = f->streams[in[i].stream];
    // Pass 1: the part's earliest pts and latest end.
    int64_t lo = std::numeric_limits<int64_t>::max(), hi = std::numeric_limits<int64_t>::min();
    long n = 0;
    while ((r = av_read_frame(f, pkt.get())) >= 0) {
      if (pkt->stream_index == in[i].stream) {
        if (pkt->pts == AV_NOPTS_VALUE)
          throw InputError(parts[i] + ": a packet without a presentation time");
        const int64_t pts = av_rescale_q(pkt->pts, s->time_base, os->time_base);
        const int64_t dur = av_rescale_q(pkt->duration, s->time_base, os->time_base);
        lo = std::min(lo, pts);
        hi = std::max(hi, pts + dur);
        ++n;
      }
      av_packet_unref(pkt.get());
    }
    if (r != AVERROR_EOF) throw InputError(parts[i] + ": read error (" + av_error(r) + ")");
    if (n == 0) throw InputError(parts[i] + ": no video frames");
    if (i == 0) next_start = first_start = lo;
    const int64_t shift = next_start - lo;
    // Pass 2: copy (the part opened afresh: fragmented MP4 need not seek back).
    in[i] = open_part(parts[i]);
    f = in[i].fmt.get();
    s = f->streams[in[i].stream];
    long copied = 0;
    while ((r = av_read_frame(f, pkt.get())) >= 0) {
      if (pkt->stream_index == in[i].stream) {
        av_packet_rescale_ts(pkt.get(), s->time_base, os->time_base);
        pkt->pts += shift;
        if (pkt->dts != AV_NOPTS_VALUE) pkt->dts += shift;
        pkt->stream_index = os->index;
        pkt->pos = -1;
        r = av_interleaved_write_frame(o, pkt.get());
        if (r < 0) throw InputError(out + ": write failed (" + av_error(r) + ")");
        ++copied;
      }
      av_packet_unref(pkt.get());
    }
    if (r != AVERROR_EOF) throw InputError(parts[i] + ": read error (" + av_error(r) + ")");
    if (copied != n)
      throw InputError(parts[i] + ": read " + std::to_string(copied) + " frames on the second " +
                       "pass, " + std::to_string(n) + " on the first");
    res.packets += n;
    next_start = hi + shift;
  }
  r = av_write_trailer(o);
  if (r >= 0) {
    avio_flush(o->pb);
    r = o->pb->error;
  }
  if (r >= 0) r = avio_closep(&o->pb);
  if (r < 0) throw InputError(out + ": write failed (" + av_error(r) + ")");
  std::error_code ec;
  std::filesystem::rename(tmp, out, ec);
  if (ec) throw InputError(out + ": cannot move " + tmp + " into place (" + ec.message() + ")");
  closer.done = true;
  res.seconds = static_cast<double>(next_start - first_start) * av_q2d(os->time_base);
  return res;
}

}  // namespace bs::capture
