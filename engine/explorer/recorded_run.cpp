// Recorded runs in the explorer; see recorded_run.hpp.
#include "explorer/recorded_run.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "physics/model.hpp"
#include "session/compare.hpp"

namespace bs::ui {

namespace {

std::string folder_name(const std::string& dir) {
  std::filesystem::path p(dir);
  while (!p.empty() && p.filename().empty()) p = p.parent_path();
  return p.filename().string().empty() ? dir : p.filename().string();
}

std::string short_fps(double fps) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", fps);
  return b;
}

}  // namespace

RecordedRun::RecordedRun(const std::string& dir) : dir_(dir) {
  if (!std::filesystem::is_directory(dir))
    throw InputError(dir + ": not a folder (explore takes SCENARIO.toml or recorded run folders)");
  const std::string scenario = dir + "/scenario.resolved.toml";
  if (!std::filesystem::exists(scenario))
    throw InputError(dir +
                     ": a run folder needs scenario.resolved.toml (written by "
                     "`buoyscope simulate --record`)");
  stopped_ = capture::verify_recorded_run(dir);
  params_ = Scenario::load_file(scenario);
  reader_ = std::make_unique<capture::RunReader>(dir);
  if (reader_->frames() == 0) throw InputError(reader_->path() + ": no frame was recorded");
  trace_.name = folder_name(dir);
  trace_.partial = !stopped_.empty();
  const long n = reader_->frames();
  for (long k = 0; k < n; ++k) {
    const FrameSnapshot s = reader_->frame(k);
    if (k == 0 && s.hull_radius > 0) radius_ = s.hull_radius;
    const Vec3 euler = euler_from_quat(s.orientation);
    trace_.t.push_back(static_cast<float>(s.t));
    trace_.pitch_deg.push_back(static_cast<float>(euler.y() * 180.0 / kPi));
    trace_.heave_cm.push_back(static_cast<float>(s.position.z() * 100.0));
    trace_.rate.push_back(static_cast<float>(s.eta7_dot));
    trace_.power.push_back(static_cast<float>(s.pto_power));
  }
}

void RecordedRun::set_render(const std::string& a) {
  if (a.substr(0, a.find('=')).rfind("render.", 0) != 0)
    throw InputError("--set " + a +
                     ": recorded runs have fixed physics; only render.* keys apply (simulate "
                     "again for other values: `buoyscope simulate SCENARIO --set " +
                     a + " --record`)");
  params_.apply_override(a);
  render_sets_.push_back(a);
}

double RecordedRun::duration() const {
  return static_cast<double>(reader_->frames() - 1) / reader_->fps();
}

const FrameSnapshot& RecordedRun::frame(long k) {
  k = std::clamp(k, 0L, reader_->frames() - 1);
  if (k != cached_) {
    frame_ = reader_->frame(k);
    cached_ = k;
  }
  return frame_;
}

std::vector<std::unique_ptr<RecordedRun>> open_recorded_runs(const std::vector<std::string>& dirs) {
  static const std::array<std::array<float, 3>, kMaxRuns> palette = {
      {{1.00f, 0.62f, 0.25f}, {0.35f, 0.75f, 1.00f}, {0.55f, 0.92f, 0.45f}, {0.95f, 0.50f, 0.95f}}};
  if (dirs.empty() || dirs.size() > kMaxRuns)
    throw InputError("explore: " + std::to_string(dirs.size()) + " run folders given; 1 to " +
                     std::to_string(kMaxRuns) + " can be shown side by side");
  std::vector<std::unique_ptr<RecordedRun>> runs;
  for (const auto& d : dirs) runs.push_back(std::make_unique<RecordedRun>(d));
  std::vector<const Scenario*> ps;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (std::abs(runs[i]->fps() - runs[0]->fps()) > 1e-9 * runs[0]->fps())
      throw InputError(runs[i]->dir() + ": recorded at " + short_fps(runs[i]->fps()) +
                       " frames/s, " + runs[0]->dir() + " at " + short_fps(runs[0]->fps()) +
                       "; runs shown together need the same render.fps (record again with "
                       "--set render.fps=...)");
    ps.push_back(&runs[i]->params());
  }
  const auto keys = differing_keys(ps);
  for (size_t i = 0; i < runs.size(); ++i) {
    runs[i]->trace().colour = palette[i];
    runs[i]->trace().legend = describe(runs[i]->params(), keys);
  }
  return runs;
}

}  // namespace bs::ui
