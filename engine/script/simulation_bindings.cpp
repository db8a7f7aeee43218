// The simulation part of the `buoyscope` module: Simulation (C++ bs::ui::Session: parameters +
// immutable model + running bs::Simulation + recorded samples, changed through the apply rules),
// its time series as numpy arrays (the columns of physics/columns.hpp), samples, state, summaries.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "physics/analysis.hpp"
#include "physics/columns.hpp"
#include "script/bindings.hpp"
#include "script/convert.hpp"
#include "session/session.hpp"

namespace py = pybind11;

namespace bs::script {

namespace {

std::vector<std::string> columns() {
  std::vector<std::string> c;
  for (const auto& col : sample_columns()) c.push_back(col.name);
  return c;
}

py::dict timeseries(const std::vector<Sample>& samples) {
  const size_t n = samples.size();
  py::dict d;
  for (const auto& col : sample_columns()) {
    py::array_t<double> a(static_cast<py::ssize_t>(n));
    auto r = a.mutable_unchecked<1>();
    for (size_t i = 0; i < n; ++i) r(static_cast<py::ssize_t>(i)) = col.get(samples[i]);
    d[py::str(col.name)] = a;
  }
  const size_t nm = n ? samples[0].markers.size() : 0;
  if (nm > 0) {
    py::array_t<double> a(
        {static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(nm), static_cast<py::ssize_t>(3)});
    auto r = a.mutable_unchecked<3>();
    for (size_t i = 0; i < n; ++i)
      for (size_t k = 0; k < nm && k < samples[i].markers.size(); ++k)
        for (int c = 0; c < 3; ++c)
          r(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k), c) = samples[i].markers[k][c];
    d["markers"] = a;
  }
  return d;
}

py::array_t<double> vec_np(const double* p, int n) {
  py::array_t<double> a(n);
  std::copy(p, p + n, a.mutable_data());
  return a;
}

py::dict sample_dict(const Sample& s) {
  py::dict d;
  for (const auto& col : sample_columns()) d[py::str(col.name)] = col.get(s);
  d["position"] = vec_np(s.position.data(), 3);
  d["quaternion"] = vec_np(std::array<double, 4>{s.q.w(), s.q.x(), s.q.y(), s.q.z()}.data(), 4);
  d["euler"] = vec_np(s.euler.data(), 3);
  d["velocity"] = vec_np(s.v.data(), 3);
  d["angular_velocity"] = vec_np(s.w.data(), 3);
  return d;
}

const char* mode_str(ClutchMode m) {
  switch (m) {
    case ClutchMode::Free:
      return "free";
    case ClutchMode::Locked:
      return "locked";
    case ClutchMode::Slipping:
      return "slipping";
  }
  return "?";
}

py::dict live_dict(const ui::LiveSummary& l) {
  py::dict d;
  d["t0"] = l.t0;
  d["t1"] = l.t1;
  d["periods"] = l.periods;
  d["mean_power_w"] = l.mean_power;
  d["drift_speed_m_s"] = l.drift_speed;
  d["capture_width_ratio"] = l.capture_width_ratio;
  d["pitch_amplitude_rad"] = l.pitch_amplitude;
  d["heave_amplitude_m"] = l.heave_amplitude;
  d["wave_power_per_metre_w_m"] = l.wave_power_per_metre;
  return d;
}

using SessionPtr = std::shared_ptr<ui::Session>;
using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

SessionPtr make_session(const py::object& scenario, const std::vector<std::string>& sets) {
  if (py::isinstance<Scenario>(scenario)) {
    Scenario p = scenario.cast<Scenario>();
    for (const auto& s : sets) p.apply_override(s);
    return std::make_shared<ui::Session>(std::move(p), "scenario");
  }
  if (scenario.is_none()) {
    Scenario p;
    for (const auto& s : sets) p.apply_override(s);
    return std::make_shared<ui::Session>(std::move(p), "defaults");
  }
  const std::string path = py::str(scenario);
  return std::make_shared<ui::Session>(load(path, sets), path);
}

// Puts a session's on_sample hook back when it ends.
struct HookBack {
  ui::Session& s;
  std::function<void(const Sample&)> f;
  ~HookBack() { s.on_sample = f; }
};

// Runs f, a long call of the session, with the GIL released and Ctrl-C / SIGTERM turned into
// Python's KeyboardInterrupt at the next recorded sample: the run stops there with what it
// recorded kept (summary(), timeseries()), and the script decides what to write (`buoyscope
// script` exits 130 on an uncaught one). The interpreter's own handlers are back afterwards.
template <class F>
void interruptible(ui::Session& s, F f) {
  struct Stop {};
  InterruptGuard signals;
  auto previous = s.on_sample;
  const HookBack back{s, previous};
  s.on_sample = [previous](const Sample& smp) {
    if (previous) previous(smp);
    if (interrupt_requested()) throw Stop{};
  };
  try {
    py::gil_scoped_release nogil;
    f();
  } catch (const Stop&) {
    InterruptGuard::reset();
    PyErr_SetString(PyExc_KeyboardInterrupt,
                    ("stopped at t = " + std::to_string(s.time()) + " s").c_str());
    throw py::error_already_set();
  }
}

// run(duration, progress): Session::run_to with a progress callback on the recorded samples
// (the GIL is taken for each call; the previous on_sample hook keeps running).
py::object run_with_progress(ui::Session& s, std::optional<double> duration,
                             const py::object& progress) {
  const double T = duration.value_or(s.model().duration);
  auto previous = s.on_sample;
  const HookBack back{s, previous};
  if (!progress.is_none()) {
    if (!PyCallable_Check(progress.ptr()))
      throw InputError("run(progress=...): expected a callable progress(t, duration)");
    auto next = std::make_shared<int>(0);
    s.on_sample = [previous, progress, T, next](const Sample& smp) {
      if (previous) previous(smp);
      const int pct = T > 0 ? static_cast<int>(std::floor(100 * smp.t / T + 1e-9)) : 100;
      if (pct < *next) return;
      *next = pct + 1;
      py::gil_scoped_acquire gil;
      progress(smp.t, T);
    };
  }
  interruptible(s, [&] { s.run_to(T); });
  py::object summary = json_loads(s.summary_json());
  if (summary.contains("window_warning") &&
      PyErr_WarnEx(PyExc_UserWarning,
                   ("buoyscope: " + summary["window_warning"].cast<std::string>()).c_str(), 1) < 0)
    throw py::error_already_set();  // warnings turned into errors
  return summary;
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<ui::Session, SessionPtr>(
      m, "Simulation",
      "Simulation(scenario=None, set=[])\n\n"
      "One run of the buoy: the parameters, the model built from them (immutable for the run), "
      "the state of the coupled 7-DOF simulation and the samples recorded since the last reset "
      "(C++ bs::ui::Session, the explorer's session). Time advances with step(), advance_to(), "
      "run_to() and run(); samples are recorded at exact multiples of 1/output.rate_hz.\n\n"
      "A change through set() follows its apply rule (buoyscope.apply_mode): 'live' continues from "
      "the current state, 'reset' restarts at t = 0, 'view' changes drawing only.\n\n"
      "Example:\n"
      "    sim = buoyscope.Simulation('assets/scenarios/default.toml', set=['pto.torque=0.12'])\n"
      "    summary = sim.run(40.0)          # = summary.json of `simulate --duration 40`\n"
      "    ts = sim.timeseries()            # numpy arrays, the columns of timeseries.csv")
      .def(py::init(&make_session), py::arg("scenario") = py::none(),
           py::arg("set") = std::vector<std::string>{},
           "Simulation(scenario=None, set=[])\n\n"
           "scenario: a buoyscope.Scenario, the path of a TOML scenario, or None (defaults); "
           "set: 'key=value' overrides in --set syntax. Raises buoyscope.InputError for a bad "
           "value (the message names the key and the allowed range).")
      .def_property_readonly(
          "params", [](const ui::Session& s) { return Scenario(s.params()); },
          "A copy of the current parameters (a buoyscope.Scenario).")
      .def_property_readonly("time", &ui::Session::time, "Simulated time in seconds.")
      .def_property_readonly(
          "dt", [](const ui::Session& s) { return s.dt(); },
          "Solver time step in seconds (solver.dt, or the wave period / steps_per_period).")
      .def_property_readonly("generation", &ui::Session::generation,
                             "Number of resets so far (a reset clears the recorded samples).")
      .def_property_readonly(
          "duration", [](const ui::Session& s) { return s.model().duration; },
          "solver.duration in seconds (the default of run()).")
      .def_property_readonly(
          "output_rate", [](const ui::Session& s) { return s.model().output_rate; },
          "Sampling rate of the recorded samples in Hz (output.rate_hz).")
      .def(
          "set",
          [](ui::Session& s, const std::string& k, const py::object& v) {
            return ui::apply_name(s.set(k, from_py(spec_of(s.params(), k), v), "script"));
          },
          py::arg("key"), py::arg("value"),
          "set(key, value) -> str\n\n"
          "Change one parameter (validated as --set is) and apply it by its rule; returns the "
          "rule: 'live', 'reset' or 'view'. A rejected value leaves everything unchanged.")
      .def(
          "override",
          [](ui::Session& s, const std::string& a) { return ui::apply_name(s.apply_override(a)); },
          py::arg("assignment"),
          "override('key=value') -> str\n\nLike set() with --set syntax (TOML value).")
      .def(
          "get",
          [](const ui::Session& s, const std::string& k) {
            return to_py(spec_of(s.params(), k), s.params().value(k));
          },
          py::arg("key"), "get(key)\n\nThe current value of a parameter.")
      .def("reset", &ui::Session::reset,
           "Restart at t = 0 with the current parameters (clears the recorded samples).")
      .def(
          "step", [](ui::Session& s, int n) { interruptible(s, [&] { s.step(n); }); },
          py::arg("n") = 1,
          "step(n=1)\n\nAdvance n solver steps (samples on the way are recorded).")
      .def(
          "advance_to",
          [](ui::Session& s, double t) { interruptible(s, [&] { s.advance_to(t); }); },
          py::arg("t"),
          "advance_to(t)\n\nAdvance to time t (samples at exact multiples of 1/output.rate_hz "
          "are recorded).")
      .def(
          "run_to", [](ui::Session& s, double t) { interruptible(s, [&] { s.run_to(t); }); },
          py::arg("t"),
          "run_to(t)\n\nAdvance to t, keeping the exact states at the ends of the analysis "
          "window, so that summary() equals the CLI's summary.json for a run of duration t.")
      .def("run", &run_with_progress, py::arg("duration") = py::none(),
           py::arg("progress") = py::none(),
           "run(duration=None, progress=None) -> dict\n\n"
           "Run to `duration` seconds (default solver.duration) and return the summary: the dict "
           "of summary.json of `buoyscope simulate --duration duration` (mean power over the "
           "analysis window, energy, drift, amplitudes, wave power, capture width, the sea state "
           "of an irregular sea, energy balance). `progress(t, duration)` is called at every "
           "1 % of the run (and at the end). A too-short analysis window is reported as "
           "summary['window_warning'] and as a Python warning (UserWarning).")
      .def(
          "summary", [](const ui::Session& s) { return json_loads(s.summary_json()); },
          "summary() -> dict\n\nThe summary of the run so far (duration = time); exact after "
          "run()/run_to(), otherwise with the window ends interpolated between samples.")
      .def(
          "live_summary", [](const ui::Session& s, int n) { return live_dict(s.live_summary(n)); },
          py::arg("max_periods") = 5,
          "live_summary(max_periods=5) -> dict\n\nThe explorer's summary numbers over the last "
          "whole wave periods since the last change: t0, t1, periods, mean_power_w, "
          "drift_speed_m_s, capture_width_ratio, pitch_amplitude_rad, heave_amplitude_m, "
          "wave_power_per_metre_w_m.")
      .def(
          "timeseries", [](const ui::Session& s) { return timeseries(s.samples()); },
          "timeseries() -> dict\n\nThe recorded samples since the last reset as a dict of "
          "numpy arrays, one per column of timeseries.csv (Simulation.columns; units in "
          "buoyscope.columns()), plus 'markers' (n, count, 3) when tracers exist.")
      .def_property_readonly_static(
          "columns", [](py::object) { return columns(); },
          "Names of the time-series columns, in the order of timeseries.csv.")
      .def(
          "sample", [](const ui::Session& s) { return sample_dict(s.sample_now()); },
          "sample() -> dict\n\nThe current sample: every time-series column by name (x, y, z "
          "are the body origin's position) plus the vectors position, quaternion (w, x, y, z), "
          "euler (roll, pitch, yaw), velocity and angular_velocity (body frame).")
      .def(
          "state",
          [](const ui::Session& s) {
            const State st = s.state();
            py::dict d = sample_dict(s.sample_now());
            d["state_vector"] = vec_np(st.y.data(), static_cast<int>(st.y.size()));
            d["clutch"] = mode_str(st.mode);
            d["slip_dir"] = st.slip_dir;
            d["step"] = st.step;
            return d;
          },
          "state() -> dict\n\nsample() plus the solver state: state_vector (the packed "
          "internal vector: pose, velocities, pendulum, energy integrals, the hydro model's own "
          "state, tracers), clutch ('free', 'locked' or 'slipping'), slip_dir and step (the "
          "number of accepted steps).")
      .def(
          "incident_elevation",
          [](const ui::Session& s, const Doubles& x, const Doubles& y, std::optional<double> t) {
            if (x.size() != y.size())
              throw InputError("incident_elevation: x and y need the same number of points");
            py::array_t<double> out(x.size());
            double* o = out.mutable_data();
            const double tt = t.value_or(s.time());
            const Waves& w = s.model().waves;
            for (py::ssize_t i = 0; i < x.size(); ++i)
              o[i] = w.elevation(x.data()[i], y.data()[i], tt);
            return out;
          },
          py::arg("x"), py::arg("y"), py::arg("t") = py::none(),
          "incident_elevation(x, y, t=None) -> numpy.ndarray\n\nThe incident sea's elevation "
          "eta0 (m, ramp included) at the points (x, y) at time t (default sim.time): the field "
          "every hydro model, the renderer and the exports use.")
      .def_property_readonly(
          "changes",
          [](const ui::Session& s) {
            py::list out;
            for (const auto& c : s.changes()) {
              py::dict d;
              d["t"] = c.t;
              d["key"] = c.key;
              d["value"] = c.value;
              d["apply"] = ui::apply_name(c.apply);
              out.append(d);
            }
            return out;
          },
          "The changes applied so far: a list of dicts (t, key, value, apply).")
      .def("__repr__", [](const ui::Session& s) {
        return "<buoyscope.Simulation t=" + std::to_string(s.time()) + " s, " +
               std::to_string(s.samples().size()) + " samples>";
      });
  m.def(
      "columns",
      []() {
        py::list out;
        for (const auto& c : sample_columns()) {
          py::dict d;
          d["name"] = c.name;
          d["unit"] = c.unit;
          d["description"] = c.description;
          out.append(d);
        }
        return out;
      },
      "columns() -> list of dict\n\nThe time-series columns (name, unit, description): the "
      "table of timeseries.csv and its timeseries.columns.csv (physics/columns.hpp).");
}

}  // namespace bs::script
