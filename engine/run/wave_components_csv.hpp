// wave_components.csv of an irregular sea: the components the run summed (frequency_hz,
// amplitude_m, phase_deg, direction_deg: the columns of a waves.file, so the file reproduces the
// sea as waves.type = "spectrum-file"), the frequency interval each stands for (bandwidth_hz) and
// the target spectral density there (target_density_m2_hz; the file's own a^2 / (2 df) for a
// component file). Written when the run completes; nothing for a regular wave.
#pragma once

#include <string>
#include <vector>

#include "run/run.hpp"

namespace bs::run {

class WaveComponentsCsv final : public SampleSink {
 public:
  explicit WaveComponentsCsv(std::string path) : path_(std::move(path)) {}
  void add(const Sample&) override {}
  void finish(const Model& model, const RunAnalysis&) override;
  std::vector<std::string> files() const override;
  static std::string text(const Model& model);

 private:
  std::string path_;
  bool wrote_ = false;  // only an irregular sea has components to list
};

}  // namespace bs::run
