// The simulation part of the `buoyscope` module: Simulation (C++ bs::ui::Session: parameters +
// immutable model + running bs::Simulation + recorded samples, changed through the apply rules),
// its time series as numpy arrays (the columns of physics/columns.hpp), samples, state, summaries.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/error.hpp"
#include "physics/analysis.hpp"
#include "physics/columns.hpp"
#include "script/bindings.hpp"
#include "script/convert.hpp"
#include "ui/session.hpp"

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

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<ui::Session, SessionPtr>(
      m, "Simulation",
      "A run: parameters + immutable model + state + recorded samples (the explorer's session, "
      "C++ bs::ui::Session). set() applies a change with its rule (live / reset / view, see "
      "apply_mode).")
      .def(py::init(&make_session), py::arg("scenario") = py::none(),
           py::arg("set") = std::vector<std::string>{},
           "Simulation(scenario=None, set=[]): scenario is a Scenario, a TOML path or None.")
      .def_property_readonly("params", [](const ui::Session& s) { return Scenario(s.params()); })
      .def_property_readonly("time", &ui::Session::time)
      .def_property_readonly("dt", [](const ui::Session& s) { return s.sim().dt(); })
      .def_property_readonly("generation", &ui::Session::generation)
      .def_property_readonly("duration", [](const ui::Session& s) { return s.model().duration; })
      .def_property_readonly("output_rate",
                             [](const ui::Session& s) { return s.model().output_rate; })
      .def(
          "set",
          [](ui::Session& s, const std::string& k, const py::object& v) {
            return ui::apply_name(s.set(k, from_py(spec_of(s.params(), k), v), "script"));
          },
          py::arg("key"), py::arg("value"))
      .def(
          "override",
          [](ui::Session& s, const std::string& a) { return ui::apply_name(s.apply_override(a)); },
          py::arg("assignment"))
      .def("get",
           [](const ui::Session& s, const std::string& k) {
             return to_py(spec_of(s.params(), k), s.params().value(k));
           })
      .def("reset", &ui::Session::reset)
      .def("step", &ui::Session::step, py::arg("n") = 1, py::call_guard<py::gil_scoped_release>())
      .def("advance_to", &ui::Session::advance_to, py::arg("t"),
           py::call_guard<py::gil_scoped_release>(),
           "Advance to time t (samples at exact multiples of 1/output.rate_hz are recorded).")
      .def("run_to", &ui::Session::run_to, py::arg("t"), py::call_guard<py::gil_scoped_release>(),
           "Advance to t, keeping the exact analysis-window states so summary() equals the CLI's "
           "summary.json for a run of duration t.")
      .def(
          "run",
          [](ui::Session& s, std::optional<double> duration) {
            {
              py::gil_scoped_release nogil;
              s.run_to(duration.value_or(s.model().duration));
            }
            return json_loads(s.summary_json());
          },
          py::arg("duration") = py::none(),
          "Run to `duration` (default solver.duration) and return the summary dict.")
      .def("summary", [](const ui::Session& s) { return json_loads(s.summary_json()); })
      .def(
          "live_summary", [](const ui::Session& s, int n) { return live_dict(s.live_summary(n)); },
          py::arg("max_periods") = 5)
      .def(
          "timeseries", [](const ui::Session& s) { return timeseries(s.samples()); },
          "Recorded samples since the last reset as a dict of numpy arrays (columns of "
          "timeseries.csv plus work_*; 'markers' (n, count, 3) when tracers exist).")
      .def_property_readonly_static("columns", [](py::object) { return columns(); })
      .def("sample", [](const ui::Session& s) { return sample_dict(s.sample_now()); })
      .def("state",
           [](const ui::Session& s) {
             const State& st = s.sim().state();
             py::dict d = sample_dict(s.sample_now());
             d["y"] = vec_np(st.y.data(), static_cast<int>(st.y.size()));
             d["clutch"] = mode_str(st.mode);
             d["slip_dir"] = st.slip_dir;
             d["step"] = st.step;
             return d;
           })
      .def_property_readonly("changes",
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
                             })
      .def("__repr__", [](const ui::Session& s) {
        return "<buoyscope.Simulation t=" + std::to_string(s.time()) + " s, " +
               std::to_string(s.samples().size()) + " samples>";
      });
}

}  // namespace bs::script
