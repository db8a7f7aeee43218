// Case generation; see cases.hpp.
#include "sweep/cases.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.hpp"

namespace bs::sweep {

namespace {

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

// The splitmix64 finalizer: a bijective mix of 64 bits.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// splitmix64: the next value of the stream at `state`.
std::uint64_t next(std::uint64_t& state) {
  state += 0x9e3779b97f4a7c15ull;
  return mix(state);
}

// In (0, 1), 53 random bits.
double unit(std::uint64_t& state) {
  return (static_cast<double>(next(state) >> 11) + 0.5) * 0x1.0p-53;
}

CaseValue shown(const ParamSpec& spec, const ParamValue& v) {
  CaseValue out;
  if (const double* x = std::get_if<double>(&v)) {
    out.numeric = true;
    out.number = *x;
    out.text = spec.kind == ParamKind::Depth && std::isinf(*x) ? "infinite" : number_text(*x);
  } else if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) {
    out.numeric = true;
    out.number = static_cast<double>(*i);
    out.text = std::to_string(*i);
  } else if (const bool* b = std::get_if<bool>(&v)) {
    out.text = *b ? "true" : "false";
  } else if (const std::string* s = std::get_if<std::string>(&v)) {
    out.text = *s;
  } else {
    out.text = "[";
    for (double x : std::get<std::vector<double>>(v))
      out.text += (out.text.size() > 1 ? ", " : "") + number_text(x);
    out.text += "]";
  }
  return out;
}

std::string case_id(std::size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "c%04zu", k);
  return buf;
}

}  // namespace

double perturbation_offset(const Perturb& p, int replica) {
  std::uint64_t state =
      mix(p.seed) ^ mix(fnv1a(p.key)) ^ mix(mix(static_cast<std::uint64_t>(replica) + 1));
  if (p.distribution == Perturb::uniform) return p.width * (2 * unit(state) - 1);
  const double u1 = unit(state), u2 = unit(state);
  return p.width * std::sqrt(-2 * std::log(u1)) * std::cos(2 * 3.141592653589793 * u2);
}

std::string default_out_dir(const std::string& spec_path) {
  return "captures/sweeps/" + std::filesystem::path(spec_path).stem().string();
}

std::string digest(const std::string& text) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(text)));
  return buf;
}

Sweep::Sweep(SweepSpec spec, std::string out_dir)
    : spec_(std::move(spec)), out_(std::move(out_dir)), base_(Scenario::load_file(spec_.base)) {
  for (const auto& o : spec_.set)
    base_.set_toml(o.key, o.value, spec_.path + ":" + std::to_string(o.line) + " [set]");
  for (const auto& a : spec_.axes) keys_.push_back(a.key);
  for (const auto& p : spec_.perturb)
    if (std::find(keys_.begin(), keys_.end(), p.key) == keys_.end()) keys_.push_back(p.key);
  const std::size_t n = spec_.case_count();
  cases_.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    Case c;
    c.index = k;
    c.id = case_id(k);
    Scenario s = base_;
    c.error = apply(k, s, c);
    cases_.push_back(std::move(c));
  }
}

std::string Sweep::apply(std::size_t k, Scenario& s, Case& c) const {
  const std::size_t R = spec_.perturb.empty() ? 1 : static_cast<std::size_t>(spec_.replicas());
  const std::size_t point = k / R;
  c.replica = spec_.perturb.empty() ? -1 : static_cast<int>(k % R);
  // The axis index of each axis at this point (grid: last axis fastest).
  std::vector<std::size_t> at(spec_.axes.size(), point);
  if (spec_.combine == Combine::grid) {
    std::size_t rest = point;
    for (std::size_t a = spec_.axes.size(); a-- > 0;) {
      at[a] = rest % spec_.axes[a].values.size();
      rest /= spec_.axes[a].values.size();
    }
  }
  c.values.assign(keys_.size(), CaseValue{});
  auto column = [&](const std::string& key) {
    return static_cast<std::size_t>(std::find(keys_.begin(), keys_.end(), key) - keys_.begin());
  };
  std::string error;
  for (std::size_t a = 0; a < spec_.axes.size(); ++a) {
    const Axis& ax = spec_.axes[a];
    const std::string& v = ax.values[at[a]];
    c.values[column(ax.key)].text = v;
    if (!error.empty()) continue;
    try {
      s.set_toml(ax.key, v,
                 spec_.path + ":" + std::to_string(ax.line) + " [[axis]] " + ax.key + " value " +
                     std::to_string(at[a] + 1));
      c.values[column(ax.key)] = shown(*s.table().find(ax.key), s.value(ax.key));
    } catch (const InputError& e) {
      error = e.what();
    }
  }
  for (const auto& p : spec_.perturb) {
    if (!error.empty()) break;
    const double v = s.real(p.key) + perturbation_offset(p, c.replica);
    try {
      s.set_real(p.key, v,
                 spec_.path + ":" + std::to_string(p.line) + " [[perturb]] " + p.key + " replica " +
                     std::to_string(c.replica));
      c.values[column(p.key)] = shown(*s.table().find(p.key), s.value(p.key));
    } catch (const InputError& e) {
      c.values[column(p.key)].text = number_text(v);
      error = e.what();
    }
  }
  if (error.empty()) s.set("output.dir", case_dir(c), "sweep");
  return error;
}

const Case& Sweep::find(const std::string& id) const {
  for (const auto& c : cases_)
    if (c.id == id) return c;
  throw InputError("no case '" + id + "' in " + spec_.path + " (cases " + cases_.front().id +
                   " to " + cases_.back().id + ")");
}

Scenario Sweep::scenario(const Case& c) const {
  if (!c.error.empty()) throw InputError(c.error);
  Scenario s = base_;
  Case scratch;
  scratch.id = c.id;
  const std::string error = apply(c.index, s, scratch);
  if (!error.empty()) throw InputError(error);
  return s;
}

}  // namespace bs::sweep
