// The areas of the `buoyscope` module (one file each), called by bind_buoyscope (registry.hpp).
#pragma once

#include <pybind11/pybind11.h>

namespace bs::script {

void bind_scenario(pybind11::module_& m);    // scenario_bindings.cpp
void bind_simulation(pybind11::module_& m);  // simulation_bindings.cpp
void bind_panel(pybind11::module_& m);       // panel_bindings.cpp
void bind_callbacks(pybind11::module_& m);   // panel_bindings.cpp
void bind_render(pybind11::module_& m);      // render_bindings.cpp or render_bindings_none.cpp
void bind_sweep(pybind11::module_& m);       // sweep_bindings.cpp
void bind_export(pybind11::module_& m);      // export_bindings.cpp

}  // namespace bs::script
