// The hydro-model registry; see hydro_registry.hpp.
#include "physics/hydro_registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/error.hpp"
#include "physics/model.hpp"

namespace bs {

namespace {
std::vector<HydroModelInfo>& models() {
  static std::vector<HydroModelInfo> m;
  return m;
}
}  // namespace

void register_hydro_model(HydroModelInfo info) {
  if (info.name.empty() || !info.make)
    throw std::logic_error("hydro model registered without a name or a factory");
  if (find_hydro_model(info.name))
    throw std::logic_error("hydro model registered twice: " + info.name);
  if (info.declare_params)
    register_param_group({info.params_rank, "hydro-model:" + info.name, info.declare_params});
  auto& m = models();
  m.push_back(std::move(info));
  std::stable_sort(m.begin(), m.end(), [](const HydroModelInfo& a, const HydroModelInfo& b) {
    return a.rank < b.rank;
  });
}

const std::vector<HydroModelInfo>& hydro_models() {
  return models();
}

const HydroModelInfo* find_hydro_model(const std::string& name) {
  for (const auto& m : models())
    if (m.name == name) return &m;
  return nullptr;
}

std::unique_ptr<HydroModel> make_hydro_model(const Model& m) {
  const HydroModelInfo* info = find_hydro_model(m.hydro_model);
  if (!info)
    throw InputError(m.source + ": hydro.model = \"" + m.hydro_model +
                     "\" is not available in this program");
  return info->make(m);
}

std::string hydro_model_help() {
  std::string s = "hydrodynamic model: ";
  const auto& m = models();
  for (size_t i = 0; i < m.size(); ++i)
    s += (i ? ", " : "") + m[i].name + " (" + m[i].summary + ")";
  return s;
}

}  // namespace bs
