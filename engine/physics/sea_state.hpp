// Irregular and directional seas: the [waves] parameters turned into wave components.
//   waves.type = "jonswap" | "pierson-moskowitz": the spectrum S(f) of waves.hs, waves.tp (and
//     waves.gamma) discretized into waves.components components over waves.band (multiples of
//     the peak frequency), equal-frequency (a common spacing df: the record repeats after 1/df)
//     or equal-energy (each component carries m0/N; no common spacing, the record does not
//     repeat); random phases from waves.seed (std::mt19937_64, the same on every platform);
//     directions from the cos-2s spreading function about waves.direction_deg (stratified:
//     component directions at the N quantiles of D(theta), shuffled among the frequencies).
//   waves.type = "spectrum-file": the components of waves.file (CSV: frequency_hz, amplitude_m,
//     phase_deg, direction_deg), e.g. a measured sea.
// docs/physics.md "Irregular seas" has the formulas; tests/physics/sea_state_test.cpp checks
// them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "physics/waves.hpp"

namespace bs {

// What the sea was built from and what it came out as (the summary reports both).
struct SeaStateInfo {
  std::string type = "regular";  // waves.type
  std::string discretization;    // "equal-frequency", "equal-energy", "file"
  double target_hs = 0, target_tp = 0, gamma = 0;
  std::int64_t seed = 0;
  std::string spreading = "none";
  double spreading_s = 0;
  // The repeat period of the record (1 / common frequency spacing); 0 when the frequencies have
  // no common spacing (the record does not repeat).
  double repeat_period = 0;
  std::string file;  // spectrum-file: the file read
};

// Spectral densities (m^2/Hz) at frequency f (Hz) for significant height hs and peak period tp.
// Pierson-Moskowitz in the Bretschneider form (m0 = hs^2/16 over 0..inf); JONSWAP with the peak
// enhancement gamma and widths 0.07/0.09, scaled so that m0 = hs^2/16 as well.
double pierson_moskowitz(double f, double hs, double tp);
double jonswap_shape(double f, double hs, double tp, double gamma);  // PM x gamma^r, unscaled
class Spectrum {
 public:
  // type "jonswap" or "pierson-moskowitz".
  Spectrum(const std::string& type, double hs, double tp, double gamma);
  double operator()(double f) const;
  double peak_frequency() const { return 1.0 / tp_; }

 private:
  std::string type_;
  double hs_, tp_, gamma_, scale_ = 1;
};

// Directional spreading D(theta) = C(s) cos^2s((theta - theta0) / 2), |theta - theta0| <= pi,
// normalized to integrate to one; quantiles by inversion of its cumulative integral.
double cos2s_density(double dtheta, double s);
double cos2s_quantile(double u, double s);  // u in (0, 1) -> dtheta in (-pi, pi)
std::vector<double> cos2s_quantiles(const std::vector<double>& u, double s);

// Builds the components of an irregular sea into spec (frequency_hz, amplitude and
// direction_rad become the reference: peak frequency, Hs/2, mean direction). `source` is the
// scenario path (messages; a relative waves.file is looked up beside it first). Throws
// InputError naming the key or the file and line.
SeaStateInfo build_sea_state(const Scenario& p, const std::string& source, WaveSpec& spec);

// Reads a component file (CSV with header frequency_hz,amplitude_m,phase_deg,direction_deg;
// '#' comments). Throws InputError naming the file and line.
std::vector<WaveComponentSpec> read_component_file(const std::string& path);

}  // namespace bs
