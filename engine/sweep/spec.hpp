// A sweep file (TOML): a base scenario, overrides for every case, axes over parameter keys
// combined as a grid or zipped, and optional random perturbations replicated with a seed.
//
//   base = "../scenarios/default.toml"   # relative to the sweep file
//   combine = "grid"                     # or "zip" (axes of one length, taken together)
//   description = "..."                  # optional, shown by --dry-run
//   [set]                                # overrides applied to every case
//   "solver.duration" = 20.0             # (or [set.solver] duration = 20.0)
//   [[axis]]
//   key = "waves.frequency_hz"
//   values = [0.8, 0.9]                  # or linspace = [start, stop, count]
//                                        # or logspace = [start, stop, count] (geometric, > 0)
//                                        # (points between the ends rounded to 15 digits)
//   [[perturb]]
//   key = "pendulum.initial_angle"       # a real parameter
//   normal = 0.05                        # standard deviation (or uniform = half-width)
//   replicas = 5                         # every [[perturb]] has the same replica count
//   seed = 1
//
// Everything is checked when the file is read: unknown fields, unknown keys (with "did you
// mean"), wrong types, counts, a key given twice, `output.dir` (the sweep sets it), zip axes of
// different lengths; errors name the file, the line and the field (InputError). Whether a value
// is within its parameter's range is checked per case: such a case fails with its message and
// the others run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bs::sweep {

enum class Combine { grid, zip };

struct Override {
  std::string key;
  std::string value;  // TOML value syntax
  int line = 0;
};

struct Axis {
  std::string key;
  std::vector<std::string> values;  // TOML value syntax, one per point
  std::string how;                  // "values", "linspace" or "logspace" (for messages)
  int line = 0;
};

struct Perturb {
  std::string key;
  enum Distribution { normal, uniform } distribution = normal;
  double width = 0;  // standard deviation (normal) or half-width (uniform)
  int replicas = 1;
  std::uint64_t seed = 0;
  int line = 0;
};

struct SweepSpec {
  std::string path;  // the sweep file as given
  std::string text;  // its contents
  std::string base;  // the base scenario's path (relative to the working directory)
  std::string base_as_written;
  std::string description;
  Combine combine = Combine::grid;
  std::vector<Override> set;
  std::vector<Axis> axes;
  std::vector<Perturb> perturb;

  static SweepSpec load_file(const std::string& path);
  static SweepSpec load_string(const std::string& text, const std::string& path);

  int replicas() const { return perturb.empty() ? 0 : perturb.front().replicas; }
  std::size_t points() const;  // axis points (grid product or zip length; 1 without axes)
  std::size_t case_count() const {
    return points() * static_cast<std::size_t>(perturb.empty() ? 1 : replicas());
  }
};

// The shortest text that reads back as exactly x ("0.8", "1e-05", "3").
std::string number_text(double x);

}  // namespace bs::sweep
