// Save recording: the live run as a run folder (see save_run.hpp).
#include "explorer/save_run.hpp"

#include <cstdio>
#include <vector>

#include "capture/run_record.hpp"
#include "core/error.hpp"
#include "core/json.hpp"
#include "run/run.hpp"

namespace bs::ui {

Json explorer_changes(const Session& s) {
  const auto& ch = s.changes();
  size_t first = 0;
  for (size_t i = 0; i < ch.size(); ++i)
    if (ch[i].apply == Apply::Reset) first = i + 1;
  Json changes = Json::array();
  for (size_t i = first; i < ch.size(); ++i)
    if (ch[i].apply == Apply::Live)
      changes.push_back({{"t", ch[i].t}, {"key", ch[i].key}, {"value", ch[i].value}});
  return changes;
}

std::string save_live_run(const Session& s, const std::string& dir) {
  const LiveRun& live = *s.live();
  const std::vector<FrameSnapshot> frames = live.all_frames();
  std::vector<Sample> samples = live.all_samples();
  if (frames.empty()) throw InputError(dir + ": nothing computed yet to save");
  while (!samples.empty() && samples.back().t > frames.back().t) samples.pop_back();
  Scenario p = s.params();
  p.set("output.dir", dir, "Save recording");
  run::RunOptions o;
  o.outputs = o.known_outputs = {capture::kRecordFile};
  const bool partial = !live.error().empty() && live.computed() <= frames.back().t;
  o.on_complete = [&] {
    capture::RunRecorder rec(dir, live.fps());
    for (const auto& f : frames) rec.add(f);
    rec.finish(partial);
  };
  run::write_computed_run(p, s.model(), samples, live.load_parts(), dir, "explore",
                          {{"explorer_changes", explorer_changes(s)}}, o);
  char what[128];
  std::snprintf(what, sizeof what, " (t = 0 - %.3f s, %zu frames)", frames.back().t, frames.size());
  return "saved the run to " + dir + what;
}

}  // namespace bs::ui
