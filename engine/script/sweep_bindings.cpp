// The sweep part of the `buoyscope` module: Sweep (C++ bs::sweep::Sweep) reads a sweep file,
// lists its cases, gives a case's Scenario, runs one case in this process exactly as a worker of
// `buoyscope sweep` does, and loads the table (numpy structured array; pandas DataFrame).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <limits>

#include "core/error.hpp"
#include "script/bindings.hpp"
#include "script/convert.hpp"
#include "sweep/case_run.hpp"
#include "sweep/cases.hpp"
#include "sweep/table.hpp"

namespace py = pybind11;

namespace bs::script {

namespace {

using sweep::Sweep;

py::object value(const sweep::CaseValue& v) {
  if (v.numeric) return py::float_(v.number);
  return py::str(v.text);
}

py::list cases(const Sweep& sw) {
  py::list out;
  for (const auto& c : sw.cases()) {
    py::dict d;
    d["case"] = c.id;
    for (size_t k = 0; k < sw.keys().size(); ++k) d[py::str(sw.keys()[k])] = value(c.values[k]);
    if (c.replica >= 0) d["replica"] = c.replica;
    const sweep::CaseRecord r = sweep::read_case(sw, c);
    d["status"] = c.error.empty() ? sweep::status_name(r.status) : std::string("invalid");
    if (!c.error.empty())
      d["error"] = c.error;
    else if (r.status == sweep::Status::failed)
      d["error"] = r.error;
    out.append(d);
  }
  return out;
}

sweep::Table gather(const Sweep& sw) {
  std::vector<sweep::CaseRecord> records;
  for (const auto& c : sw.cases()) records.push_back(sweep::read_case(sw, c));
  return sweep::make_table(sw, records);
}

// The table as a numpy structured array: float64 for numeric columns (NaN where empty), str
// ('U') otherwise, one field per column in table order.
py::object structured(const sweep::Table& t) {
  py::module_ np = py::module_::import("numpy");
  py::list dtype, rows;
  for (const auto& c : t.columns) {
    if (c.numeric) {
      dtype.append(py::make_tuple(c.name, "f8"));
      continue;
    }
    size_t w = 1;
    for (const auto& s : c.text) w = std::max(w, py::str(s).attr("__len__")().cast<size_t>());
    dtype.append(py::make_tuple(c.name, "U" + std::to_string(w)));
  }
  for (size_t r = 0; r < t.rows; ++r) {
    py::list row;
    for (const auto& c : t.columns) {
      if (c.numeric)
        row.append(c.number[r]);
      else
        row.append(py::str(c.text[r]));
    }
    rows.append(py::tuple(row));
  }
  return np.attr("array")(rows, py::arg("dtype") = dtype);
}

}  // namespace

void bind_sweep(py::module_& m) {
  py::class_<Sweep>(m, "Sweep",
                    "A parameter sweep file (README 'Sweeps'): its cases, one case's run, the "
                    "table.")
      .def(py::init([](const std::string& path, const py::object& out) {
             const std::string dir =
                 out.is_none() ? sweep::default_out_dir(path) : py::str(out).cast<std::string>();
             return std::make_unique<Sweep>(sweep::SweepSpec::load_file(path), dir);
           }),
           py::arg("path"), py::arg("out") = py::none(),
           "Sweep(path, out=None): read a sweep file (errors raise InputError naming the line); "
           "out is the sweep's folder (default captures/sweeps/<name>), as `buoyscope sweep "
           "--out`.")
      .def_property_readonly("path", [](const Sweep& s) { return s.spec().path; })
      .def_property_readonly("out", &Sweep::out_dir)
      .def_property_readonly("base", [](const Sweep& s) { return s.spec().base; })
      .def_property_readonly("description", [](const Sweep& s) { return s.spec().description; })
      .def_property_readonly("keys", &Sweep::keys, "the axis and perturbed keys, in table order")
      .def(
          "__len__", [](const Sweep& s) { return s.cases().size(); }, "the number of cases")
      .def("cases", &cases,
           "one dict per case: case (id), the axis/perturbed values, replica, status (done, "
           "failed, pending, invalid) and error")
      .def(
          "scenario", [](const Sweep& s, const std::string& id) { return s.scenario(s.find(id)); },
          py::arg("case"), "the complete Scenario of a case (InputError when it is invalid)")
      .def(
          "case_dir", [](const Sweep& s, const std::string& id) { return s.case_dir(s.find(id)); },
          py::arg("case"), "the run folder of a case (OUT/cases/<id>)")
      .def(
          "run_case",
          [](const Sweep& s, const std::string& id, const std::string& format) {
            const sweep::CaseRecord r =
                sweep::run_case(s, s.find(id), run::parse_format(format, "format"));
            if (r.status == sweep::Status::failed) {
              if (r.exit_code == kExitInput) throw InputError(r.error);
              if (r.exit_code == kExitModel) throw ModelError(r.error);
              throw std::runtime_error(r.error);
            }
            return json_loads(r.summary);
          },
          py::arg("case"), py::arg("format") = "both",
          "run one case into its folder, in this process (the files and the completion marker of "
          "a `buoyscope sweep` worker; byte-identical to the worker's when OPENBLAS_NUM_THREADS=1 "
          "as in the workers); returns its summary dict; a failure is recorded in the case's "
          "failed.json and raised (InputError, ModelError)")
      .def(
          "table", [](const Sweep& s) { return structured(gather(s)); },
          "the table of the cases as they are in their folders (the columns of sweep.csv) as a "
          "numpy structured array")
      .def(
          "dataframe",
          [](const Sweep& s) {
            py::module_ pd;
            try {
              pd = py::module_::import("pandas");
            } catch (const py::error_already_set&) {
              throw py::import_error(
                  "Sweep.dataframe() needs pandas (Debian: python3-pandas); Sweep.table() gives "
                  "the same table as a numpy structured array");
            }
            return pd.attr("DataFrame")(structured(gather(s)));
          },
          "the table as a pandas DataFrame (needs pandas)")
      .def(
          "write_table",
          [](const Sweep& s) {
            sweep::write_table(s, gather(s));
            return s.out_dir() + "/sweep.csv";
          },
          "write OUT/sweep.csv and OUT/sweep.h5 from the case folders (as --gather); returns the "
          "CSV's path")
      .def("__repr__", [](const Sweep& s) {
        return "<buoyscope.Sweep " + s.spec().path + ": " + std::to_string(s.cases().size()) +
               " cases>";
      });
}

}  // namespace bs::script
