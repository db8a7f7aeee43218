// The component list of an irregular sea; see wave_components_csv.hpp.
#include "run/wave_components_csv.hpp"

#include <cstdio>
#include <filesystem>

#include "core/atomic_file.hpp"
#include "physics/sea_state.hpp"

namespace bs::run {

std::string WaveComponentsCsv::text(const Model& m) {
  const SeaStateInfo& sea = m.sea;
  const bool spectrum = sea.type == "jonswap" || sea.type == "pierson-moskowitz";
  std::unique_ptr<Spectrum> S;
  if (spectrum) S = std::make_unique<Spectrum>(sea.type, sea.target_hs, sea.target_tp, sea.gamma);
  std::string o =
      "frequency_hz,amplitude_m,phase_deg,direction_deg,bandwidth_hz,target_density_m2_hz\n";
  char line[256];
  for (const auto& c : m.waves.components()) {
    const double f = c.frequency_hz();
    const double target = S                    ? (*S)(f)
                          : c.bandwidth_hz > 0 ? 0.5 * c.amplitude * c.amplitude / c.bandwidth_hz
                                               : 0.0;
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.9g,%.9g\n", f, c.amplitude,
                  c.phase / kDegToRad, std::atan2(c.dir.y(), c.dir.x()) / kDegToRad, c.bandwidth_hz,
                  target);
    o += line;
  }
  return o;
}

void WaveComponentsCsv::finish(const Model& m, const RunAnalysis&) {
  if (!m.waves.irregular()) return;
  write_file_atomic(path_, text(m));
  wrote_ = true;
}

std::vector<std::string> WaveComponentsCsv::files() const {
  if (!wrote_) return {};
  return {std::filesystem::path(path_).filename().string()};
}

}  // namespace bs::run
