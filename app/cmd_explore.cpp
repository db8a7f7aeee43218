// `buoyscope explore SCENARIO [--script FILE.py]`: the interactive explorer window. The script
// (optional) runs first with buoyscope.explorer() set to the window's simulation; it declares
// the panel (buoyscope.panel), per-frame callbacks and key bindings.
// `buoyscope explore RUN_DIR [RUN_DIR ...]`: recorded runs (`simulate --record`) on a timeline,
// side by side; the folders are checked before any window opens. Without a display the command
// stops with a message naming the headless commands (exit 2).
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "core/error.hpp"
#include "render_launcher.hpp"

#if defined(HAVE_BUOYSCOPE_EXPLORER)
#include "explorer/recorded_run.hpp"
#include "explorer/window.hpp"
#include "session/timeline.hpp"
#endif
#if defined(HAVE_BUOYSCOPE_SCRIPT)
#include "script/host.hpp"
#endif

namespace bs::app {
namespace {

#if defined(HAVE_BUOYSCOPE_EXPLORER)
constexpr double kSpeedMin = ui::Timeline::kMinSpeed, kSpeedMax = ui::Timeline::kMaxSpeed;
#else
constexpr double kSpeedMin = 0, kSpeedMax = 1e9;  // no window: explore stops anyway
#endif

const char* kDescription =
    "Opens the explorer window: the scene drawn by the same renderer as `buoyscope render`,\n"
    "and a panel with a timeline, play/pause/step/reset, time scale, the parameter controls,\n"
    "camera presets, live plots (pitch, heave, pendulum rate, PTO power), summary numbers (mean\n"
    "power, drift speed, capture-width ratio over the last whole wave periods), Save PNG,\n"
    "Start-Stop MP4 and Save recording (files in DIR, default captures/explore).\n\n"
    "The simulation runs on a worker thread ahead of the display (up to --ahead seconds of\n"
    "simulated time, default 10): the timeline's bar fills as far as it has computed, the\n"
    "cursor is the time shown. The display plays what is computed (and waits at the edge when\n"
    "it catches up), a click or drag on the bar scrubs to any computed time, left / right (or\n"
    "n) step a frame. The frame shown at t is the one at floor(t x render.fps) / render.fps,\n"
    "drawn as `buoyscope render` draws that time.\n\n"
    "What a change does (shown next to each control):\n"
    "  live    pto.* (clutch torque, damping) and external.*: applies at the shown frame (the\n"
    "          solver step at or after it); the run continues from that state with the new\n"
    "          value and what was computed after it is dropped and computed again\n"
    "  resets  everything else, e.g. wave frequency, wave amplitude, initial pendulum angle,\n"
    "          pendulum mass, hydro model: the worker restarts at t = 0 with the new value\n\n"
    "Save recording writes everything computed so far into DIR/run_NNN like `buoyscope\n"
    "simulate --record` (time series, summary.json with the live changes and their times under\n"
    "explorer_changes, scenario.resolved.toml, frames.bsrec, run.manifest), so `explore` and\n"
    "`render` open it. The MP4 records the worker's frames at render.fps.\n\n"
    "The camera starts as the follow preset unless the scenario sets render.camera.preset.\n"
    "Mouse: left-drag orbits, wheel zooms, right-drag pans. Keys: space play/pause, n or right\n"
    "step, left a frame back, r reset, 1-4 camera presets (three-quarter, side, top, follow),\n"
    "f follow on/off, h hide the panel, Esc quit; scripts add their own (buoyscope.on_key).\n\n"
    "Without --script the panel is the default one (assets/scripts/panel_default.py: wave\n"
    "frequency, wave amplitude, clutch torque, initial angle, pendulum mass, hydro model).\n\n"
    "Recorded runs: `explore RUN_DIR [RUN_DIR ...]` (1 to 4 folders of `buoyscope simulate\n"
    "--record`, or sweep cases) shows the recorded frames, nothing is simulated, so expensive\n"
    "runs play at full speed. Each folder is checked like `render RUN_DIR` does. The panel has\n"
    "a timeline: play/pause, step a frame back or forward, to the start or end, speed\n"
    "0.1x-10x and a slider to scrub; the frame shown at time t is the recorded frame\n"
    "floor(t x render.fps), the same pixels as `buoyscope render RUN_DIR` at that frame.\n"
    "Plots show the whole runs, overlaid in each run's colour, with the time cursor; a click\n"
    "or drag in a plot seeks. Several runs are drawn side by side, one view per run (left to\n"
    "right in the order given, all with the same camera), labelled in the run's colour, or\n"
    "overlaid in one scene (--overlay, or the panel's choice): the first run's scene with\n"
    "every run's hull and pendulum in its colour. The legend lists the parameters that\n"
    "differ between the runs (from their scenario.resolved.toml). The runs must be recorded at the "
    "same render.fps. Keys: space\n"
    "play/pause, left/right (or n) step, r to the start; cameras, h, Esc as above. A run\n"
    "recorded with the default camera starts with the follow camera.\n"
    "Save MP4 (key m) writes the range between the in and out marks (Set in / Set out, keys\n"
    "i / o; default the whole run) of each run into DIR/<run>_<in>-<out>s/video.mp4 by\n"
    "running `buoyscope render RUN_DIR --start IN --duration D` with the run's render\n"
    "settings and the window's camera preset (so it is that command's video, byte for byte),\n"
    "in the background with a progress bar. --set takes render.* keys only (a recorded run's\n"
    "physics is fixed). A --script here gets buoyscope.explorer() = the recorded-run explorer\n"
    "(time, play/pause, speed, overlay, shown: the runs drawn, open: one more run) and its\n"
    "on_frame / on_key callbacks; panels of parameter controls and live changes are for\n"
    "scenarios.\n\n"
    "Needs a display; headless: `buoyscope render`, `buoyscope script`, or xvfb-run -a.\n";

#if defined(HAVE_BUOYSCOPE_EXPLORER)
#if defined(HAVE_BUOYSCOPE_SCRIPT)
// Runs the --script file; a non-zero exit status means the window is not opened.
int run_script(script::Host& host, const std::string& script,
               const std::vector<std::string>& script_args) {
  const int rc = host.run_file(script, script_args);
  if (rc != 0)
    std::cerr << "buoyscope explore: the script " << script << " failed (exit " << rc
              << "); the window is not opened\n";
  return rc;
}

// The window calls the script's frame callbacks and key bindings and lists its keys.
void connect_script(script::Host& host, ui::ExplorerOptions& o) {
  o.on_frame = [&host]() -> std::optional<int> {
    host.call_frame_callbacks();
    return host.exit_requested();
  };
  o.on_key = [&host](const std::string& k) { return host.call_key(k); };
  o.key_help = host.key_help();
}
#endif

// `explore RUN_DIR ...`: render.* --set keys only, no script.
// The runs of `dirs` checked and prepared: partial runs noted, the follow camera for a run
// recorded with the default one, the render.* --set keys.
std::vector<std::unique_ptr<ui::RecordedRun>> prepare_runs(const std::vector<std::string>& dirs,
                                                           const std::vector<std::string>& sets) {
  auto runs = ui::open_recorded_runs(dirs);
  for (auto& r : runs) {
    if (!r->stopped().empty())
      std::cerr << "note: " << r->dir() << " holds a partial run (" << r->stopped()
                << "); showing the frames recorded up to the stop\n";
    // Runs drift: a run recorded with the default camera starts with the follow camera, as the
    // live explorer does (--set render.camera.preset=... chooses another).
    const ParamSpec& cam = *r->params().table().find("render.camera.preset");
    if (r->params().value(cam.key) == cam.def) r->set_render(cam.key + "=follow");
    for (const auto& a : sets) r->set_render(a);
  }
  return runs;
}

int run_recorded(const std::vector<std::string>& dirs, const std::vector<std::string>& sets,
                 const std::optional<std::string>& script,
                 const std::vector<std::string>& script_args, ui::ExplorerOptions& o) {
  auto runs = prepare_runs(dirs, sets);
  o.reopen = [sets](const std::vector<std::string>& d) { return prepare_runs(d, sets); };
  o.render_launcher = render_launcher();  // Save MP4: `buoyscope render` children
  // A script drives the timeline, the layout and the runs drawn (buoyscope.explorer()).
  o.replay_control = std::make_shared<ui::ReplayControl>();
  ui::fill_replay_control(*o.replay_control, runs, o.overlay);
  // Before the window: buoyscope.explorer().open(DIR) adds a folder to those given.
  o.replay_control->open = [&runs, &o](const std::string& dir) {
    std::vector<std::string> d = o.replay_control->dirs;
    d.push_back(dir);
    auto fresh = o.reopen(d);
    std::vector<bool> shown = o.replay_control->shown;
    shown.push_back(true);
    runs = std::move(fresh);
    o.replay_control->names.clear();
    ui::fill_replay_control(*o.replay_control, runs, o.replay_control->overlay);
    o.replay_control->shown = shown;
  };
#if defined(HAVE_BUOYSCOPE_SCRIPT)
  std::unique_ptr<script::Host> host;
  if (script) {
    host = std::make_unique<script::Host>();
    host->set_replay(o.replay_control);
    if (const int rc = run_script(*host, *script, script_args)) return rc;
    if (!host->panel()->empty())
      throw InputError("--script " + *script +
                       ": a panel of parameter controls is for a live scenario; recorded runs "
                       "have fixed parameters (use buoyscope.explorer() for the timeline)");
    connect_script(*host, o);
  }
#else
  if (script) throw InputError("--script: this build has no Python scripting");
  (void)script_args;
#endif
  return ui::run_explorer(runs, o);
}
#endif

int run(Args& args) {
  auto sets = args.values("--set");
  auto script = args.value("--script");
  auto script_args = args.values("--arg");
  auto size = args.value("--size");
  auto out = args.value("--out");
  const bool paused = args.flag("--paused");
  const bool print_layout = args.flag("--print-layout");
  const bool overlay = args.flag("--overlay");
  auto time = args.number("--time", 0, 1e9);
  auto speed = args.number("--speed", kSpeedMin, kSpeedMax);
  auto ahead = args.number("--ahead", 0.1, 3600);
  std::string scenario = args.positional("SCENARIO or RUN_DIR");
  std::vector<std::string> dirs{scenario};
  while (auto more = args.optional_positional()) dirs.push_back(*more);
  args.finish();
  const bool recorded = std::filesystem::is_directory(scenario);
  if (recorded && ahead)
    throw InputError("--ahead: recorded runs are computed already; --ahead is for a scenario");
  if (!recorded && dirs.size() > 1)
    throw InputError("explore " + dirs[1] + ": several arguments are recorded run folders; " +
                     scenario + " is a scenario file (open one scenario, or 1 to 4 run folders)");
  if (!recorded && (time || speed))
    throw InputError(std::string(time ? "--time" : "--speed") +
                     ": the timeline is for recorded runs (explore RUN_DIR ...); a live "
                     "scenario plays with the panel's time scale");
  if (!recorded && overlay)
    throw InputError(
        "--overlay: overlays recorded runs (explore RUN_DIR RUN_DIR ...); a live "
        "scenario is one run");
#if defined(HAVE_BUOYSCOPE_EXPLORER)
  ui::ExplorerOptions o;
  if (size) {
    int w = 0, h = 0;
    char x = 0;
    if (std::sscanf(size->c_str(), "%d%c%d", &w, &x, &h) != 3 || x != 'x' || w < 320 || h < 240 ||
        w > 8192 || h > 8192)
      throw InputError("--size " + *size + ": expected WxH, e.g. 1280x720 (320x240 to 8192x8192)");
    o.width = w;
    o.height = h;
  }
  if (out) o.out_dir = *out;
  o.start_paused = paused;
  o.print_layout = print_layout;
  o.overlay = overlay;
  if (time) o.start_time = *time;
  if (speed) o.speed = *speed;
  if (ahead) o.ahead_s = *ahead;
  if (recorded) return run_recorded(dirs, sets, script, script_args, o);
  auto session = std::make_shared<ui::Session>(load_scenario(scenario, sets), scenario);
  ui::Panel panel = ui::Panel::default_panel();
#if defined(HAVE_BUOYSCOPE_SCRIPT)
  std::unique_ptr<script::Host> host;
  if (script) {
    host = std::make_unique<script::Host>();
    host->set_explorer(session);
    if (const int rc = run_script(*host, *script, script_args)) return rc;
    if (!host->panel()->empty()) panel = *host->panel();
    connect_script(*host, o);
  }
#else
  if (script) throw InputError("--script: this build has no Python scripting");
#endif
  // Runs drift: unless the scenario names a camera, the window starts with the follow camera.
  if (session->params().is_default("render.camera.preset"))
    session->set("render.camera.preset", std::string("follow"), "explorer default");
  for (const auto& c : panel.controls())
    if (c.initial) session->set(c.param, *c.initial, "panel initial value");
  return ui::run_explorer(session, panel, o);
#else
  (void)sets;
  (void)script;
  (void)script_args;
  (void)size;
  (void)out;
  (void)paused;
  (void)print_layout;
  (void)recorded;
  (void)overlay;
  throw InputError(
      "this build has no explorer window (the renderer or GLFW was missing at "
      "configure time); headless: `buoyscope simulate`, `buoyscope script`");
#endif
}

Register reg(
    {"explore",
     "interactive explorer window (ImGui panel, optional Python script)",
     "SCENARIO.toml | RUN_DIR [RUN_DIR ...]",
     kDescription,
     {{"--script", "FILE.py",
       "declares the panel, per-frame callbacks and keys (README 'Scripting'); runs first, with "
       "buoyscope.explorer() set to the window's simulation (recorded runs: the recorded-run "
       "explorer: time, play/pause, speed, overlay, the runs shown)"},
      {"--arg", "A", "an argument of the script (its sys.argv)", true},
      set_option(),
      {"--size", "WxH", "window size (default 1280x720)"},
      {"--out", "DIR", "folder of the saved PNGs, MP4s and recordings (default captures/explore)"},
      {"--paused", "", "start paused"},
      {"--time", "T",
       "recorded runs: start the timeline at T seconds (snapped to a recorded frame; default "
       "0)"},
      {"--speed", "X", "recorded runs: playback speed, 0.1 to 10 (default 1)"},
      {"--overlay", "",
       "recorded runs: start with the runs overlaid in one scene, each hull and pendulum in its "
       "run's colour (the panel switches between side by side and overlay)"},
      {"--ahead", "T",
       "live scenario: how far the worker computes ahead of the display, in simulated seconds "
       "(default 10)"},
      {"--print-layout", "",
       "print the controls' window rectangles and every applied change on stdout "
       "(tests/explorer)"}},
     run});

}  // namespace
}  // namespace bs::app
