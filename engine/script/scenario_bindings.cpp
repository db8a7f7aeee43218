// The scenario part of the `buoyscope` module: Scenario (a parameter set validated against the one
// parameter table, C++ bs::Scenario), the table itself (parameters()) and the apply rules.
#include <pybind11/stl.h>

#include "core/error.hpp"
#include "script/bindings.hpp"
#include "script/convert.hpp"
#include "ui/session.hpp"

namespace py = pybind11;

namespace bs::script {

void bind_scenario(py::module_& m) {
  // ---- Scenario ----
  py::class_<Scenario>(m, "Scenario",
                       "All parameters of a run, validated against the parameter table.")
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
          py::arg("text"), py::arg("name") = "<string>")
      .def("__getitem__",
           [](const Scenario& p, const std::string& k) { return to_py(spec_of(p, k), p.value(k)); })
      .def("get",
           [](const Scenario& p, const std::string& k) { return to_py(spec_of(p, k), p.value(k)); })
      .def("__setitem__",
           [](Scenario& p, const std::string& k, const py::object& v) {
             p.set(k, from_py(spec_of(p, k), v), "script");
           })
      .def(
          "set",
          [](Scenario& p, const std::string& k, const py::object& v) -> Scenario& {
            p.set(k, from_py(spec_of(p, k), v), "script");
            return p;
          },
          py::return_value_policy::reference_internal)
      .def("override", &Scenario::apply_override, py::arg("assignment"),
           "Apply 'key=value' exactly as --set does.")
      .def("__contains__",
           [](const Scenario& p, const std::string& k) { return p.table().find(k) != nullptr; })
      .def(
          "keys",
          [](const Scenario& p, const std::string& prefix) {
            std::vector<std::string> out;
            for (const auto& s : p.table().all())
              if (s.key.rfind(prefix, 0) == 0) out.push_back(s.key);
            return out;
          },
          py::arg("prefix") = "")
      .def("spec", [](const Scenario& p, const std::string& k) { return spec_dict(spec_of(p, k)); })
      .def("origin",
           [](const Scenario& p, const std::string& k) {
             spec_of(p, k);
             return p.origin(k);
           })
      .def("to_toml", &Scenario::to_toml)
      .def("write", &Scenario::write_file, py::arg("path"))
      .def("copy", [](const Scenario& p) { return Scenario(p); })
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
      py::arg("prefix") = "", "The parameter table (key, kind, unit, default, range, help).");
  m.def(
      "apply_mode", [](const std::string& key) { return ui::apply_name(ui::apply_mode(key)); },
      py::arg("key"),
      "What changing a parameter does to a running simulation: 'live' (continues from the "
      "current state), 'reset' (restarts at t = 0) or 'view' (rendering only).");
}

}  // namespace bs::script
