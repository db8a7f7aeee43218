// The `buoyscope` Python module, split by area as MuJoCo splits its bindings: scenarios
// (scenario_bindings.cpp), simulations (simulation_bindings.cpp), the explorer panel, callbacks
// and keys (panel_bindings.cpp), sweeps (sweep_bindings.cpp) and rendering (render_bindings.cpp);
// conversions in convert.cpp.
// The same code is compiled into the app's embedded interpreter and into the importable extension
// module (build/python). Checked by tests/script/check_module.py against the CLI and independent
// recomputations.
#include "script/bindings.hpp"

#include <cctype>

#include "core/error.hpp"
#include "core/resources.hpp"
#include "core/version.hpp"
#include "registry.hpp"
#include "script/bindings.hpp"

namespace py = pybind11;

namespace bs::script {

Registry& registry() {
  // Never destroyed: it holds Python objects, which must not outlive the interpreter; they are
  // released by an atexit hook (extension module) or by Host's destructor (embedded).
  static Registry* r = new Registry;
  return *r;
}

const std::vector<std::string>& reserved_keys() {
  // The explorer's own keys (engine/explorer/window.cpp handle_key and its live-mode keys): a
  // script cannot take them, in either mode.
  static const std::vector<std::string> k = {"space", "r", "n", "h", "1", "2",     "3",
                                             "4",     "f", "i", "o", "m", "escape"};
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

void bind_buoyscope(py::module_& m) {
  m.doc() =
      "buoyscope: scenarios, simulations, panel declarations and rendering for the wave-energy "
      "buoy explorer (README 'Scripting').\n\n"
      "Scenario     all parameters of a run, validated against the parameter table\n"
      "Simulation   one run: step, advance_to, run (-> the summary dict), timeseries, render\n"
      "Panel        the explorer's controls (buoyscope.panel); on_frame, on_key, explorer(), "
      "quit()\n"
      "VideoWriter  MP4 writer; write_png, read_png, compare_images, camera_preset\n"
      "VtkSeries    frames for ParaView (VTK XML PolyData + run.pvd)\n"
      "parameters(), columns(), apply_mode(key), data_dir() (the shipped scenarios)\n\n"
      "Attributes:\n"
      "  __version__  the buoyscope version\n"
      "  __commit__   the git commit it was built from (-dirty: with uncommitted changes)\n"
      "  embedded     True inside `buoyscope script` / `explore --script` (the interpreter built "
      "into the program), False in the importable module\n"
      "  can_render   True when this build can render frames (OSMesa); False in a build without "
      "the renderer, where Simulation.render and VideoWriter are absent\n"
      "  InputError   raised for bad input (a ValueError); ModelError for a model that cannot go "
      "on (a RuntimeError)";
  m.attr("__version__") = BUOYSCOPE_VERSION;
  m.attr("__commit__") = provenance().commit;
  m.attr("__provenance__") = provenance_line();
  m.def("data_dir", &bs::resource_dir,
        "data_dir() -> str\n\nThe folder of buoyscope's shipped files (scenarios/, sweeps/, "
        "scripts/, databases/, shaders/) as the module finds it: BUOYSCOPE_DATA_DIR, else beside "
        "the module (a pip-installed package's share/buoyscope, the build tree's share/buoyscope). "
        "Raises InputError naming the places searched when there is none.");
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<ModelError> model_error(m, "ModelError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const ModelError& e) {
      PyErr_SetString(model_error.ptr(), e.what());
    }
  });
  bind_scenario(m);
  bind_simulation(m);
  bind_panel(m);
  bind_callbacks(m);
  bind_sweep(m);
  bind_export(m);
  py::module_::import("atexit").attr("register")(py::cpp_function([]() {
    registry().clear_callbacks();
    registry().explorer.reset();
  }));
  bind_render(m);
}

}  // namespace bs::script
