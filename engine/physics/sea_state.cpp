// Irregular and directional seas; see sea_state.hpp and docs/physics.md "Irregular seas".
#include "physics/sea_state.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "core/error.hpp"

namespace bs {

namespace {

// Simpson's rule of f over [a, b] with n (even) intervals.
template <class F>
double simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

// Uniform [0, 1) from 53 random bits: the same sequence on every platform (the standard's
// distributions are implementation-defined).
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

std::string num(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

}  // namespace

double pierson_moskowitz(double f, double hs, double tp) {
  if (f <= 0) return 0.0;
  const double fp = 1.0 / tp, r = fp / f, r4 = (r * r) * (r * r);
  return 5.0 / 16.0 * hs * hs * (fp * fp) * (fp * fp) / std::pow(f, 5) * std::exp(-1.25 * r4);
}

double jonswap_shape(double f, double hs, double tp, double gamma) {
  if (f <= 0) return 0.0;
  const double fp = 1.0 / tp, sigma = f <= fp ? 0.07 : 0.09;
  const double d = (f - fp) / (sigma * fp);
  return pierson_moskowitz(f, hs, tp) * std::pow(gamma, std::exp(-0.5 * d * d));
}

Spectrum::Spectrum(const std::string& type, double hs, double tp, double gamma)
    : type_(type), hs_(hs), tp_(tp), gamma_(gamma) {
  if (type_ == "jonswap") {
    // Scale to m0 = hs^2 / 16 (the PM part alone integrates to it exactly). Below 0.2 fp the
    // shape is below exp(-780) of its peak; above 10 fp gamma^r = 1 to machine precision, so the
    // tail is PM's: hs^2/16 (1 - exp(-1.25 (fp/f)^4)) at f = 10 fp.
    const double fp = 1.0 / tp_;
    const double m0 =
        simpson([&](double f) { return jonswap_shape(f, hs_, tp_, gamma_); }, 0.2 * fp, 10 * fp,
                40000) -
        hs_ * hs_ / 16.0 * std::expm1(-1.25e-4);
    scale_ = hs_ * hs_ / 16.0 / m0;
  }
}

double Spectrum::operator()(double f) const {
  if (type_ == "jonswap") return scale_ * jonswap_shape(f, hs_, tp_, gamma_);
  return pierson_moskowitz(f, hs_, tp_);
}

double cos2s_density(double dtheta, double s) {
  if (std::abs(dtheta) > kPi) return 0.0;
  const double c = std::tgamma(s + 1) / (2 * std::sqrt(kPi) * std::tgamma(s + 0.5));
  return c * std::pow(std::cos(0.5 * dtheta), 2 * s);
}

std::vector<double> cos2s_quantiles(const std::vector<double>& u, double s) {
  // Cumulative integral on a fine grid, inverted by linear interpolation.
  const int n = 4000;
  std::vector<double> cum(n + 1, 0.0);
  const double h = 2 * kPi / n;
  for (int i = 1; i <= n; ++i) {
    const double a = -kPi + (i - 1) * h, b = a + h;
    cum[i] = cum[i - 1] + simpson([&](double x) { return cos2s_density(x, s); }, a, b, 4);
  }
  std::vector<double> out;
  for (double ui : u) {
    const double target = ui * cum[n];
    const auto it = std::lower_bound(cum.begin(), cum.end(), target);
    const int i = std::clamp(static_cast<int>(it - cum.begin()), 1, n);
    const double f = (target - cum[i - 1]) / std::max(cum[i] - cum[i - 1], 1e-300);
    out.push_back(-kPi + (i - 1 + f) * h);
  }
  return out;
}

double cos2s_quantile(double u, double s) {
  return cos2s_quantiles({u}, s)[0];
}

std::vector<WaveComponentSpec> read_component_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the wave component file (waves.file)");
  const std::vector<std::string> names = {"frequency_hz", "amplitude_m", "phase_deg",
                                          "direction_deg"};
  std::vector<int> col;  // column index of each name
  std::vector<WaveComponentSpec> out;
  std::string line;
  int ln = 0;
  auto split = [](const std::string& s) {
    std::vector<std::string> f;
    std::stringstream ss(s);
    std::string x;
    while (std::getline(ss, x, ',')) {
      const size_t a = x.find_first_not_of(" \t\r"), b = x.find_last_not_of(" \t\r");
      f.push_back(a == std::string::npos ? "" : x.substr(a, b - a + 1));
    }
    return f;
  };
  while (std::getline(in, line)) {
    ++ln;
    const std::string where = path + ":" + std::to_string(ln) + ": ";
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto f = split(line);
    if (col.empty()) {
      for (const auto& n : names) {
        const auto it = std::find(f.begin(), f.end(), n);
        if (it == f.end())
          throw InputError(where + "the header must name the columns frequency_hz, amplitude_m, "
                           "phase_deg, direction_deg (missing " + n + ")");
        col.push_back(static_cast<int>(it - f.begin()));
      }
      continue;
    }
    double v[4];
    for (int j = 0; j < 4; ++j) {
      if (col[j] >= static_cast<int>(f.size()))
        throw InputError(where + "missing the " + names[j] + " value");
      const std::string& s = f[col[j]];
      char* end = nullptr;
      v[j] = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0' || !std::isfinite(v[j]))
        throw InputError(where + names[j] + " '" + s + "' is not a number");
    }
    if (!(v[0] > 0 && v[0] <= 20))
      throw InputError(where + "frequency_hz " + num(v[0]) + " out of range (0, 20]");
    if (v[1] < 0 || v[1] > 10)
      throw InputError(where + "amplitude_m " + num(v[1]) + " out of range [0, 10]");
    WaveComponentSpec c;
    c.frequency_hz = v[0];
    c.amplitude = v[1];
    c.phase = v[2] * kDegToRad;
    c.direction_rad = v[3] * kDegToRad;
    out.push_back(c);
  }
  if (col.empty()) throw InputError(path + ": empty wave component file (a header and rows)");
  if (out.empty()) throw InputError(path + ": no components (rows after the header)");
  return out;
}

namespace {

// Frequency intervals of the file's distinct frequencies (midpoints between neighbours).
void file_bandwidths(std::vector<WaveComponentSpec>& comps) {
  std::vector<double> f;
  for (const auto& c : comps) f.push_back(c.frequency_hz);
  std::sort(f.begin(), f.end());
  f.erase(std::unique(f.begin(), f.end()), f.end());
  if (f.size() < 2) return;
  for (auto& c : comps) {
    const size_t i = std::lower_bound(f.begin(), f.end(), c.frequency_hz) - f.begin();
    const double lo = i > 0 ? 0.5 * (f[i] + f[i - 1]) : f[i] - 0.5 * (f[i + 1] - f[i]);
    const double hi = i + 1 < f.size() ? 0.5 * (f[i] + f[i + 1]) : f[i] + 0.5 * (f[i] - f[i - 1]);
    c.bandwidth_hz = hi - lo;
  }
}

// 1 / the largest base frequency of which every frequency is an integer multiple; 0 if none.
double repeat_period(const std::vector<WaveComponentSpec>& comps) {
  std::vector<double> f;
  for (const auto& c : comps) f.push_back(c.frequency_hz);
  std::sort(f.begin(), f.end());
  f.erase(std::unique(f.begin(), f.end()), f.end());
  double d = f[0];
  for (size_t i = 1; i < f.size(); ++i) d = std::min(d, f[i] - f[i - 1]);
  for (int m = 1; m <= 64; ++m) {
    const double base = d / m;
    bool ok = true;
    for (double x : f) {
      const double q = x / base;
      if (std::abs(q - std::round(q)) > 1e-6 * std::max(1.0, q)) ok = false;
    }
    if (ok) return 1.0 / base;
  }
  return 0.0;
}

// Peak frequency (largest spectral density, components grouped by frequency) and the
// energy-weighted mean direction.
void reference_of(const std::vector<WaveComponentSpec>& comps, double& fp, double& dir) {
  std::map<double, std::pair<double, double>> byf;  // f -> (energy, bandwidth)
  double sx = 0, sy = 0;
  for (const auto& c : comps) {
    const double e = 0.5 * c.amplitude * c.amplitude;
    auto& b = byf[c.frequency_hz];
    b.first += e;
    b.second = c.bandwidth_hz;
    sx += e * std::cos(c.direction_rad);
    sy += e * std::sin(c.direction_rad);
  }
  double best = -1;
  for (const auto& [f, eb] : byf) {
    const double s = eb.second > 0 ? eb.first / eb.second : eb.first;
    if (s > best) {
      best = s;
      fp = f;
    }
  }
  dir = (sx == 0 && sy == 0) ? 0.0 : std::atan2(sy, sx);
}

void discretize(const Spectrum& S, const std::string& how, int n, double f_lo, double f_hi,
                std::vector<WaveComponentSpec>& out, double& repeat) {
  out.assign(static_cast<size_t>(n), WaveComponentSpec{});
  if (how == "equal-frequency") {
    // A common spacing df: every frequency a multiple of df, so the record repeats after 1/df.
    const double df = (f_hi - f_lo) / n;
    const long j0 = std::max(1L, std::lround(f_lo / df + 0.5));
    for (int i = 0; i < n; ++i) {
      auto& c = out[static_cast<size_t>(i)];
      c.frequency_hz = static_cast<double>(j0 + i) * df;
      c.amplitude = std::sqrt(2 * S(c.frequency_hz) * df);
      c.bandwidth_hz = df;
    }
    repeat = 1.0 / df;
    return;
  }
  // Equal energy: the band's m0 in n equal parts, each component at the median of its part.
  const int m = std::max(4000, 40 * n);
  const double h = (f_hi - f_lo) / m;
  std::vector<double> cum(static_cast<size_t>(m) + 1, 0.0);
  for (int i = 1; i <= m; ++i) {
    const double a = f_lo + (i - 1) * h;
    cum[i] = cum[i - 1] + simpson(S, a, a + h, 2);
  }
  const double m0 = cum[static_cast<size_t>(m)];
  auto inverse = [&](double e) {
    const auto it = std::lower_bound(cum.begin(), cum.end(), e);
    const int i = std::clamp(static_cast<int>(it - cum.begin()), 1, m);
    const double f = (e - cum[i - 1]) / std::max(cum[i] - cum[i - 1], 1e-300);
    return f_lo + (i - 1 + f) * h;
  };
  for (int i = 0; i < n; ++i) {
    auto& c = out[static_cast<size_t>(i)];
    c.frequency_hz = inverse((i + 0.5) * m0 / n);
    c.amplitude = std::sqrt(2 * m0 / n);
    c.bandwidth_hz = inverse((i + 1.0) * m0 / n) - inverse(i * m0 / n);
  }
  repeat = 0.0;
}

}  // namespace

SeaStateInfo build_sea_state(const Scenario& p, const std::string& source, WaveSpec& spec) {
  SeaStateInfo info;
  info.type = p.text("waves.type");
  spec.components.clear();
  if (info.type == "spectrum-file") {
    namespace fs = std::filesystem;
    fs::path f(p.text("waves.file"));
    if (f.empty())
      throw InputError(source + ": waves.type = \"spectrum-file\" needs waves.file (a CSV of "
                       "frequency_hz, amplitude_m, phase_deg, direction_deg)");
    if (f.is_relative() && !source.empty()) {
      const fs::path beside = fs::path(source).parent_path() / f;
      if (fs::exists(beside)) f = beside;
    }
    info.file = f.string();
    info.discretization = "file";
    spec.components = read_component_file(info.file);
    file_bandwidths(spec.components);
    info.repeat_period = repeat_period(spec.components);
    reference_of(spec.components, spec.frequency_hz, spec.direction_rad);
  } else {
    info.target_hs = p.real("waves.hs");
    info.target_tp = p.real("waves.tp");
    info.gamma = info.type == "jonswap" ? p.real("waves.gamma") : 1.0;
    info.seed = p.integer("waves.seed");
    info.discretization = p.text("waves.discretization");
    info.spreading = p.text("waves.spreading");
    info.spreading_s = p.real("waves.spreading_s");
    const auto& band = p.vec("waves.band");
    if (!(band[0] < band[1]))
      throw InputError(source + ": waves.band = [" + num(band[0]) + ", " + num(band[1]) +
                       "] must be increasing (multiples of the peak frequency 1/waves.tp)");
    const double fp = 1.0 / info.target_tp;
    if (band[1] * fp > 20.0)
      throw InputError(source + ": waves.band reaches " + num(band[1] * fp) +
                       " Hz (above 20 Hz); lower waves.band[1] or raise waves.tp");
    const Spectrum S(info.type, info.target_hs, info.target_tp, info.gamma);
    const int n = static_cast<int>(p.integer("waves.components"));
    discretize(S, info.discretization, n, band[0] * fp, band[1] * fp, spec.components,
               info.repeat_period);
    const double theta0 = p.real("waves.direction_deg") * kDegToRad;
    std::mt19937_64 rng(static_cast<std::uint64_t>(info.seed));
    for (auto& c : spec.components) c.phase = 2 * kPi * uniform01(rng);
    std::vector<int> perm(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) perm[static_cast<size_t>(i)] = i;
    for (int i = n - 1; i > 0; --i)  // Fisher-Yates, platform-independent
      std::swap(perm[static_cast<size_t>(i)],
                perm[static_cast<size_t>(rng() % static_cast<std::uint64_t>(i + 1))]);
    std::vector<double> u;
    for (int i = 0; i < n; ++i) u.push_back((i + 0.5) / n);
    const std::vector<double> dq = info.spreading == "cos2s"
                                       ? cos2s_quantiles(u, info.spreading_s)
                                       : std::vector<double>(static_cast<size_t>(n), 0.0);
    for (int i = 0; i < n; ++i)
      spec.components[static_cast<size_t>(i)].direction_rad =
          theta0 + dq[static_cast<size_t>(perm[static_cast<size_t>(i)])];
    spec.frequency_hz = fp;
    spec.direction_rad = theta0;
  }
  double m0 = 0;
  for (const auto& c : spec.components) m0 += 0.5 * c.amplitude * c.amplitude;
  spec.amplitude = 2 * std::sqrt(m0);
  if (!(m0 > 0)) throw InputError(source + ": the irregular sea has no energy (all amplitudes 0)");
  return info;
}

}  // namespace bs
