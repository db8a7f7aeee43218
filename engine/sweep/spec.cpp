// Reading and checking a sweep file; see spec.hpp.
#include "sweep/spec.hpp"

#include <toml++/toml.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/params.hpp"

namespace bs::sweep {

namespace fs = std::filesystem;

std::string number_text(double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

namespace {

constexpr std::size_t kMaxCases = 1000000;

class Reader {
 public:
  Reader(const std::string& path) : path_(path) {}

  std::string at(const toml::node& n) const { return at(n.source()); }
  std::string at(const toml::source_region& r) const {
    return r.begin.line ? path_ + ":" + std::to_string(r.begin.line) : path_;
  }
  int line(const toml::node& n) const { return static_cast<int>(n.source().begin.line); }

  [[noreturn]] void fail(const toml::node& n, const std::string& what) const {
    throw InputError(at(n) + ": " + what);
  }

  double number(const toml::node& n, const std::string& field) const {
    if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
    if (n.is_floating_point() && std::isfinite(n.as_floating_point()->get()))
      return n.as_floating_point()->get();
    fail(n, field + " must be a finite number");
  }
  std::int64_t integer(const toml::node& n, const std::string& field, std::int64_t lo,
                       std::int64_t hi) const {
    if (!n.is_integer()) fail(n, field + " must be an integer");
    const std::int64_t v = n.as_integer()->get();
    if (v < lo || v > hi)
      fail(n, field + " = " + std::to_string(v) +
                  " is out of range; allowed: " + std::to_string(lo) + " to " + std::to_string(hi));
    return v;
  }
  std::string text(const toml::node& n, const std::string& field) const {
    if (!n.is_string()) fail(n, field + " must be a string");
    return std::string(n.as_string()->get());
  }

  // A value as TOML text (numbers in their shortest exact form).
  std::string value_text(const toml::node& n) const {
    if (n.is_integer()) return std::to_string(n.as_integer()->get());
    if (n.is_floating_point()) return number_text(n.as_floating_point()->get());
    if (n.is_boolean()) return n.as_boolean()->get() ? "true" : "false";
    if (n.is_string()) {
      std::ostringstream s;
      s << *n.as_string();
      return s.str();
    }
    if (n.is_array()) {
      std::string s = "[";
      for (const auto& e : *n.as_array()) s += (s.size() > 1 ? ", " : "") + value_text(e);
      return s + "]";
    }
    fail(n, "unsupported value (use numbers, strings, booleans or arrays of them)");
  }

  // A declared parameter key, or an error with the closest one.
  void check_key(const toml::node& where, const std::string& field, const std::string& key) const {
    const ParamTable& t = ParamTable::global();
    if (!t.find(key)) {
      std::string msg = field + ": unknown parameter '" + key + "'";
      const std::string best = t.closest(key);
      if (!best.empty()) msg += " (did you mean '" + best + "'?)";
      fail(where, msg);
    }
    if (key == "output.dir")
      fail(where, field + ": output.dir is set by the sweep (OUT/cases/<case-id>)");
  }

  void only(const toml::table& t, const std::set<std::string>& allowed,
            const std::string& what) const {
    for (auto&& [k, v] : t)
      if (!allowed.count(std::string(k.str()))) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        throw InputError(at(k.source()) + ": " + what + ": unknown field '" + std::string(k.str()) +
                         "'; allowed: " + list);
      }
  }

  void read_set(const toml::table& t, const std::string& prefix, SweepSpec& spec) const {
    const ParamTable& table = ParamTable::global();
    for (auto&& [k, node] : t) {
      const std::string key =
          prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (table.find(key)) {
        check_key(node, "[set]", key);
        spec.set.push_back({key, value_text(node), static_cast<int>(k.source().begin.line)});
      } else if (node.is_table() && table.is_section(key)) {
        read_set(*node.as_table(), key, spec);
      } else {
        check_key(node, "[set]", key);
      }
    }
  }

  std::vector<std::string> spaced(const toml::table& t, const std::string& field, bool log) const {
    const toml::node& n = *t.get(field);
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3) fail(n, field + " must be [start, stop, count]");
    const double x0 = number(*a->get(0), field + " start"),
                 x1 = number(*a->get(1), field + " stop");
    const auto count =
        integer(*a->get(2), field + " count", 1, static_cast<std::int64_t>(kMaxCases));
    if (log && (x0 <= 0 || x1 <= 0)) fail(n, field + " needs start and stop > 0");
    std::vector<std::string> out;
    for (std::int64_t i = 0; i < count; ++i) {
      double x;
      if (i == 0) {
        x = x0;
      } else if (i == count - 1) {
        x = x1;
      } else {
        const double f = static_cast<double>(i) / static_cast<double>(count - 1);
        x = log ? std::exp(std::log(x0) + f * (std::log(x1) - std::log(x0))) : x0 + f * (x1 - x0);
        // 15 significant digits: linspace [0.65, 1.0, 8] gives 0.7, not 0.7000000000000001.
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.15g", x);
        x = std::strtod(buf, nullptr);
      }
      out.push_back(number_text(x));
    }
    return out;
  }

  Axis read_axis(const toml::table& t) const {
    only(t, {"key", "values", "linspace", "logspace"}, "[[axis]]");
    Axis a;
    a.line = line(t);
    if (!t.get("key")) fail(t, "[[axis]] needs key = \"section.name\"");
    a.key = text(*t.get("key"), "[[axis]] key");
    check_key(*t.get("key"), "[[axis]] key", a.key);
    int given = 0;
    for (const char* f : {"values", "linspace", "logspace"})
      if (t.get(f)) {
        ++given;
        a.how = f;
      }
    if (given != 1)
      fail(t, "[[axis]] " + a.key + ": give exactly one of values, linspace, logspace");
    if (a.how == "values") {
      const toml::node& n = *t.get("values");
      if (!n.is_array() || n.as_array()->empty())
        fail(n, "[[axis]] " + a.key + ": values must be a non-empty array");
      for (const auto& e : *n.as_array()) a.values.push_back(value_text(e));
    } else {
      a.values = spaced(t, a.how, a.how == "logspace");
    }
    return a;
  }

  Perturb read_perturb(const toml::table& t) const {
    only(t, {"key", "normal", "uniform", "replicas", "seed"}, "[[perturb]]");
    Perturb p;
    p.line = line(t);
    if (!t.get("key")) fail(t, "[[perturb]] needs key = \"section.name\"");
    p.key = text(*t.get("key"), "[[perturb]] key");
    check_key(*t.get("key"), "[[perturb]] key", p.key);
    const ParamSpec* spec = ParamTable::global().find(p.key);
    if (spec->kind != ParamKind::Real)
      fail(*t.get("key"), "[[perturb]] " + p.key + ": only real parameters can be perturbed");
    const bool n = t.get("normal") != nullptr, u = t.get("uniform") != nullptr;
    if (n == u)
      fail(t, "[[perturb]] " + p.key + ": give one of normal = SD or uniform = HALF_WIDTH");
    p.distribution = n ? Perturb::normal : Perturb::uniform;
    const char* field = n ? "normal" : "uniform";
    p.width = number(*t.get(field), std::string("[[perturb]] ") + field);
    if (p.width < 0) fail(*t.get(field), std::string("[[perturb]] ") + field + " must be >= 0");
    if (!t.get("replicas")) fail(t, "[[perturb]] " + p.key + ": needs replicas = N");
    p.replicas = static_cast<int>(integer(*t.get("replicas"), "[[perturb]] replicas", 1, 100000));
    if (!t.get("seed"))
      fail(t, "[[perturb]] " + p.key + ": needs seed = N (the cases must be reproducible)");
    p.seed = static_cast<std::uint64_t>(
        integer(*t.get("seed"), "[[perturb]] seed", 0, std::numeric_limits<std::int64_t>::max()));
    return p;
  }

  template <class F>
  void each_table(const toml::table& doc, const char* name, F&& f) const {
    const toml::node* n = doc.get(name);
    if (!n) return;
    const toml::array* a = n->as_array();
    if (!a || !a->is_array_of_tables())
      fail(*n, std::string(name) + " must be written as [[" + name + "]] tables");
    for (const auto& e : *a) f(*e.as_table());
  }

 private:
  std::string path_;
};

void check_unique(const SweepSpec& s) {
  std::set<std::string> seen;
  for (const auto& a : s.axes)
    if (!seen.insert(a.key).second)
      throw InputError(s.path + ":" + std::to_string(a.line) + ": [[axis]] " + a.key +
                       " is already an axis");
  for (const auto& o : s.set)
    if (seen.count(o.key))
      throw InputError(s.path + ":" + std::to_string(o.line) + ": [set] " + o.key +
                       " is also an axis (give it in one place)");
  std::set<std::string> perturbed;
  for (const auto& p : s.perturb) {
    if (!perturbed.insert(p.key).second)
      throw InputError(s.path + ":" + std::to_string(p.line) + ": [[perturb]] " + p.key +
                       " is already perturbed");
    if (p.replicas != s.perturb.front().replicas)
      throw InputError(s.path + ":" + std::to_string(p.line) + ": [[perturb]] " + p.key +
                       ": replicas = " + std::to_string(p.replicas) + " differs from " +
                       std::to_string(s.perturb.front().replicas) + " of the first [[perturb]] " +
                       "(a replica perturbs every key at once)");
  }
  if (s.combine == Combine::zip)
    for (const auto& a : s.axes)
      if (a.values.size() != s.axes.front().values.size())
        throw InputError(s.path + ":" + std::to_string(a.line) + ": combine = \"zip\" needs axes " +
                         "of one length: " + a.key + " has " + std::to_string(a.values.size()) +
                         ", " + s.axes.front().key + " has " +
                         std::to_string(s.axes.front().values.size()));
}

}  // namespace

std::size_t SweepSpec::points() const {
  if (axes.empty()) return 1;
  if (combine == Combine::zip) return axes.front().values.size();
  std::size_t n = 1;
  for (const auto& a : axes) {
    n *= a.values.size();
    if (n > kMaxCases) return n;
  }
  return n;
}

SweepSpec SweepSpec::load_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open sweep file");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_string(ss.str(), path);
}

SweepSpec SweepSpec::load_string(const std::string& text, const std::string& path) {
  SweepSpec s;
  s.path = path;
  s.text = text;
  toml::table doc;
  try {
    doc = toml::parse(std::string_view(text), std::string_view(path));
  } catch (const toml::parse_error& e) {
    const auto& r = e.source();
    throw InputError(path + (r.begin.line ? ":" + std::to_string(r.begin.line) : "") +
                     ": TOML syntax error: " + std::string(e.description()));
  }
  Reader r(path);
  r.only(doc, {"base", "combine", "description", "set", "axis", "perturb"}, "sweep file");
  if (!doc.get("base"))
    throw InputError(path + ": needs base = \"SCENARIO.toml\" (relative to the sweep file)");
  s.base_as_written = r.text(*doc.get("base"), "base");
  fs::path base(s.base_as_written);
  if (base.is_relative()) base = fs::path(path).parent_path() / base;
  s.base = base.lexically_normal().string();
  if (!fs::is_regular_file(s.base))
    r.fail(*doc.get("base"),
           "base = \"" + s.base_as_written + "\": no such scenario file (" + s.base + ")");
  if (const auto* d = doc.get("description")) s.description = r.text(*d, "description");
  if (const auto* c = doc.get("combine")) {
    const std::string v = r.text(*c, "combine");
    if (v != "grid" && v != "zip")
      r.fail(*c, "combine = \"" + v + "\": allowed: \"grid\" (every combination) or \"zip\"");
    s.combine = v == "zip" ? Combine::zip : Combine::grid;
  }
  if (const auto* set = doc.get("set")) {
    if (!set->is_table()) r.fail(*set, "set must be a table: [set]");
    r.read_set(*set->as_table(), "", s);
  }
  r.each_table(doc, "axis", [&](const toml::table& t) { s.axes.push_back(r.read_axis(t)); });
  r.each_table(doc, "perturb",
               [&](const toml::table& t) { s.perturb.push_back(r.read_perturb(t)); });
  check_unique(s);
  if (s.case_count() > kMaxCases)
    throw InputError(path + ": " + std::to_string(s.case_count()) + " cases; at most " +
                     std::to_string(kMaxCases));
  return s;
}

}  // namespace bs::sweep
