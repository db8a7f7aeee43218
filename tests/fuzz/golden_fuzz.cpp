// Fuzz target: a golden-image list (TOML, capture/golden.hpp) -> load_golden_list -> every
// shot's --set overrides applied to a scenario, as `buoyscope golden check` does before it
// renders. Properties: an accepted list has at least one shot, each with a plain name, a size in
// range (or 0 = the scenario's) and a tolerance that is not negative.
#include <cstdint>

#include "capture/golden.hpp"
#include "core/params.hpp"
#include "fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = bs::fuzz::write_input("golden.toml", data, size);
  bs::fuzz::expect_user_errors([&] {
    const bs::capture::GoldenList list = bs::capture::load_golden_list(path);
    bs::fuzz::require(!list.shots.empty(), "an accepted list has shots");
    for (const auto& shot : list.shots) {
      bs::fuzz::require(!shot.name.empty() && shot.name.find('/') == std::string::npos,
                        "a shot's name is a plain file stem");
      bs::fuzz::require((shot.width == 0 || (shot.width >= 16 && shot.width <= 8192)) &&
                            (shot.height == 0 || (shot.height >= 16 && shot.height <= 8192)),
                        "a shot's size is in range");
      bs::fuzz::require(shot.tolerance.pixel_tolerance >= 0 &&
                            !(shot.tolerance.rms_tolerance < 0) &&
                            !(shot.tolerance.bad_fraction < 0),
                        "a shot's tolerance is not negative");
      bs::Scenario s;
      for (const auto& a : shot.sets) s.apply_override(a);
    }
  });
  return 0;
}
