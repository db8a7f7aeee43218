// The frame loop shared by `buoyscope render` (simulated or recorded runs) and the benches:
// frame k shows the snapshot at exactly t = k / fps (the source decides how to get it), frames
// stream to the video encoder and every N-th frame to a PNG; nothing is buffered, so memory stays
// flat; the CPU post-process (render::compose_frame), PNG writing and encoding run on a second
// thread, overlapping the next frame's rendering (at most two frames wait). SIGINT/SIGTERM stop
// the loop after the current frame and the video is finalized; an exception from the source (a
// diverging simulation) or from writing (a full disk: InputError naming the file and the cause)
// finalizes the video as far as it can, then propagates, the first error first.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "capture/video_encoder.hpp"
#include "core/interrupt.hpp"
#include "render/renderer.hpp"
#include "scene/snapshot.hpp"

namespace bs::capture {

struct RenderJob {
  std::string out_dir;
  std::string video;  // file name inside out_dir ("" = no video)
  int png_every = 0;  // 0 = no PNGs
  double fps = 30;
  long first_frame = 0, frame_count = 0;
  render::RenderOptions view;
  VideoSettings video_settings;  // size and fps are taken from view and fps
  // When set, receives the names (inside out_dir) of the files written: each PNG once it is
  // complete, the video once started; also when the job stops early or throws.
  std::vector<std::string>* written = nullptr;
};

struct RenderResult {
  long frames = 0, pngs = 0;
  bool interrupted = false;
  double seconds = 0;
  // Busy time of each stage: render (the GL, on the calling thread), then on the writer thread
  // compose (the CPU post-process), PNG and video.
  double render_seconds = 0, compose_seconds = 0, png_seconds = 0, video_seconds = 0;
};

// Frame k at time t.
using FrameSource = std::function<FrameSnapshot(long k, double t)>;
// Called after every frame (progress).
using FrameDone = std::function<void(long done, long total)>;

RenderResult run_render_job(const RenderJob& job, const FrameSource& source,
                            render::FrameRenderer& renderer, const FrameDone& done = {});

// PNG name of frame k: frame_000123.png
std::string frame_png_name(long k);

// Installs SIGINT/SIGTERM handlers that set a flag (the second signal kills as usual); restores
// the previous handlers on destruction.
// SIGINT/SIGTERM while a render runs: core/interrupt.hpp (the one guard of every command).
using bs::InterruptGuard;

}  // namespace bs::capture
