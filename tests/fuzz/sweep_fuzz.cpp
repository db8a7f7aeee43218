// Fuzz target: a sweep file (TOML, sweep/spec.hpp) -> SweepSpec::load_string -> Sweep (the base
// scenario, [set], every case's values applied) -> the scenario of each valid case, as
// `buoyscope sweep` does before it starts workers. The text is read as if it were a file of
// assets/sweeps/, so base = "../scenarios/default.toml" names a shipped scenario.
// Properties: an accepted spec has as many cases as case_count() says, with ids c0000, c0001, ...
// in order and one value per varying key; a valid case's scenario loads, has output.dir set to
// the case's folder and every perturbed value finite; an invalid case carries its message and
// scenario() refuses it with that message.
// Bounded so one input stays in milliseconds: specs of more than 2000 cases (allowed up to 10^6)
// are checked up to the spec only.
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "fuzz.hpp"
#include "sweep/cases.hpp"
#include "sweep/spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  bs::fuzz::expect_user_errors([&] {
    const bs::sweep::SweepSpec spec = bs::sweep::SweepSpec::load_string(
        bs::fuzz::as_text(data, size), BUOYSCOPE_SOURCE_DIR "/assets/sweeps/fuzz.toml");
    bs::fuzz::require(spec.case_count() >= 1, "an accepted spec has a case");
    if (spec.case_count() > 2000) return;
    const bs::sweep::Sweep sweep(spec, bs::fuzz::work_dir() + "/sweep");
    bs::fuzz::require(sweep.cases().size() == spec.case_count(), "case_count() cases");
    for (std::size_t k = 0; k < sweep.cases().size(); ++k) {
      const bs::sweep::Case& c = sweep.cases()[k];
      char id[32];
      std::snprintf(id, sizeof id, "c%04zu", k);
      bs::fuzz::require(c.index == k && c.id == id, "ids c0000, c0001, ... in order");
      bs::fuzz::require(c.values.size() == sweep.keys().size(), "one value per varying key");
      if (!c.error.empty()) {
        bool refused = false;
        try {
          (void)sweep.scenario(c);
        } catch (const bs::InputError& e) {
          refused = c.error == e.what();
        }
        bs::fuzz::require(refused, "an invalid case is refused with its message");
        continue;
      }
      const bs::Scenario s = sweep.scenario(c);
      bs::fuzz::require(s.text("output.dir") == sweep.case_dir(c), "output.dir is the case's");
      for (const auto& p : spec.perturb)
        bs::fuzz::require(std::isfinite(s.real(p.key)), "a perturbed value is finite");
    }
  });
  return 0;
}
