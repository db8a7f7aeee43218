// `buoyscope render`: simulate a scenario (or replay a recorded run) and write an MP4 and PNG
// frames; frame k shows exactly t = k / fps. Checked by tests/render (ffprobe frame count, size
// and rate; byte-identical PNGs on a second render; SIGINT half way leaves a decodable video).
#ifdef HAVE_BUOYSCOPE_CAPTURE
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <utility>

#include "capture/render_job.hpp"
#include "capture/run_record.hpp"
#include "capture/scene_source.hpp"
#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/run_files.hpp"
#include "render/renderer.hpp"

namespace bs::app {
namespace {

const char* kDescription =
    "Simulates SCENARIO (or re-renders a run recorded with `buoyscope simulate --record`) and\n"
    "renders frame k at exactly t = k / fps, independent of the solver step and output rate.\n"
    "Writes into DIR (default: output.dir of the scenario, or RUN_DIR itself):\n"
    "  NAME.mp4                H.264 video, fragmented MP4 (render.video, default video.mp4)\n"
    "  frame_NNNNNN.png        every N-th frame (render.png_every), N = frame number k\n"
    "  render.resolved.toml    every parameter used\n"
    "  render.manifest         written last: every file above with its size and CRC-32\n"
    "Each option is also a [render] key. Ctrl-C stops after the current frame; the video is\n"
    "finalized and stays playable. A rerun into DIR removes the files of the earlier render it\n"
    "does not write again (PNGs of other frames, a video of another name).\n"
    "RUN_DIR is checked against its run.manifest (every file present, sizes and CRC-32s) and\n"
    "frames.bsrec record by record; a recorded run's physics is fixed, so only render.* keys\n"
    "may be changed with --set.\n"
    "A long render can be split into frame ranges rendered by separate processes or nodes:\n"
    "  buoyscope render S.toml --frames 0:900 --out part0 &\n"
    "  buoyscope render S.toml --frames 900:1800 --out part1\n"
    "  buoyscope join video.mp4 part0/video.mp4 part1/video.mp4\n"
    "Every frame is the one the single render shows (each part simulates from t = 0).\n"
    "A render estimated over 30 s (timed on its first frames) prints first its estimated wall\n"
    "time and outputs (frames, the PNGs' and the video's size measured on those written).\n";

// A recorded run: its manifest lists frames.bsrec and every file matches (a folder a rerun left
// half way, or a flipped bit, is refused); render.* keys only.
void check_replay(const std::string& dir, const std::vector<std::string>& sets) {
  for (const auto& a : sets) {
    const std::string key = a.substr(0, a.find('='));
    if (key.rfind("render.", 0) != 0)
      throw InputError("--set " + a + ": " + dir +
                       " is a recorded run, whose physics is fixed; only render.* keys apply "
                       "when rendering it (simulate again for other values: `buoyscope simulate "
                       "SCENARIO --set " +
                       a + " --record`)");
  }
  const std::string stopped = capture::verify_recorded_run(dir);
  if (!stopped.empty())
    std::cerr << "note: " << dir << " holds a partial run (" << stopped
              << "); rendering the frames recorded up to the stop\n";
}

// --frames A:B: whole numbers 0 <= A < B.
std::pair<long, long> frame_range(const std::string& text) {
  const auto bad = [&] {
    return InputError("--frames " + text +
                      ": expected A:B with whole numbers 0 <= A < B (frames k = A ... B-1, each "
                      "at t = k / fps)");
  };
  const size_t colon = text.find(':');
  if (colon == std::string::npos) throw bad();
  auto number = [&](const std::string& part) {
    if (part.empty() || part.size() > 12 ||
        part.find_first_not_of("0123456789") != std::string::npos)
      throw bad();
    return std::stol(part);
  };
  const long a = number(text.substr(0, colon)), b = number(text.substr(colon + 1));
  if (b <= a) throw bad();
  return {a, b};
}

// The line a render estimated over 30 s prints first: its wall time from the timing of its
// first frames and its outputs, the PNGs' size measured on those written so far and the video's
// from its file so far (the encoder writes it in bursts: not yet known early on).
std::string estimate_line(const capture::RenderJob& job, const WallEstimate& e, long done) {
  std::string l = "render: " + e.text() + " for " + count_text(job.frame_count, "frame") + " (" +
                  std::to_string(job.view.width) + " x " + std::to_string(job.view.height) + ")";
  const long first = job.first_frame, last = first + job.frame_count - 1;
  if (!job.video.empty()) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(job.out_dir + "/" + job.video, ec);
    l += "; " + job.video;
    if (!ec && size > 4096 && done > 0)
      l += " about " + byte_size_text(static_cast<double>(size) / done * job.frame_count) +
           " at the rate so far";
    else
      l += " size not known yet";
  }
  if (job.png_every > 0) {
    const long pe = job.png_every, pngs = last / pe - (first + pe - 1) / pe + 1;
    double bytes = 0;
    long seen = 0;
    for (long k = (first + pe - 1) / pe * pe; k <= first + done - 3; k += pe) {  // written by now
      std::error_code ec;
      const auto size =
          std::filesystem::file_size(job.out_dir + "/" + capture::frame_png_name(k), ec);
      if (!ec && size > 0) bytes += static_cast<double>(size), ++seen;
    }
    l += "; " + count_text(static_cast<std::size_t>(std::max(0L, pngs)), "PNG");
    if (seen > 0)
      l += " x " + byte_size_text(bytes / seen) + " (about " + byte_size_text(bytes / seen * pngs) +
           ")";
  }
  return l;
}

int run(Args& args) {
  auto sets = args.values("--set");
  auto out = args.value("--out");
  auto video = args.value("--video");
  const bool no_video = args.flag("--no-video");
  auto png_every = args.integer("--png-every", 0, 100000000);
  auto width = args.integer("--width", 16, 8192);
  auto height = args.integer("--height", 16, 8192);
  auto fps = args.number("--fps", 1, 240);
  auto camera = args.value("--camera");
  auto start = args.number("--start", 0, 1e6);
  auto duration = args.number("--duration", 0, 1e6);
  auto frames = args.value("--frames");
  const bool hud = args.flag("--hud"), no_hud = args.flag("--no-hud");
  const ProgressMode pmode = progress_mode(args);
  std::string input = args.positional("SCENARIO or RUN_DIR");
  args.finish();
  if (video && no_video) throw InputError("--video and --no-video exclude each other");
  if (hud && no_hud) throw InputError("--hud and --no-hud exclude each other");
  if (frames && (start || duration))
    throw InputError("--frames and --start/--duration exclude each other");
  const std::pair<long, long> range = frames ? frame_range(*frames) : std::pair{-1L, -1L};

  const bool replay = std::filesystem::is_directory(input);
  const std::string scenario = replay ? input + "/scenario.resolved.toml" : input;
  if (replay && !std::filesystem::exists(scenario))
    throw InputError(input +
                     ": a run folder needs scenario.resolved.toml (written by "
                     "`buoyscope simulate`)");
  if (replay) check_replay(input, sets);
  Scenario params = load_scenario(scenario, sets);
  if (width) params.set("render.width", static_cast<std::int64_t>(*width), "--width");
  if (height) params.set("render.height", static_cast<std::int64_t>(*height), "--height");
  if (fps) params.set_real("render.fps", *fps, "--fps");
  if (camera) params.set("render.camera.preset", *camera, "--camera");
  if (start) params.set_real("render.start", *start, "--start");
  if (duration) params.set_real("render.duration", *duration, "--duration");
  if (hud || no_hud) params.set("render.hud", hud, hud ? "--hud" : "--no-hud");
  if (video) params.set("render.video", *video, "--video");
  if (no_video) params.set("render.video", std::string(), "--no-video");
  if (png_every)
    params.set("render.png_every", static_cast<std::int64_t>(*png_every), "--png-every");

  auto model = std::make_shared<const Model>(Model::build(params, scenario));
  capture::RenderJob job;
  job.out_dir = out ? *out : (replay ? input : model->output_dir);
  job.video = params.text("render.video");
  if (!job.video.empty() && job.video.find('/') != std::string::npos)
    throw InputError("render.video = '" + job.video + "': a file name, not a path (use --out)");
  job.png_every = static_cast<int>(params.integer("render.png_every"));
  job.view = render::RenderOptions::from_params(params, model->hull.radius);
  job.video_settings.preset = params.text("render.video_preset");
  job.video_settings.crf = static_cast<int>(params.integer("render.video_crf"));
  if (!job.video.empty() && (job.view.width % 2 || job.view.height % 2))
    throw InputError("render.width x render.height = " + std::to_string(job.view.width) + " x " +
                     std::to_string(job.view.height) +
                     ": H.264 video needs even sizes (or use --no-video for PNGs only)");
  job.fps = params.real("render.fps");
  const double t_start = params.real("render.start");
  const double span = params.real("render.duration");
  const double t_end = span > 0 ? t_start + span : model->duration;
  if (t_end < t_start)
    throw InputError("render.start = " + std::to_string(t_start) +
                     " s lies after the end of the run (" + std::to_string(t_end) + " s)");

  std::unique_ptr<capture::RunReader> reader;
  std::unique_ptr<capture::SimulationSource> sim;
  long stride = 1;
  if (replay) {
    reader = std::make_unique<capture::RunReader>(input);
    const double ratio = reader->fps() / job.fps;
    stride = std::lround(ratio);
    if (stride < 1 || std::abs(ratio - static_cast<double>(stride)) > 1e-9)
      throw InputError("render.fps = " + std::to_string(job.fps) + ": the run in " + input +
                       " was recorded at " + std::to_string(reader->fps()) +
                       " frames/s; use that rate or an integer fraction of it");
  }
  job.first_frame = static_cast<long>(std::ceil(t_start * job.fps - 1e-9));
  long last = static_cast<long>(std::floor(t_end * job.fps + 1e-9));
  if (frames) last = static_cast<long>(std::floor(model->duration * job.fps + 1e-9));
  if (reader) last = std::min(last, (reader->frames() - 1) / stride);
  if (frames) {
    if (range.second - 1 > last)
      throw InputError("--frames " + *frames + ": frame " + std::to_string(range.second - 1) +
                       " (t = " + short_number(static_cast<double>(range.second - 1) / job.fps) +
                       " s) lies after the last frame of the run, " + std::to_string(last) +
                       " (t = " + short_number(static_cast<double>(last) / job.fps) + " s)");
    job.first_frame = range.first;
    last = range.second - 1;
  }
  job.frame_count = std::max(0L, last - job.first_frame + 1);
  if (job.frame_count == 0) throw InputError(input + ": no frame falls into the rendered span");

  capture::FrameSource source;
  if (reader) {
    source = [&](long k, double) { return reader->frame(k * stride); };
  } else {
    sim = std::make_unique<capture::SimulationSource>(model);
    source = [&](long, double t) { return sim->at(t); };
  }
  make_dir(job.out_dir);
  RunFiles files(job.out_dir, kRenderManifest, "render", {"render.resolved.toml", "frame_*.png"});
  params.write_file(job.out_dir + "/render.resolved.toml");
  files.add("render.resolved.toml");
  render::FrameRenderer renderer(job.view.backend);
  Progress progress("render", static_cast<double>(job.frame_count), pmode, "frames");
  WallEstimate estimate(static_cast<double>(job.frame_count));
  capture::InterruptGuard guard;
  capture::RenderResult res;
  std::vector<std::string> written;  // files of this render, also when it stops early
  job.written = &written;
  try {
    res = capture::run_render_job(job, source, renderer, [&](long done, long) {
      if (estimate.update(static_cast<double>(done)) && estimate.total_s() > kLongRunS)
        progress.message(estimate_line(job, estimate, done));
      progress.update(static_cast<double>(done));
    });
  } catch (const ModelError& e) {
    // A simulated run that diverged: the frames up to then are kept, marked partial.
    progress.stop();
    for (const auto& f : written) files.add(f);
    try {
      files.commit("partial", e.what());
    } catch (const InputError&) {
    }
    throw;
  }
  if (res.interrupted)
    progress.stop();
  else
    progress.finish();
  for (const auto& f : written) files.add(f);
  files.commit(res.interrupted ? "partial" : "complete",
               res.interrupted ? "interrupted after " + std::to_string(res.frames) + " of " +
                                     std::to_string(job.frame_count) + " frames"
                               : "");
  std::cerr << "rendered " << res.frames << " frames (" << job.view.width << " x "
            << job.view.height << " at " << job.fps << " frames/s) in " << res.seconds << " s";
  if (!job.video.empty()) std::cerr << "; video " << job.out_dir << "/" << job.video;
  if (res.pngs) std::cerr << "; " << res.pngs << " PNGs";
  std::cerr << "\n";
  if (res.interrupted) {
    std::cerr << "interrupted after " << res.frames << " of " << job.frame_count
              << " frames; the files written so far are complete\n";
    return kExitInterrupted;
  }
  return 0;
}

Register reg(
    {"render",
     "simulate (or replay a recording) and render MP4/PNG frames",
     "SCENARIO.toml|RUN_DIR",
     kDescription,
     {set_option(),
      {"--out", "DIR", "output folder"},
      {"--video", "NAME.mp4", "video file name inside DIR (render.video)"},
      {"--no-video", "", "PNGs only"},
      {"--png-every", "N", "write every N-th frame as PNG, 0 = none (render.png_every)"},
      {"--width", "W", "image width in pixels, even for video (render.width)"},
      {"--height", "H", "image height in pixels, even for video (render.height)"},
      {"--fps", "F",
       "frames per second (render.fps); for RUN_DIR it must divide the recorded rate"},
      {"--camera", "NAME",
       "three-quarter | side | top | follow | orbit (render.camera.preset); orbit values: --set "
       "render.camera.azimuth_deg=30 etc."},
      {"--start", "T", "first frame time in seconds (render.start)"},
      {"--duration", "T",
       "rendered span in seconds; default up to solver.duration (render.duration)"},
      {"--frames", "A:B",
       "render only frames k = A ... B-1 (t = k / fps), instead of --start/--duration: one part "
       "of a render split over processes or nodes, each into its own --out folder; `buoyscope "
       "join` puts the parts' videos together losslessly"},
      {"--hud", "", "overlay with time, wave, clutch torque and power (render.hud = true)"},
      {"--no-hud", "", "no overlay (render.hud = false)"},
      progress_option()},
     run});

}  // namespace
}  // namespace bs::app
#endif  // HAVE_BUOYSCOPE_CAPTURE
