// Fuzz target: `--set` assignments (one per line) against the shipped default scenario, as
// `buoyscope simulate SCENARIO --set A --set B ...` applies them. Properties: a rejected
// assignment leaves every value as it was; an accepted one is what value() returns afterwards
// (formatted as in scenario.resolved.toml, it sets the same value again). (The round trip of a
// whole resolved file is fuzz_scenario's property.)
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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  bs::Scenario s = base();
  std::istringstream lines(bs::fuzz::as_text(data, size));
  for (std::string line; std::getline(lines, line);) {
    // apply_override touches the one key it names: that value is what the properties watch.
    const std::string key = line.substr(0, line.find('='));
    const bs::ParamSpec* spec = s.table().find(key);
    const bs::ParamValue before = spec ? s.value(key) : bs::ParamValue();
    bool accepted = true;
    try {
      s.apply_override(line);
    } catch (const bs::InputError&) {
      accepted = false;
    }
    if (!accepted) {
      bs::fuzz::require(!spec || s.value(key) == before, "a rejected --set changes nothing");
      continue;
    }
    bs::fuzz::require(spec != nullptr, "an accepted --set names a declared key");
    const bs::ParamValue now = s.value(key);
    s.apply_override(key + "=" + bs::Scenario::format_value(*spec, now));
    bs::fuzz::require(s.value(key) == now, "the formatted value sets the same value");
  }
  return 0;
}
