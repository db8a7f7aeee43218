// Parameter table, TOML loading with validation, overrides and the resolved-file writer.
#include "core/params.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "core/types.hpp"
#include "core/version.hpp"

namespace bs {

namespace {

std::string fmt_real(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

// A number in a message, as a person writes it: 0, 1000000, 0.032, 1e-06, 2.5e+09.
std::string fmt_msg(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  if (v == 0) return "0";
  if (std::abs(v) < 1e7 && v == std::round(v)) return std::to_string(static_cast<long long>(v));
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  return std::string(buf, res.ptr);
}
std::string fmt_limit(double v) {
  if (v <= -1e299) return "-inf";
  if (v >= 1e299) return "inf";
  return fmt_msg(v);
}

const char* kind_name(ParamKind k) {
  switch (k) {
    case ParamKind::Real:
      return "a number";
    case ParamKind::Int:
      return "an integer";
    case ParamKind::Bool:
      return "true or false";
    case ParamKind::Choice:
      return "one of the listed strings";
    case ParamKind::Text:
      return "a string";
    case ParamKind::Vec:
      return "an array of numbers";
    case ParamKind::Mat3:
      return "a 3x3 array of numbers";
    case ParamKind::Depth:
      return "\"infinite\" or a number";
    case ParamKind::VecOrWord:
      return "an array of numbers or one of the listed words";
  }
  return "?";
}

std::string where(const std::string& source, const toml::source_region& r) {
  std::string s = source;
  if (r.begin.line > 0) s += ":" + std::to_string(r.begin.line);
  return s;
}

// Convert a TOML node to a value for `spec`, or throw with a message naming `loc`.
ParamValue convert(const ParamSpec& spec, const toml::node& node, const std::string& loc) {
  auto type_error = [&]() -> InputError {
    return InputError(loc + ": " + spec.key + " must be " + kind_name(spec.kind) + " (" +
                      spec.range_text() + ")");
  };
  auto number = [&](const toml::node& n) -> double {
    if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
    if (n.is_floating_point()) return n.as_floating_point()->get();
    throw type_error();
  };
  switch (spec.kind) {
    case ParamKind::Real:
      return number(node);
    case ParamKind::Depth:
      if (node.is_string()) {
        if (node.as_string()->get() == "infinite") return std::numeric_limits<double>::infinity();
        throw type_error();
      }
      return number(node);
    case ParamKind::Int:
      if (!node.is_integer()) throw type_error();
      return static_cast<std::int64_t>(node.as_integer()->get());
    case ParamKind::Bool:
      if (!node.is_boolean()) throw type_error();
      return node.as_boolean()->get();
    case ParamKind::Choice:
    case ParamKind::Text:
      if (!node.is_string()) throw type_error();
      return std::string(node.as_string()->get());
    case ParamKind::VecOrWord:
      if (node.is_string()) return std::string(node.as_string()->get());
      [[fallthrough]];
    case ParamKind::Vec: {
      const toml::array* arr = node.as_array();
      if (!arr || static_cast<int>(arr->size()) != spec.length) throw type_error();
      std::vector<double> v;
      for (const auto& e : *arr) v.push_back(number(e));
      return v;
    }
    case ParamKind::Mat3: {
      const toml::array* arr = node.as_array();
      if (!arr || arr->size() != 3) throw type_error();
      std::vector<double> v;
      for (const auto& row : *arr) {
        const toml::array* r = row.as_array();
        if (!r || r->size() != 3) throw type_error();
        for (const auto& e : *r) v.push_back(number(e));
      }
      return v;
    }
  }
  throw type_error();
}

void validate(const ParamSpec& spec, const ParamValue& v, const std::string& loc) {
  auto range_error = [&](const std::string& shown) {
    std::string hint;
    // A radians key given a number of degrees (initial_angle = 86): say so.
    if (spec.unit == "rad" && spec.kind == ParamKind::Real) {
      const double x = std::get<double>(v);
      if (std::abs(x) > spec.max && std::abs(x) <= 360.0) {
        char rad[32];
        std::snprintf(rad, sizeof rad, "%.4g", x * kPi / 180.0);
        hint = " (a value in radians; if " + fmt_msg(x) + " was meant in degrees, that is " + rad +
               " rad)";
      }
    }
    return InputError(loc + ": " + spec.key + " = " + shown +
                      " is out of range; allowed: " + spec.range_text() + hint);
  };
  auto check = [&](double x) {
    if (std::isnan(x) || x < spec.min || x > spec.max) throw range_error(fmt_msg(x));
  };
  switch (spec.kind) {
    case ParamKind::Real:
      check(std::get<double>(v));
      break;
    case ParamKind::Depth: {
      double d = std::get<double>(v);
      if (!std::isinf(d) || d < 0) check(d);
      break;
    }
    case ParamKind::Int: {
      auto i = std::get<std::int64_t>(v);
      if (static_cast<double>(i) < spec.min || static_cast<double>(i) > spec.max)
        throw range_error(std::to_string(i));
      break;
    }
    case ParamKind::Choice: {
      const auto& s = std::get<std::string>(v);
      if (std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end()) {
        const std::string best = closest_name(s, spec.choices, std::max<size_t>(2, s.size() / 3));
        throw InputError(loc + ": " + spec.key + " = \"" + s + "\" is not one of the choices" +
                         (best.empty() ? "" : " (did you mean \"" + best + "\"?)") +
                         "; allowed: " + spec.range_text());
      }
      break;
    }
    case ParamKind::VecOrWord:
      if (const auto* w = std::get_if<std::string>(&v)) {
        if (std::find(spec.choices.begin(), spec.choices.end(), *w) == spec.choices.end())
          throw range_error("\"" + *w + "\"");
        break;
      }
      [[fallthrough]];
    case ParamKind::Vec:
    case ParamKind::Mat3:
      for (double x : std::get<std::vector<double>>(v)) check(x);
      break;
    default:
      break;
  }
}

void walk(const toml::table& tbl, const std::string& prefix, const ParamTable& table,
          const std::string& source, Scenario& out) {
  for (auto&& [k, node] : tbl) {
    std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    std::string loc = where(source, k.source());
    const ParamSpec* spec = table.find(key);
    if (spec) {
      ParamValue v = convert(*spec, node, loc);
      out.set(key, v, loc);
      continue;
    }
    if (node.is_table() && table.is_section(key)) {
      walk(*node.as_table(), key, table, source, out);
      continue;
    }
    std::string msg = loc + ": unknown " + std::string(node.is_table() ? "section [" : "key '") +
                      key + (node.is_table() ? "]" : "'");
    std::string best = node.is_table() ? table.closest_section(key) : table.closest(key);
    if (!best.empty())
      msg +=
          node.is_table() ? " (did you mean [" + best + "]?)" : " (did you mean '" + best + "'?)";
    throw InputError(msg);
  }
}

}  // namespace

// ---------------------------------------------------------------------------- ParamSpec

std::string ParamSpec::section() const {
  auto p = key.rfind('.');
  return p == std::string::npos ? std::string() : key.substr(0, p);
}

std::string ParamSpec::name() const {
  auto p = key.rfind('.');
  return p == std::string::npos ? key : key.substr(p + 1);
}

std::string ParamSpec::range_text() const {
  std::string u = unit.empty() ? "" : " " + unit;
  switch (kind) {
    case ParamKind::Real:
    case ParamKind::Int:
      return "[" + fmt_limit(min) + ", " + fmt_limit(max) + "]" + u;
    case ParamKind::Depth:
      return "\"infinite\" or [" + fmt_limit(min) + ", " + fmt_limit(max) + "]" + u;
    case ParamKind::Bool:
      return "true or false";
    case ParamKind::Choice: {
      std::string s;
      for (size_t i = 0; i < choices.size(); ++i) s += (i ? ", \"" : "\"") + choices[i] + "\"";
      return s;
    }
    case ParamKind::Text:
      return "a string";
    case ParamKind::Vec:
      return std::to_string(length) + " numbers, each in [" + fmt_limit(min) + ", " +
             fmt_limit(max) + "]" + u;
    case ParamKind::Mat3:
      return "3x3 numbers, each in [" + fmt_limit(min) + ", " + fmt_limit(max) + "]" + u;
    case ParamKind::VecOrWord: {
      std::string s;
      for (size_t i = 0; i < choices.size(); ++i) s += (i ? ", \"" : "\"") + choices[i] + "\"";
      return s + " or " + std::to_string(length) + " numbers, each in [" + fmt_limit(min) + ", " +
             fmt_limit(max) + "]" + u;
    }
  }
  return "";
}

// ---------------------------------------------------------------------------- ParamTable

void ParamTable::add(ParamSpec spec) {
  if (index_.count(spec.key)) throw std::logic_error("parameter declared twice: " + spec.key);
  index_[spec.key] = specs_.size();
  specs_.push_back(std::move(spec));
}

const ParamSpec* ParamTable::find(const std::string& key) const {
  auto it = index_.find(key);
  return it == index_.end() ? nullptr : &specs_[it->second];
}

bool ParamTable::is_section(const std::string& prefix) const {
  std::string p = prefix + ".";
  return std::any_of(specs_.begin(), specs_.end(),
                     [&](const ParamSpec& s) { return s.key.compare(0, p.size(), p) == 0; });
}

std::string ParamTable::closest_section(const std::string& section) const {
  std::vector<std::string> sections;
  for (const auto& s : specs_)
    for (auto dot = s.key.find('.'); dot != std::string::npos; dot = s.key.find('.', dot + 1))
      if (std::find(sections.begin(), sections.end(), s.key.substr(0, dot)) == sections.end())
        sections.push_back(s.key.substr(0, dot));
  return closest_name(section, sections, std::max<size_t>(2, section.size() / 3));
}

std::string ParamTable::closest(const std::string& key) const {
  std::string best;
  size_t best_d = std::numeric_limits<size_t>::max();
  for (const auto& s : specs_) {
    size_t d = edit_distance(key, s.key);
    // Also compare the last component alone (a right name in the wrong section).
    auto dot = key.rfind('.');
    std::string last = dot == std::string::npos ? key : key.substr(dot + 1);
    d = std::min(d, edit_distance(last, s.name()) + 1);
    if (d < best_d) {
      best_d = d;
      best = s.key;
    }
  }
  return best_d <= std::max<size_t>(3, key.size() / 3) ? best : std::string();
}

namespace {
struct GroupRegistry {
  std::vector<ParamGroup> groups{{0, "core", &declare_core_params},
                                 {90, "render", &declare_render_params}};
  bool frozen = false;
};
GroupRegistry& group_registry() {
  static GroupRegistry r;
  return r;
}
}  // namespace

void register_param_group(const ParamGroup& g) {
  GroupRegistry& r = group_registry();
  if (r.frozen)
    throw std::logic_error("parameter group '" + g.name +
                           "' registered after the parameter table was built");
  for (const auto& e : r.groups)
    if (e.name == g.name) throw std::logic_error("parameter group registered twice: " + g.name);
  r.groups.push_back(g);
  std::stable_sort(r.groups.begin(), r.groups.end(),
                   [](const ParamGroup& a, const ParamGroup& b) { return a.rank < b.rank; });
}

const std::vector<ParamGroup>& param_groups() {
  return group_registry().groups;
}

const ParamTable& ParamTable::global() {
  static ParamTable table = [] {
    group_registry().frozen = true;
    ParamTable t;
    for (const auto& g : group_registry().groups) g.declare(t);
    return t;
  }();
  return table;
}

// ---------------------------------------------------------------------------- Scenario

Scenario::Scenario(const ParamTable& table) : table_(&table) {
  for (const auto& s : table.all()) {
    values_[s.key] = s.def;
    origins_[s.key] = "default";
  }
}

Scenario Scenario::load_file(const std::string& path, const ParamTable& table) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_string(ss.str(), path, table);
}

Scenario Scenario::load_string(const std::string& text, const std::string& source,
                               const ParamTable& table) {
  Scenario set(table);
  toml::table doc;
  try {
    doc = toml::parse(std::string_view(text), std::string_view(source));
  } catch (const toml::parse_error& e) {
    throw InputError(where(source, e.source()) +
                     ": TOML syntax error: " + std::string(e.description()));
  }
  walk(doc, "", table, source, set);
  return set;
}

void Scenario::apply_override(const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected section.key=value");
  std::string key = assignment.substr(0, eq);
  std::string val = assignment.substr(eq + 1);
  const ParamSpec* spec = table_->find(key);
  std::string loc = "--set " + assignment;
  if (!spec) {
    std::string msg = loc + ": unknown key '" + key + "'";
    std::string best = table_->closest(key);
    if (!best.empty()) msg += " (did you mean '" + best + "'?)";
    throw InputError(msg);
  }
  toml::table doc;
  try {
    const std::string doc_text = "v = " + val;
    doc = toml::parse(std::string_view(doc_text), std::string_view("--set"));
  } catch (const toml::parse_error&) {
    bool stringy = spec->kind == ParamKind::Choice || spec->kind == ParamKind::Text ||
                   spec->kind == ParamKind::Depth || spec->kind == ParamKind::VecOrWord;
    if (!stringy || val.empty() || val.find_first_of("\"'\n") != std::string::npos)
      throw InputError(
          loc + ": value is not valid TOML (strings need quotes); allowed: " + spec->range_text());
    doc = toml::table{{"v", val}};  // bare word for a string parameter
  }
  const toml::node* node = doc.get("v");
  set(key, convert(*spec, *node, loc), loc);
}

void Scenario::set_toml(const std::string& key, const std::string& toml_value,
                        const std::string& origin) {
  const ParamSpec& spec = spec_or_throw(key);
  toml::table doc;
  try {
    const std::string doc_text = "v = " + toml_value;
    doc = toml::parse(std::string_view(doc_text), std::string_view(origin));
  } catch (const toml::parse_error&) {
    throw InputError(origin + ": " + key + " = " + toml_value +
                     ": not a TOML value; allowed: " + spec.range_text());
  }
  set(key, convert(spec, *doc.get("v"), origin), origin);
}

void Scenario::set(const std::string& key, const ParamValue& v, const std::string& origin) {
  const ParamSpec& spec = spec_or_throw(key);
  // Accept an integer where a real is declared (scripts pass Python ints).
  ParamValue val = v;
  if ((spec.kind == ParamKind::Real || spec.kind == ParamKind::Depth) &&
      std::holds_alternative<std::int64_t>(v))
    val = static_cast<double>(std::get<std::int64_t>(v));
  const bool numbers = std::holds_alternative<std::vector<double>>(val);
  if (val.index() != spec.def.index() &&
      !(spec.kind == ParamKind::VecOrWord && (numbers || std::holds_alternative<std::string>(val))))
    throw InputError(origin + ": " + key + " must be " + kind_name(spec.kind) + " (" +
                     spec.range_text() + ")");
  if ((spec.kind == ParamKind::Vec || (spec.kind == ParamKind::VecOrWord && numbers)) &&
      static_cast<int>(std::get<std::vector<double>>(val).size()) != spec.length)
    throw InputError(origin + ": " + key + " needs " + std::to_string(spec.length) + " numbers");
  if (spec.kind == ParamKind::Mat3 && std::get<std::vector<double>>(val).size() != 9)
    throw InputError(origin + ": " + key + " needs a 3x3 array");
  validate(spec, val, origin);
  values_[key] = val;
  origins_[key] = origin;
}

const ParamSpec& Scenario::spec_or_throw(const std::string& key) const {
  const ParamSpec* s = table_->find(key);
  if (!s) {
    std::string msg = "unknown parameter '" + key + "'";
    std::string best = table_->closest(key);
    if (!best.empty()) msg += " (did you mean '" + best + "'?)";
    throw InputError(msg);
  }
  return *s;
}

const ParamValue& Scenario::value(const std::string& key) const {
  spec_or_throw(key);
  return values_.at(key);
}

double Scenario::real(const std::string& key) const {
  return std::get<double>(value(key));
}
std::int64_t Scenario::integer(const std::string& key) const {
  return std::get<std::int64_t>(value(key));
}
bool Scenario::flag(const std::string& key) const {
  return std::get<bool>(value(key));
}
const std::string& Scenario::text(const std::string& key) const {
  return std::get<std::string>(value(key));
}
const std::vector<double>& Scenario::vec(const std::string& key) const {
  return std::get<std::vector<double>>(value(key));
}
std::string Scenario::word(const std::string& key) const {
  const auto* w = std::get_if<std::string>(&value(key));
  return w ? *w : std::string();
}
std::string Scenario::origin(const std::string& key) const {
  return origins_.at(key);
}
bool Scenario::is_default(const std::string& key) const {
  return origins_.at(key) == "default";
}

std::string Scenario::format_value(const ParamSpec& spec, const ParamValue& v) {
  std::ostringstream o;
  switch (spec.kind) {
    case ParamKind::Real:
      o << fmt_real(std::get<double>(v));
      break;
    case ParamKind::Depth: {
      double d = std::get<double>(v);
      if (std::isinf(d))
        o << "\"infinite\"";
      else
        o << fmt_real(d);
      break;
    }
    case ParamKind::Int:
      o << std::get<std::int64_t>(v);
      break;
    case ParamKind::Bool:
      o << (std::get<bool>(v) ? "true" : "false");
      break;
    case ParamKind::VecOrWord:
      if (std::holds_alternative<std::vector<double>>(v)) {
        const auto& a = std::get<std::vector<double>>(v);
        o << "[";
        for (size_t i = 0; i < a.size(); ++i) o << (i ? ", " : "") << fmt_real(a[i]);
        o << "]";
        break;
      }
      [[fallthrough]];
    case ParamKind::Choice:
    case ParamKind::Text: {
      o << '"';
      for (char c : std::get<std::string>(v)) {
        if (c == '"' || c == '\\') o << '\\';
        o << c;
      }
      o << '"';
      break;
    }
    case ParamKind::Vec: {
      const auto& a = std::get<std::vector<double>>(v);
      o << "[";
      for (size_t i = 0; i < a.size(); ++i) o << (i ? ", " : "") << fmt_real(a[i]);
      o << "]";
      break;
    }
    case ParamKind::Mat3: {
      const auto& a = std::get<std::vector<double>>(v);
      o << "[";
      for (int r = 0; r < 3; ++r) {
        o << (r ? ", [" : "[");
        for (int c = 0; c < 3; ++c) o << (c ? ", " : "") << fmt_real(a[3 * r + c]);
        o << "]";
      }
      o << "]";
      break;
    }
  }
  return o.str();
}

std::string Scenario::to_toml(bool with_help) const {
  std::ostringstream o;
  if (with_help)
    o << "# buoyscope resolved scenario: every parameter, defaults included.\n"
         "# Loading this file reproduces the run exactly. Written by "
      << provenance_line() << ".\n";
  // Group by section in declaration order of first appearance.
  std::vector<std::string> sections;
  for (const auto& s : table_->all())
    if (std::find(sections.begin(), sections.end(), s.section()) == sections.end())
      sections.push_back(s.section());
  for (const auto& sec : sections) {
    o << "\n[" << sec << "]\n";
    for (const auto& s : table_->all()) {
      if (s.section() != sec) continue;
      o << s.name() << " = " << format_value(s, values_.at(s.key));
      if (with_help) o << "  # " << (s.unit.empty() ? "" : "[" + s.unit + "] ") << s.help;
      o << "\n";
    }
  }
  return o.str();
}

void Scenario::write_file(const std::string& path) const {
  write_file_atomic(path, to_toml());
}

}  // namespace bs
