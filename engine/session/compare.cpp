// Parameters that differ between runs; see compare.hpp.
#include "session/compare.hpp"

namespace bs::ui {

std::vector<std::string> differing_keys(const std::vector<const Scenario*>& runs) {
  std::vector<std::string> keys;
  if (runs.size() < 2) return keys;
  for (const ParamSpec& spec : runs[0]->table().all()) {
    if (spec.key.rfind("output.", 0) == 0) continue;
    const std::string first = Scenario::format_value(spec, runs[0]->value(spec.key));
    for (size_t i = 1; i < runs.size(); ++i)
      if (Scenario::format_value(spec, runs[i]->value(spec.key)) != first) {
        keys.push_back(spec.key);
        break;
      }
  }
  return keys;
}

std::vector<std::string> describe(const Scenario& s, const std::vector<std::string>& keys) {
  std::vector<std::string> out;
  for (const auto& k : keys)
    out.push_back(k + " = " + Scenario::format_value(*s.table().find(k), s.value(k)));
  return out;
}

}  // namespace bs::ui
