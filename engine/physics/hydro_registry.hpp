// The hydro-model registry (docs/architecture.md "Adding a hydro model"): every model registers
// its name, a one-line summary, its parameter declarations and its factory from its own folder
// (a register.cpp linked into every program that links the model's layer). The choices of
// hydro.model, its help text, `buoyscope --help` and the docs' model list are read from here;
// nothing else lists the models.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "physics/hydro_model.hpp"

namespace bs {

struct Model;

struct HydroModelInfo {
  std::string name;     // the value of hydro.model
  std::string summary;  // what it models, one line (help of hydro.model, --help, docs)
  int rank = 100;       // position in the list of choices
  // Whether the model has a hydrostatic restoring force (free-decay studies need one).
  bool restoring = true;
  // The model's own parameters (null: none); declared as parameter group "hydro-model:NAME".
  void (*declare_params)(ParamTable&) = nullptr;
  int params_rank = 100;  // rank of that group (params.hpp)
  // Builds the model for a run; throws InputError for a scenario it cannot run.
  std::function<std::unique_ptr<HydroModel>(const Model&)> make;
  // The body-origin heave at which the hull floats in calm water at the model's initial
  // orientation and x, y (initial.position = "equilibrium"); null: no equilibrium (no
  // restoring force).
  double (*equilibrium_heave)(const Model&) = nullptr;
};

// Register a model (static initialization, before the parameter table is first used).
void register_hydro_model(HydroModelInfo info);
// Every registered model, in rank order.
const std::vector<HydroModelInfo>& hydro_models();
// The model called `name`, or null.
const HydroModelInfo* find_hydro_model(const std::string& name);

// Creates the model named by hydro.model. Throws InputError for an unknown or unusable model.
std::unique_ptr<HydroModel> make_hydro_model(const Model& model);

// "hydrodynamic model: none (...), prescribed (...), ...": the help of hydro.model.
std::string hydro_model_help();

}  // namespace bs
