// Frame loop: source -> renderer -> PNG / MP4 (see render_job.hpp).
#include "capture/render_job.hpp"

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "capture/png_io.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace bs::capture {

namespace {
double now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

std::string frame_png_name(long k) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "frame_%06ld.png", k);
  return buf;
}

namespace {

// Finishes frames (the CPU post-process, compose_frame) and writes them (PNG, video) on a second
// thread, so that rendering the next frame overlaps with finishing and encoding this one. At most
// two frames wait; their buffers are recycled, so memory stays flat.
class FrameWriter {
 public:
  FrameWriter(const RenderJob& job, VideoEncoder* video) : job_(job), video_(video) {
    thread_ = std::thread([this] { loop(); });
  }
  ~FrameWriter() {
    try {
      finish();
    } catch (...) {
    }
  }
  render::RawFrame take_buffer() {
    std::lock_guard<std::mutex> lock(m_);
    if (free_.empty()) return {};
    render::RawFrame img = std::move(free_.back());
    free_.pop_back();
    return img;
  }
  void push(long k, render::RawFrame&& img) {
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait(lock, [&] { return queue_.size() < 2 || error_; });
    if (error_) std::rethrow_exception(error_);
    queue_.emplace_back(k, std::move(img));
    cv_.notify_all();
  }
  void finish() {
    {
      std::lock_guard<std::mutex> lock(m_);
      if (!thread_.joinable()) return;
      done_ = true;
      cv_.notify_all();
    }
    thread_.join();
    if (error_) std::rethrow_exception(error_);
  }
  long pngs = 0;
  double png_seconds = 0, video_seconds = 0, compose_seconds = 0;

 private:
  void loop() {
    for (;;) {
      std::pair<long, render::RawFrame> item;
      {
        std::unique_lock<std::mutex> lock(m_);
        cv_.wait(lock, [&] { return !queue_.empty() || done_; });
        if (queue_.empty()) return;
        item = std::move(queue_.front());
        queue_.pop_front();
        cv_.notify_all();
      }
      try {
        const long k = item.first;
        double a = now();
        render::compose_frame(item.second, image_);
        compose_seconds += now() - a;
        a = now();
        if (job_.png_every > 0 && k % job_.png_every == 0) {
          write_png(job_.out_dir + "/" + frame_png_name(k), image_);
          ++pngs;
          if (job_.written) {
            std::lock_guard<std::mutex> lock(m_);
            job_.written->push_back(frame_png_name(k));
          }
        }
        const double b = now();
        png_seconds += b - a;
        if (video_) video_->add(image_);
        video_seconds += now() - b;
      } catch (...) {
        std::lock_guard<std::mutex> lock(m_);
        error_ = std::current_exception();
        queue_.clear();
        cv_.notify_all();
        return;
      }
      std::lock_guard<std::mutex> lock(m_);
      free_.push_back(std::move(item.second));
    }
  }

  const RenderJob& job_;
  VideoEncoder* video_;
  std::thread thread_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<std::pair<long, render::RawFrame>> queue_;
  std::vector<render::RawFrame> free_;
  render::Image image_;  // the frame being written (the writer's own)
  bool done_ = false;
  std::exception_ptr error_;
};

}  // namespace

RenderResult run_render_job(const RenderJob& job, const FrameSource& source,
                            render::FrameRenderer& renderer, const FrameDone& done) {
  RenderResult res;
  const double t0 = now();
  make_dir(job.out_dir);
  std::unique_ptr<VideoEncoder> video;
  if (!job.video.empty()) {
    VideoSettings vs = job.video_settings;
    vs.width = job.view.width;
    vs.height = job.view.height;
    vs.fps = job.fps;
    video = std::make_unique<VideoEncoder>(job.out_dir + "/" + job.video, vs);
    if (job.written) job.written->push_back(job.video);
  }
  FrameWriter writer(job, video.get());
  try {
    for (long i = 0; i < job.frame_count; ++i) {
      if (InterruptGuard::requested()) {
        res.interrupted = true;
        break;
      }
      const long k = job.first_frame + i;
      // Without a video only the frames written as PNGs are drawn (the others would be thrown
      // away); the source advances past the skipped ones.
      if (!video && job.png_every > 0 && k % job.png_every != 0) {
        if (done) done(i + 1, job.frame_count);
        continue;
      }
      const double t = static_cast<double>(k) / job.fps;
      const FrameSnapshot snap = source(k, t);
      render::RawFrame img = writer.take_buffer();
      const double a = now();
      renderer.render_raw(snap, job.view, img);
      res.render_seconds += now() - a;
      writer.push(k, std::move(img));
      ++res.frames;
      if (done) done(i + 1, job.frame_count);
    }
  } catch (...) {
    // Keep what was rendered: drain the writer, finalize the video, then report the error.
    try {
      writer.finish();
    } catch (...) {
    }
    try {
      if (video) video->finish();
    } catch (...) {
      // the first error is the one to report (a full disk fails the trailer too)
    }
    throw;
  }
  writer.finish();
  const double a = now();
  if (video) video->finish();
  res.pngs = writer.pngs;
  res.png_seconds = writer.png_seconds;
  res.compose_seconds = writer.compose_seconds;
  res.video_seconds = writer.video_seconds + (now() - a);
  res.seconds = now() - t0;
  return res;
}

}  // namespace bs::capture
