// A recorded run opened in the explorer (`buoyscope explore RUN_DIR ...`): the folder checked
// like `render RUN_DIR` does (run.manifest, every file's CRC, frames.bsrec record by record), its
// resolved scenario (for the view settings and the comparison legend), the reader of its frames
// and the plotted series, one value per recorded frame. Nothing is simulated.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "capture/run_record.hpp"
#include "core/params.hpp"
#include "explorer/replay_view.hpp"

namespace bs::ui {

class RecordedRun {
 public:
  // Throws InputError naming the folder (no run, no recording, a changed or corrupt file).
  explicit RecordedRun(const std::string& dir);

  const std::string& dir() const { return dir_; }
  const Scenario& params() const { return params_; }
  // A render.* override (`key=value`, --set of explore); kept for the videos made with
  // `buoyscope render` (render_sets()). InputError for another key or a bad value.
  void set_render(const std::string& assignment);
  const std::vector<std::string>& render_sets() const { return render_sets_; }
  double fps() const { return reader_->fps(); }
  double duration() const;  // time of the last recorded frame
  long frames() const { return reader_->frames(); }
  double hull_radius() const { return radius_; }
  const std::string& stopped() const { return stopped_; }  // why a partial run stopped, or ""
  // The frame k (clamped to the recorded ones); the last frame read is kept.
  const FrameSnapshot& frame(long k);
  // Series for the plots (name, pitch, heave, pendulum rate, PTO power per frame).
  RunTrace& trace() { return trace_; }
  const RunTrace& trace() const { return trace_; }

 private:
  std::string dir_;
  Scenario params_;
  std::unique_ptr<capture::RunReader> reader_;
  double radius_ = 0.25;
  std::string stopped_;
  std::vector<std::string> render_sets_;
  RunTrace trace_;
  long cached_ = -1;
  FrameSnapshot frame_;
};

// Opens each folder, checks that they can be shown together (same recorded frame rate) and
// fills each trace's colour and legend (the parameters that differ between the runs).
std::vector<std::unique_ptr<RecordedRun>> open_recorded_runs(const std::vector<std::string>& dirs);

}  // namespace bs::ui
