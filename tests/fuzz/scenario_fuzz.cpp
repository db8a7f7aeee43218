// Fuzz target: scenario TOML text -> validated Scenario -> Model::build -> Simulation, two steps
// and a snapshot. Properties: a scenario that loads writes a resolved file that loads back to the
// same values; a built model steps without an internal error.
// Bounded so one input stays in milliseconds (the costs grow with the panelling, not with new
// code paths): the hull panelling is capped at 12 x 6, markers at 50, a mesh hull always reads
// the shipped tests/golden/meshes/spar.obj (the mesh formats have targets of their own), and the
// weak-scatterer model (seconds per build at its default grid) is replaced by froude-krylov.
#include <cstdint>

#include "fuzz.hpp"
#include "physics/model.hpp"
#include "physics/simulation.hpp"

namespace {

void cap(bs::Scenario& s, const char* key, std::int64_t most) {
  if (s.integer(key) > most) s.set(key, most, "fuzz bound");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  bs::fuzz::expect_user_errors([&] {
    bs::Scenario s = bs::Scenario::load_string(bs::fuzz::as_text(data, size), "fuzz.toml");
    // Round trip of the resolved file.
    const bs::Scenario back = bs::Scenario::load_string(s.to_toml(), "resolved.toml");
    for (const auto& spec : s.table().all())
      bs::fuzz::require(back.value(spec.key) == s.value(spec.key),
                        "scenario.resolved.toml reads back to the same values");
    cap(s, "hull.radial_sections", 12);
    cap(s, "hull.vertical_sections", 6);
    cap(s, "markers.count", 50);
    if (s.text("hull.shape") == "mesh")
      s.set("hull.file", std::string(BUOYSCOPE_SOURCE_DIR "/tests/golden/meshes/spar.obj"),
            "fuzz bound");
    if (s.text("hydro.model") == "weak-scatterer")
      s.set("hydro.model", std::string("froude-krylov"), "fuzz bound");
    auto model = std::make_shared<const bs::Model>(bs::Model::build(s, "fuzz.toml"));
    bs::Simulation sim(model);
    for (int i = 0; i < 2; ++i) sim.step();
    const bs::Sample smp = sim.sample_at(sim.time());
    (void)smp;
    const bs::FrameSnapshot snap = sim.snapshot_at(sim.time());
    (void)snap;
  });
  return 0;
}
