// Export from Python: VtkSeries, the frames of a Simulation as VTK XML PolyData with the ParaView
// collection run.pvd (run/vtk_export.hpp), as `simulate --export vtk` writes them.
#include <pybind11/stl.h>

#include <optional>

#include "core/error.hpp"
#include "run/vtk_export.hpp"
#include "script/bindings.hpp"
#include "session/session.hpp"

namespace py = pybind11;

namespace bs::script {

void bind_export(py::module_& m) {
  py::class_<run::VtkSeries>(
      m, "VtkSeries",
      "VtkSeries(dir)\n\n"
      "Frames for ParaView: add(sim) writes the state as VTK XML PolyData files in dir (hull, "
      "wetted panels with pressure, pendulum, free surface with elevation and source strength, "
      "the free-surface source points of the weak-scatterer model) and close() (or the end of a "
      "with-block) writes dir/run.pvd, the collection with the times. The files are those of "
      "`buoyscope simulate --export vtk`.\n\n"
      "Example:\n"
      "    with buoyscope.VtkSeries('captures/run/vtk') as v:\n"
      "        for k in range(50):\n"
      "            v.add(sim, t=0.1 * k)")
      .def(
          py::init<std::string>(), py::arg("dir"),
          "VtkSeries(dir): frames go into the folder dir (created); the collection is dir/run.pvd.")
      .def(
          "add",
          [](run::VtkSeries& v, ui::Session& s, std::optional<double> t) {
            if (t && *t > s.time()) {
              py::gil_scoped_release nogil;
              s.advance_to(*t);
            }
            const double at = t.value_or(s.time());
            if ((!s.live() && at < s.time() - s.dt() * (1 + 1e-9)) || at < 0)
              throw InputError("VtkSeries.add(t=" + std::to_string(at) +
                               "): t is before the last solver step (t = " +
                               std::to_string(s.time()) + " s); frames go forward in time");
            return v.add(s.snapshot_at(at));
          },
          py::arg("sim"), py::arg("t") = py::none(),
          "add(sim, t=None) -> list of str\n\nWrite the frame at t (default sim.time; a later t "
          "advances the simulation first, the frame shows exactly t); returns the files.")
      .def("close", &run::VtkSeries::finish, "Write run.pvd (the collection of every frame).")
      .def_property_readonly("frames", &run::VtkSeries::frames, "Frames written so far.")
      .def_property_readonly("dir", &run::VtkSeries::dir, "The folder of the files.")
      .def(
          "__enter__", [](run::VtkSeries& v) -> run::VtkSeries& { return v; },
          "Enter: the series itself.")
      .def(
          "__exit__", [](run::VtkSeries& v, py::args) { v.finish(); }, "Exit: close().");
}

}  // namespace bs::script
