// Helpers shared by the physics tests: load shipped scenarios, build models and simulations.
#pragma once

#include <memory>
#include <string>

#include "core/params.hpp"
#include "physics/model.hpp"
#include "physics/simulation.hpp"

namespace bs::test {

inline std::string scenario_path(const std::string& name) {
  return std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/" + name;
}

inline Scenario scenario(const std::string& name) {
  return Scenario::load_file(scenario_path(name));
}

inline std::shared_ptr<const Model> model_of(const Scenario& p) {
  return std::make_shared<const Model>(Model::build(p, "test"));
}

}  // namespace bs::test
