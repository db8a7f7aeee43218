// The `buoyscope` Python module: scenarios (the one parameter table and its validation),
// simulations (explorer sessions: step, run, state and time series as numpy arrays, summary),
// panel declarations, per-frame callbacks and keyboard shortcuts. The same code is compiled into
// the app's embedded interpreter and into the importable extension module (build/python).
// Checked by tests/script/check_module.py against the CLI and independent recomputations.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cctype>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "physics/analysis.hpp"
#include "registry.hpp"
#include "script/render_bindings.hpp"

namespace py = pybind11;

namespace bs::script {

Registry& registry() {
  // Never destroyed: it holds Python objects, which must not outlive the interpreter; they are
  // released by an atexit hook (extension module) or by Host's destructor (embedded).
  static Registry* r = new Registry;
  return *r;
}

const std::vector<std::string>& reserved_keys() {
  static const std::vector<std::string> k = {"space", "r", "n", "h", "1",
                                             "2",     "3", "4", "f", "escape"};
  return k;
}

std::string normalize_key(const std::string& key) {
  std::string k;
  for (char c : key) k += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (k.size() == 1 && (std::isalnum(static_cast<unsigned char>(k[0])))) return k;
  if (k == "space" || k == "escape") return k;
  if (k.size() >= 2 && k[0] == 'f') {
    const std::string n = k.substr(1);
    if (n.find_first_not_of("0123456789") == std::string::npos && n.size() <= 2) {
      const int v = std::stoi(n);
      if (v >= 1 && v <= 12) return k;
    }
  }
  throw InputError("key '" + key + "': use a letter, a digit or F1..F12");
}

namespace {

// ---- values -----------------------------------------------------------------------------

py::object to_py(const ParamSpec& s, const ParamValue& v) {
  switch (s.kind) {
    case ParamKind::Real:
    case ParamKind::Depth:
      return py::float_(std::get<double>(v));
    case ParamKind::Int:
      return py::int_(std::get<std::int64_t>(v));
    case ParamKind::Bool:
      return py::bool_(std::get<bool>(v));
    case ParamKind::Choice:
    case ParamKind::Text:
      return py::str(std::get<std::string>(v));
    case ParamKind::Vec:
      return py::cast(std::get<std::vector<double>>(v));
    case ParamKind::Mat3: {
      const auto& m = std::get<std::vector<double>>(v);
      py::list rows;
      for (int i = 0; i < 3; ++i) rows.append(py::make_tuple(m[3 * i], m[3 * i + 1], m[3 * i + 2]));
      return py::list(rows);
    }
  }
  return py::none();
}

bool is_number(const py::handle& o) {
  if (py::isinstance<py::bool_>(o)) return false;
  return py::isinstance<py::float_>(o) || py::isinstance<py::int_>(o) ||
         py::hasattr(o, "__float__");
}

std::vector<double> numbers(const py::handle& o, const std::string& what) {
  std::vector<double> out;
  if (py::isinstance<py::str>(o) || !py::hasattr(o, "__iter__"))
    throw InputError(what + " must be a list of numbers");
  for (auto item : o) {
    if (is_number(item)) {
      out.push_back(item.cast<double>());
    } else if (py::hasattr(item, "__iter__") && !py::isinstance<py::str>(item)) {
      for (auto x : item) {
        if (!is_number(x)) throw InputError(what + " must contain numbers only");
        out.push_back(x.cast<double>());
      }
    } else {
      throw InputError(what + " must contain numbers only");
    }
  }
  return out;
}

// Python value -> ParamValue for parameter `s` (type errors name the key and allowed values).
ParamValue from_py(const ParamSpec& s, const py::handle& o) {
  auto bad = [&]() {
    return InputError(s.key + " = " + std::string(py::repr(o)) + ": expected " + s.range_text());
  };
  switch (s.kind) {
    case ParamKind::Real:
      if (!is_number(o)) throw bad();
      return o.cast<double>();
    case ParamKind::Depth:
      if (py::isinstance<py::str>(o)) {
        if (o.cast<std::string>() == "infinite") return std::numeric_limits<double>::infinity();
        throw bad();
      }
      if (!is_number(o)) throw bad();
      return o.cast<double>();
    case ParamKind::Int: {
      if (py::isinstance<py::bool_>(o) || !py::isinstance<py::int_>(o)) {
        if (is_number(o)) {
          const double d = o.cast<double>();
          if (d == std::round(d)) return static_cast<std::int64_t>(d);
        }
        throw bad();
      }
      return o.cast<std::int64_t>();
    }
    case ParamKind::Bool:
      if (!py::isinstance<py::bool_>(o)) throw bad();
      return o.cast<bool>();
    case ParamKind::Choice:
    case ParamKind::Text:
      if (!py::isinstance<py::str>(o)) throw bad();
      return o.cast<std::string>();
    case ParamKind::Vec:
    case ParamKind::Mat3:
      return numbers(o, s.key);
  }
  throw bad();
}

const ParamSpec& spec_of(const ParamSet& p, const std::string& key) {
  p.value(key);  // throws "unknown parameter ... did you mean"
  return *p.table().find(key);
}

const char* kind_str(ParamKind k) {
  switch (k) {
    case ParamKind::Real:
      return "real";
    case ParamKind::Int:
      return "int";
    case ParamKind::Bool:
      return "bool";
    case ParamKind::Choice:
      return "choice";
    case ParamKind::Text:
      return "text";
    case ParamKind::Vec:
      return "vec";
    case ParamKind::Mat3:
      return "mat3";
    case ParamKind::Depth:
      return "depth";
  }
  return "?";
}

py::dict spec_dict(const ParamSpec& s) {
  py::dict d;
  d["key"] = s.key;
  d["kind"] = kind_str(s.kind);
  d["unit"] = s.unit;
  d["default"] = to_py(s, s.def);
  if (s.kind == ParamKind::Real || s.kind == ParamKind::Int || s.kind == ParamKind::Vec ||
      s.kind == ParamKind::Mat3 || s.kind == ParamKind::Depth) {
    d["min"] = s.min;
    d["max"] = s.max;
  }
  if (s.kind == ParamKind::Choice) d["choices"] = s.choices;
  d["help"] = s.help;
  d["range"] = s.range_text();
  return d;
}

ParamSet load(const std::string& path, const std::vector<std::string>& sets) {
  ParamSet p = ParamSet::load_file(path);
  for (const auto& s : sets) p.apply_override(s);
  return p;
}

// ---- samples as numpy ----------------------------------------------------------------------

const std::vector<std::string>& columns() {
  static const std::vector<std::string> c = {"t",
                                             "x",
                                             "y",
                                             "z",
                                             "qw",
                                             "qx",
                                             "qy",
                                             "qz",
                                             "roll",
                                             "pitch",
                                             "yaw",
                                             "u",
                                             "v",
                                             "w",
                                             "p",
                                             "q",
                                             "r",
                                             "eta7",
                                             "eta7_dot",
                                             "pto_torque",
                                             "pto_power",
                                             "energy_absorbed",
                                             "wave_elevation",
                                             "work_external",
                                             "work_hydro",
                                             "work_damping"};
  return c;
}

void row(const Sample& s, double* o) {
  const double v[] = {
      s.t,           s.position.x(),    s.position.y(),   s.position.z(),  s.q.w(),
      s.q.x(),       s.q.y(),           s.q.z(),          s.euler.x(),     s.euler.y(),
      s.euler.z(),   s.v.x(),           s.v.y(),          s.v.z(),         s.w.x(),
      s.w.y(),       s.w.z(),           s.eta7,           s.eta7_dot,      s.pto_torque,
      s.pto_power,   s.energy_absorbed, s.wave_elevation, s.work_external, s.work_hydro,
      s.work_damping};
  std::copy(std::begin(v), std::end(v), o);
}

py::dict timeseries(const std::vector<Sample>& samples) {
  const auto& cols = columns();
  const size_t n = samples.size(), m = cols.size();
  std::vector<double> buf(n * m);
  for (size_t i = 0; i < n; ++i) row(samples[i], &buf[i * m]);
  py::dict d;
  for (size_t j = 0; j < m; ++j) {
    py::array_t<double> a(static_cast<py::ssize_t>(n));
    auto r = a.mutable_unchecked<1>();
    for (size_t i = 0; i < n; ++i) r(static_cast<py::ssize_t>(i)) = buf[i * m + j];
    d[py::str(cols[j])] = a;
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
  std::vector<double> r(columns().size());
  row(s, r.data());
  for (size_t j = 0; j < r.size(); ++j) d[py::str(columns()[j])] = r[j];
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

py::object json_loads(const std::string& s) {
  return py::module_::import("json").attr("loads")(s);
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

// ---- panel -------------------------------------------------------------------------------

const char* control_type_str(ui::ControlType t) {
  switch (t) {
    case ui::ControlType::Slider:
      return "slider";
    case ui::ControlType::Checkbox:
      return "checkbox";
    case ui::ControlType::Combo:
      return "combo";
  }
  return "?";
}

// Display value for a control: sliders show parameter * scale.
py::object display_value(const ui::Control& c, const ParamValue& v) {
  if (c.type == ui::ControlType::Slider) {
    if (const auto* i = std::get_if<std::int64_t>(&v)) return py::int_(*i);
    return py::float_(c.to_display(std::get<double>(v)));
  }
  if (c.type == ui::ControlType::Checkbox) return py::bool_(std::get<bool>(v));
  return py::str(std::get<std::string>(v));
}

ParamValue display_from_py(const ui::Control& c, const py::handle& o) {
  const std::string who = std::string("panel ") + control_type_str(c.type) + " '" + c.param + "'";
  if (c.type == ui::ControlType::Slider) {
    if (!is_number(o))
      throw InputError(who + ": expects a number, got " + std::string(py::repr(o)));
    if (py::isinstance<py::int_>(o)) return o.cast<std::int64_t>();
    return o.cast<double>();
  }
  if (c.type == ui::ControlType::Checkbox) {
    if (!py::isinstance<py::bool_>(o)) throw InputError(who + ": expects True or False");
    return o.cast<bool>();
  }
  if (!py::isinstance<py::str>(o)) throw InputError(who + ": expects a string");
  return o.cast<std::string>();
}

ui::ControlOptions options(const std::string& label, const std::string& unit,
                           std::optional<double> mn, std::optional<double> mx,
                           std::optional<double> step, const std::string& help) {
  ui::ControlOptions o;
  o.label = label;
  o.unit = unit;
  o.min = mn;
  o.max = mx;
  o.step = step;
  o.help = help;
  return o;
}

py::dict control_dict(const ui::Control& c) {
  py::dict d;
  d["type"] = control_type_str(c.type);
  d["param"] = c.param;
  d["label"] = c.label;
  d["section"] = c.section;
  d["help"] = c.help;
  if (c.type == ui::ControlType::Slider) {
    d["unit"] = c.unit;
    d["min"] = c.min;
    d["max"] = c.max;
    d["step"] = c.step;
    d["scale"] = c.scale;
  }
  if (c.type == ui::ControlType::Combo) d["choices"] = c.choices;
  d["value"] = c.initial ? display_value(c, *c.initial) : py::none();
  return d;
}

using SessionPtr = std::shared_ptr<ui::Session>;
using PanelPtr = std::shared_ptr<ui::Panel>;

SessionPtr make_session(const py::object& scenario, const std::vector<std::string>& sets) {
  if (py::isinstance<ParamSet>(scenario)) {
    ParamSet p = scenario.cast<ParamSet>();
    for (const auto& s : sets) p.apply_override(s);
    return std::make_shared<ui::Session>(std::move(p), "scenario");
  }
  if (scenario.is_none()) {
    ParamSet p;
    for (const auto& s : sets) p.apply_override(s);
    return std::make_shared<ui::Session>(std::move(p), "defaults");
  }
  const std::string path = py::str(scenario);
  return std::make_shared<ui::Session>(load(path, sets), path);
}

}  // namespace

void bind_buoyscope(py::module_& m) {
  m.doc() =
      "buoyscope: scenarios, simulations, panel declarations and rendering for the wave-energy "
      "buoy explorer (see README 'Scripting').";
  m.attr("__version__") = "0.1.0";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    }
  });

  // ---- Scenario ----
  py::class_<ParamSet>(m, "Scenario",
                       "All parameters of a run, validated against the parameter table.")
      .def(py::init([](const py::object& path, const std::vector<std::string>& sets) {
             if (path.is_none()) {
               ParamSet p;
               for (const auto& s : sets) p.apply_override(s);
               return p;
             }
             return load(py::str(path), sets);
           }),
           py::arg("path") = py::none(), py::arg("set") = std::vector<std::string>{},
           "Scenario(path=None, set=[]): load a TOML scenario (defaults when None) and apply "
           "'key=value' overrides in --set syntax.")
      .def_static(
          "from_toml",
          [](const std::string& text, const std::string& name) {
            return ParamSet::load_string(text, name);
          },
          py::arg("text"), py::arg("name") = "<string>")
      .def("__getitem__",
           [](const ParamSet& p, const std::string& k) { return to_py(spec_of(p, k), p.value(k)); })
      .def("get",
           [](const ParamSet& p, const std::string& k) { return to_py(spec_of(p, k), p.value(k)); })
      .def("__setitem__",
           [](ParamSet& p, const std::string& k, const py::object& v) {
             p.set(k, from_py(spec_of(p, k), v), "script");
           })
      .def(
          "set",
          [](ParamSet& p, const std::string& k, const py::object& v) -> ParamSet& {
            p.set(k, from_py(spec_of(p, k), v), "script");
            return p;
          },
          py::return_value_policy::reference_internal)
      .def("override", &ParamSet::apply_override, py::arg("assignment"),
           "Apply 'key=value' exactly as --set does.")
      .def("__contains__",
           [](const ParamSet& p, const std::string& k) { return p.table().find(k) != nullptr; })
      .def(
          "keys",
          [](const ParamSet& p, const std::string& prefix) {
            std::vector<std::string> out;
            for (const auto& s : p.table().all())
              if (s.key.rfind(prefix, 0) == 0) out.push_back(s.key);
            return out;
          },
          py::arg("prefix") = "")
      .def("spec", [](const ParamSet& p, const std::string& k) { return spec_dict(spec_of(p, k)); })
      .def("origin",
           [](const ParamSet& p, const std::string& k) {
             spec_of(p, k);
             return p.origin(k);
           })
      .def("to_toml", &ParamSet::to_toml)
      .def("write", &ParamSet::write_file, py::arg("path"))
      .def("copy", [](const ParamSet& p) { return ParamSet(p); })
      .def("__repr__", [](const ParamSet& p) {
        int changed = 0;
        for (const auto& s : p.table().all()) changed += p.is_default(s.key) ? 0 : 1;
        return "<buoyscope.Scenario: " + std::to_string(changed) + " non-default values>";
      });

  m.def(
      "parameters",
      [](const std::string& prefix) {
        py::list out;
        for (const auto& s : ParamTable::global().all())
          if (s.key.rfind(prefix, 0) == 0) out.append(spec_dict(s));
        return out;
      },
      py::arg("prefix") = "", "The parameter table (key, kind, unit, default, range, help).");
  m.def(
      "apply_mode", [](const std::string& key) { return ui::apply_name(ui::apply_mode(key)); },
      py::arg("key"),
      "What changing a parameter does to a running simulation: 'live' (continues from the "
      "current state), 'reset' (restarts at t = 0) or 'view' (rendering only).");

  // ---- Simulation ----
  py::class_<ui::Session, SessionPtr>(
      m, "Simulation",
      "A run: parameters + immutable model + state. set() applies a change with its rule "
      "(live / reset / view, see apply_mode).")
      .def(py::init(&make_session), py::arg("scenario") = py::none(),
           py::arg("set") = std::vector<std::string>{},
           "Simulation(scenario=None, set=[]): scenario is a Scenario, a TOML path or None.")
      .def_property_readonly("params", [](const ui::Session& s) { return ParamSet(s.params()); })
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

  // ---- Panel ----
  py::class_<ui::Panel, PanelPtr>(
      m, "Panel",
      "Controls bound to named parameters, in sections. buoyscope.panel is the one the "
      "explorer shows; without any control the explorer shows default_panel().")
      .def(py::init([]() { return std::make_shared<ui::Panel>(); }))
      .def(
          "section",
          [](ui::Panel& p, const std::string& name) -> ui::Panel& {
            p.section(name);
            return p;
          },
          py::arg("name"), py::return_value_policy::reference_internal,
          "Start a section; following controls go into it.")
      .def(
          "slider",
          [](ui::Panel& p, const std::string& param, const std::string& label,
             const std::string& unit, std::optional<double> mn, std::optional<double> mx,
             std::optional<double> step, const py::object& value, const std::string& help) {
            auto o = options(label, unit, mn, mx, step, help);
            if (!value.is_none()) {
              if (!is_number(value))
                throw InputError("panel slider '" + param + "': value must be a number");
              o.initial = value.cast<double>();
            }
            return control_dict(p.slider(param, o));
          },
          py::arg("param"), py::arg("label") = "", py::arg("unit") = "",
          py::arg("min") = py::none(), py::arg("max") = py::none(), py::arg("step") = py::none(),
          py::arg("value") = py::none(), py::arg("help") = "",
          "Slider for a real or integer parameter; min/max/step/value in the display unit.")
      .def(
          "checkbox",
          [](ui::Panel& p, const std::string& param, const std::string& label,
             const py::object& value, const std::string& help) {
            ui::ControlOptions o;
            o.label = label;
            o.help = help;
            if (!value.is_none()) {
              if (!py::isinstance<py::bool_>(value))
                throw InputError("panel checkbox '" + param + "': value must be True or False");
              o.initial = value.cast<bool>();
            }
            return control_dict(p.checkbox(param, o));
          },
          py::arg("param"), py::arg("label") = "", py::arg("value") = py::none(),
          py::arg("help") = "")
      .def(
          "combo",
          [](ui::Panel& p, const std::string& param, const std::string& label,
             const std::vector<std::string>& choices, const py::object& value,
             const std::string& help) {
            ui::ControlOptions o;
            o.label = label;
            o.help = help;
            o.choices = choices;
            if (!value.is_none()) {
              if (!py::isinstance<py::str>(value))
                throw InputError("panel combo '" + param + "': value must be a string");
              o.initial = value.cast<std::string>();
            }
            return control_dict(p.combo(param, o));
          },
          py::arg("param"), py::arg("label") = "", py::arg("choices") = std::vector<std::string>{},
          py::arg("value") = py::none(), py::arg("help") = "")
      .def("controls",
           [](const ui::Panel& p) {
             py::list out;
             for (const auto& c : p.controls()) out.append(control_dict(c));
             return out;
           })
      .def("sections", &ui::Panel::sections)
      .def("clear", &ui::Panel::clear)
      .def("__len__", [](const ui::Panel& p) { return p.controls().size(); })
      .def(
          "set",
          [](const ui::Panel& p, ui::Session& s, const std::string& param, const py::object& v) {
            const ui::Control* c = p.find(param);
            if (!c) throw InputError("panel: no control for parameter '" + param + "'");
            return ui::apply_name(
                s.set(param, p.value_for(param, display_from_py(*c, v)), "panel"));
          },
          py::arg("sim"), py::arg("param"), py::arg("value"),
          "Set a parameter through its control, as moving it in the window does (value in the "
          "control's display unit, checked against its range); returns the apply rule.")
      .def(
          "get",
          [](const ui::Panel& p, const ui::Session& s, const std::string& param) {
            const ui::Control* c = p.find(param);
            if (!c) throw InputError("panel: no control for parameter '" + param + "'");
            return display_value(*c, s.params().value(param));
          },
          py::arg("sim"), py::arg("param"))
      .def(
          "apply",
          [](const ui::Panel& p, ui::Session& s) {
            for (const auto& c : p.controls())
              if (c.initial) s.set(c.param, *c.initial, "panel initial value");
          },
          py::arg("sim"), "Apply every control's initial value (as the explorer does at start).");
  m.def(
      "default_panel", []() { return std::make_shared<ui::Panel>(ui::Panel::default_panel()); },
      "The panel the explorer shows when the script declares no control.");
  m.attr("panel") = registry().panel;

  // ---- callbacks ----
  m.def(
      "on_frame",
      [](py::function fn) {
        registry().frame_callbacks.push_back(fn);
        return fn;
      },
      py::arg("fn"),
      "Register fn(sim) to be called once per displayed explorer frame (usable as a decorator).");
  m.def(
      "on_key",
      [](const std::string& key, py::object fn, const std::string& help) -> py::object {
        const std::string k = normalize_key(key);
        for (const auto& r : reserved_keys())
          if (r == k) throw InputError("key '" + key + "' is used by the explorer itself");
        auto add = [k, help](py::function f) {
          for (auto& b : registry().keys)
            if (b.key == k) throw InputError("key '" + k + "' is already bound by the script");
          registry().keys.push_back({k, f, help});
          return f;
        };
        if (fn.is_none()) return py::cpp_function(add);
        return add(fn.cast<py::function>());
      },
      py::arg("key"), py::arg("fn") = py::none(), py::arg("help") = "",
      "Bind a key in the explorer to fn(sim): on_key('p', fn) or @on_key('p').");
  m.def("explorer", []() -> py::object {
    if (!registry().explorer) return py::none();
    return py::cast(registry().explorer);
  });
  m.def("reserved_keys", &reserved_keys);
  py::module_::import("atexit").attr("register")(py::cpp_function([]() {
    registry().clear_callbacks();
    registry().explorer.reset();
  }));
  bind_render(m);
}

}  // namespace bs::script
