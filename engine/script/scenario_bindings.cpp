// The scenario part of the `buoyscope` module: Scenario (a parameter set validated against the one
// parameter table, C++ bs::Scenario), the table itself (parameters()) and the apply rules.
#include <pybind11/stl.h>

#include "core/error.hpp"
#include "script/bindings.hpp"
#include "script/convert.hpp"
#include "session/session.hpp"

namespace py = pybind11;

namespace bs::script {

void bind_scenario(py::module_& m) {
  // ---- Scenario ----
  py::class_<Scenario>(
      m, "Scenario",
      "Scenario(path=None, set=[])\n\n"
      "All parameters of a run (C++ bs::Scenario): every key of the parameter table has a value, "
      "validated against its declaration (kind, unit, range or choices) exactly as scenario files "
      "and --set are. Index it like a dict: sc['waves.frequency_hz'] = 0.8. A bad value raises "
      "buoyscope.InputError (a ValueError) with the CLI's message.\n\n"
      "Example:\n"
      "    sc = buoyscope.Scenario('assets/scenarios/default.toml', set=['pto.torque=0.12'])\n"
      "    sc['waves.type'] = 'jonswap'; sc['waves.hs'] = 0.06\n"
      "    sim = buoyscope.Simulation(sc)")
      .def(py::init([](const py::object& path, const std::vector<std::string>& sets) {
             if (path.is_none()) {
               Scenario p;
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
            return Scenario::load_string(text, name);
          },
          py::arg("text"), py::arg("name") = "<string>",
          "from_toml(text, name='<string>') -> Scenario\n\nA scenario from TOML text (name is "
          "used in messages).")
      .def(
          "__getitem__",
          [](const Scenario& p, const std::string& k) { return to_py(spec_of(p, k), p.value(k)); },
          "sc[key]: the value of a parameter (unknown keys raise InputError with 'did you mean').")
      .def(
          "get",
          [](const Scenario& p, const std::string& k) { return to_py(spec_of(p, k), p.value(k)); },
          py::arg("key"), "get(key)\n\nThe value of a parameter (as sc[key]).")
      .def(
          "__setitem__",
          [](Scenario& p, const std::string& k, const py::object& v) {
            p.set(k, from_py(spec_of(p, k), v), "script");
          },
          "sc[key] = value: set a parameter (validated; InputError names the allowed range).")
      .def(
          "set",
          [](Scenario& p, const std::string& k, const py::object& v) -> Scenario& {
            p.set(k, from_py(spec_of(p, k), v), "script");
            return p;
          },
          py::arg("key"), py::arg("value"), py::return_value_policy::reference_internal,
          "set(key, value) -> Scenario\n\nSet a parameter and return the scenario (chainable).")
      .def("override", &Scenario::apply_override, py::arg("assignment"),
           "override('key=value')\n\nApply an assignment exactly as --set does (TOML value "
           "syntax; bare words for string parameters).")
      .def(
          "__contains__",
          [](const Scenario& p, const std::string& k) { return p.table().find(k) != nullptr; },
          "key in sc: whether the parameter table declares key.")
      .def(
          "keys",
          [](const Scenario& p, const std::string& prefix) {
            std::vector<std::string> out;
            for (const auto& s : p.table().all())
              if (s.key.rfind(prefix, 0) == 0) out.push_back(s.key);
            return out;
          },
          py::arg("prefix") = "",
          "keys(prefix='') -> list of str\n\nThe declared keys starting with prefix.")
      .def(
          "spec", [](const Scenario& p, const std::string& k) { return spec_dict(spec_of(p, k)); },
          py::arg("key"),
          "spec(key) -> dict\n\nThe declaration of a parameter: key, kind, unit, default, "
          "min/max or choices, help and the allowed range as text.")
      .def(
          "origin",
          [](const Scenario& p, const std::string& k) {
            spec_of(p, k);
            return p.origin(k);
          },
          py::arg("key"),
          "origin(key) -> str\n\nWhere the value came from: 'default', the file and line, the "
          "--set text or 'script'.")
      .def("to_toml", &Scenario::to_toml, py::arg("with_help") = true,
           "to_toml(with_help=True) -> str\n\nEvery value as a TOML document (with units and "
           "help as comments) that loads back exactly: the scenario.resolved.toml of a run. "
           "with_help=False: the values alone (what identifies a finished sweep case; a stamp "
           "that should not change when only a help text does).")
      .def("write", &Scenario::write_file, py::arg("path"),
           "write(path)\n\nWrite to_toml() to path (atomically).")
      .def(
          "copy", [](const Scenario& p) { return Scenario(p); },
          "copy() -> Scenario\n\nAn independent copy.")
      .def("__repr__", [](const Scenario& p) {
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
      py::arg("prefix") = "",
      "parameters(prefix='') -> list of dict\n\nThe parameter table: one dict per declared "
      "parameter whose key starts with prefix (key, kind, unit, default, min/max or choices, "
      "help, range).");
  m.def(
      "apply_mode", [](const std::string& key) { return ui::apply_name(ui::apply_mode(key)); },
      py::arg("key"),
      "apply_mode(key) -> str\n\nWhat changing a parameter does to a running simulation: "
      "'live' (continues from the current state), 'reset' (restarts at t = 0) or 'view' "
      "(rendering only).");
}

}  // namespace bs::script
