// Fuzz target: `--set` assignments (one per line) against the shipped default scenario, as
// `buoyscope simulate SCENARIO --set A --set B ...` applies them. Properties: a rejected
// assignment leaves every value as it was; an accepted one is what value() returns afterwards
// (formatted as in scenario.resolved.toml, it sets the same value again); the resolved file of
// the result loads back to the same values.
#include <cstdint>
#include <sstream>

#include "core/params.hpp"
#include "fuzz.hpp"

namespace {

const bs::Scenario& base() {
  static const bs::Scenario s =
      bs::Scenario::load_file(BUOYSCOPE_SOURCE_DIR "/assets/scenarios/default.toml");
  return s;
}

bool same(const bs::Scenario& a, const bs::Scenario& b) {
  for (const auto& spec : a.table().all())
    if (!(a.value(spec.key) == b.value(spec.key))) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  bs::Scenario s = base();
  std::istringstream lines(bs::fuzz::as_text(data, size));
  for (std::string line; std::getline(lines, line);) {
    const bs::Scenario before = s;
    bool accepted = true;
    try {
      s.apply_override(line);
    } catch (const bs::InputError&) {
      accepted = false;
    }
    if (!accepted) {
      bs::fuzz::require(same(before, s), "a rejected --set changes nothing");
      continue;
    }
    const std::string key = line.substr(0, line.find('='));
    const bs::ParamSpec* spec = s.table().find(key);
    bs::fuzz::require(spec != nullptr, "an accepted --set names a declared key");
    bs::Scenario again = before;
    again.apply_override(key + "=" + bs::Scenario::format_value(*spec, s.value(key)));
    bs::fuzz::require(again.value(key) == s.value(key), "the formatted value sets the same value");
  }
  const bs::Scenario back = bs::Scenario::load_string(s.to_toml(), "resolved.toml");
  bs::fuzz::require(same(back, s), "scenario.resolved.toml reads back to the same values");
  return 0;
}
