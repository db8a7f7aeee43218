// The explorer part of the `buoyscope` module: Panel declarations (controls bound to parameters,
// checked against their declarations), the default panel, per-frame callbacks, key bindings and
// the explorer's own simulation.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "core/error.hpp"
#include "script/bindings.hpp"
#include "script/convert.hpp"
#include "script/registry.hpp"
#include "session/panel.hpp"
#include "session/session.hpp"

namespace py = pybind11;

namespace bs::script {

namespace {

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

}  // namespace

void bind_panel(py::module_& m) {
  using PanelPtr = std::shared_ptr<ui::Panel>;
  // ---- Panel ----
  py::class_<ui::Panel, PanelPtr>(
      m, "Panel",
      "Controls bound to named parameters, in sections. buoyscope.panel is the one the "
      "explorer shows; without any control the explorer shows default_panel().")
      .def(py::init([]() { return std::make_shared<ui::Panel>(); }),
           "Panel()\n\nAn empty panel (buoyscope.panel is the explorer's).")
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
          "slider(param, label='', unit='', min=None, max=None, step=None, value=None, help='') "
          "-> dict\n\nA slider for a real or integer parameter; min/max/step/value in the "
          "display unit (the parameter's unit or a known conversion: rad->deg, m->cm/mm, kg->g, "
          "rad/s->deg/s/rpm, s->ms); value is applied at start. Returns the control as a dict.")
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
          py::arg("help") = "",
          "checkbox(param, label='', value=None, help='') -> dict\n\nA checkbox for a true/false "
          "parameter.")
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
          py::arg("value") = py::none(), py::arg("help") = "",
          "combo(param, label='', choices=[], value=None, help='') -> dict\n\nA drop-down for a "
          "parameter with choices (all of them, or the listed subset).")
      .def(
          "controls",
          [](const ui::Panel& p) {
            py::list out;
            for (const auto& c : p.controls()) out.append(control_dict(c));
            return out;
          },
          "controls() -> list of dict\n\nThe declared controls in order.")
      .def("sections", &ui::Panel::sections, "sections() -> list of str\n\nThe section names.")
      .def("clear", &ui::Panel::clear, "Remove every control and section.")
      .def(
          "__len__", [](const ui::Panel& p) { return p.controls().size(); }, "Number of controls.")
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
          py::arg("sim"), py::arg("param"),
          "get(sim, param)\n\nThe parameter's current value in the control's display unit.")
      .def(
          "apply",
          [](const ui::Panel& p, ui::Session& s) {
            for (const auto& c : p.controls())
              if (c.initial) s.set(c.param, *c.initial, "panel initial value");
          },
          py::arg("sim"), "Apply every control's initial value (as the explorer does at start).");
  m.def(
      "default_panel", []() { return std::make_shared<ui::Panel>(ui::Panel::default_panel()); },
      "default_panel() -> Panel\n\nThe panel the explorer shows when the script declares no "
      "control (assets/scripts/panel_default.py writes it out).");
  m.attr("panel") = registry().panel;
}

void bind_callbacks(py::module_& m) {
  // ---- callbacks ----
  m.def(
      "on_frame",
      [](py::function fn) {
        registry().frame_callbacks.push_back(fn);
        return fn;
      },
      py::arg("fn"),
      "on_frame(fn) -> fn\n\nRegister fn(sim) to be called once per displayed explorer frame "
      "(usable as a decorator). An exception prints its traceback and removes the callback; "
      "sys.exit(code) (or buoyscope.quit(code)) inside it closes the explorer with that exit "
      "code. Headless (buoyscope script) callbacks are registered but never called.");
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
      "on_key(key, fn=None, help='')\n\nBind a key in the explorer to fn(sim): "
      "on_key('p', fn) or @on_key('p'); a letter, digit or F1..F12 not in reserved_keys(). "
      "sys.exit(code) inside fn closes the explorer, as in on_frame.");
  py::class_<ui::ReplayControl, std::shared_ptr<ui::ReplayControl>>(
      m, "RecordedExplorer",
      "The recorded-run explorer (`buoyscope explore RUN_DIR ... --script FILE.py`): its "
      "timeline, layout and the runs drawn; buoyscope.explorer() returns it. Changes show in the "
      "next frame.")
      .def_property_readonly(
          "runs", [](const ui::ReplayControl& r) { return r.names; },
          "The run folders' names, in the order given on the command line.")
      .def_property_readonly(
          "dirs", [](const ui::ReplayControl& r) { return r.dirs; }, "The run folders.")
      .def_property(
          "time", [](const ui::ReplayControl& r) { return r.tl().time(); },
          [](ui::ReplayControl& r, double t) { r.tl().seek(t); },
          "The timeline's time (s); setting it seeks (snapped to a recorded frame).")
      .def_property_readonly(
          "end", [](const ui::ReplayControl& r) { return r.tl().end(); },
          "Time of the last recorded frame (s).")
      .def_property_readonly(
          "playing", [](const ui::ReplayControl& r) { return r.tl().playing(); },
          "Whether the timeline plays.")
      .def(
          "play", [](ui::ReplayControl& r) { r.tl().play(); }, "Play (from the start at the end).")
      .def(
          "pause", [](ui::ReplayControl& r) { r.tl().pause(); }, "Pause.")
      .def_property(
          "speed", [](const ui::ReplayControl& r) { return r.tl().speed(); },
          [](ui::ReplayControl& r, double s) { r.tl().set_speed(s); },
          "Playback speed, 0.1 to 10 (clamped).")
      .def_property(
          "overlay", [](const ui::ReplayControl& r) { return r.overlay; },
          [](ui::ReplayControl& r, bool o) { r.overlay = o; },
          "True: the runs drawn share one scene, each hull and pendulum in its run's colour; "
          "False: side by side.")
      .def(
          "open",
          [](ui::ReplayControl& r, const std::string& dir) {
            if (!r.open) throw InputError("explorer.open: the explorer has closed");
            r.open(dir);
          },
          py::arg("dir"),
          "open(dir)\n\nOpen one more recorded run (1 to 4 in all), drawn at once; InputError "
          "(nothing changed) for a folder that is not a recorded run or cannot be shown with "
          "the others (another render.fps).")
      .def_property("shown", &ui::ReplayControl::shown_runs, &ui::ReplayControl::show,
                    "Indices (into runs) of the runs drawn, side by side or overlaid, e.g. "
                    "[0, 2]; at least one.");
  m.def(
      "explorer", []() { return registry().explorer_object(); },
      "explorer() -> Simulation, RecordedExplorer or None\n\nUnder `buoyscope explore SCENARIO "
      "--script` the window's simulation (explorer().set('render.camera.preset', 'side') moves "
      "the window's camera); under `buoyscope explore RUN_DIR ... --script` the recorded-run "
      "explorer (time, play/pause, speed, overlay, shown); None headless.");
  m.def("reserved_keys", &reserved_keys,
        "reserved_keys() -> list of str\n\nKeys the explorer uses itself (not bindable).");
  m.def(
      "quit",
      [](int code) {
        PyErr_SetObject(PyExc_SystemExit, py::int_(code).ptr());
        throw py::error_already_set();
      },
      py::arg("code") = 0,
      "quit(code=0)\n\nRaise SystemExit(code): in an explorer callback this closes the window "
      "and the explorer exits with code; in a script it ends the script.");
}

}  // namespace bs::script
