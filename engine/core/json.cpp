// JSON text of the program's files; see json.hpp.
#include "core/json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.hpp"

namespace bs {

namespace {

// "%.Ng" with the fewest N in [10, 17] that reads back as x; -0 as -0.0 (read back as a float).
std::string float_text(double x) {
  if (x == 0 && std::signbit(x)) return "-0.0";
  char b[40];
  for (int digits = 10; digits <= 17; ++digits) {
    std::snprintf(b, sizeof b, "%.*g", digits, x);
    if (std::strtod(b, nullptr) == x) break;
  }
  return b;
}

// A table of rows: a non-empty object whose members are all non-empty objects.
bool is_table(const Json& v) {
  if (!v.is_object() || v.empty()) return false;
  for (const auto& [key, row] : v.items())
    if (!row.is_object() || row.empty()) return false;
  return true;
}

constexpr const char* kBreak = "\n    ";  // a line break inside a nested value

std::string inline_text(const Json& v) {
  if (v.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + inline_text(v[i]);
    return out + "]";
  }
  if (!v.is_object()) return json_scalar_text(v);
  const bool table = is_table(v);
  std::string out = "{";
  bool first = true, after_table = false;
  for (const auto& [key, member] : v.items()) {
    if (table)
      out += std::string(first ? "" : ",") + kBreak;
    else if (!first)
      out += after_table ? std::string(",") + kBreak : std::string(", ");
    out += json_scalar_text(Json(key)) + ": " + inline_text(member);
    after_table = is_table(member);
    first = false;
  }
  return out + "}";
}

}  // namespace

Json json_number(double x, int digits) {
  if (!std::isfinite(x)) return nullptr;
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, x + 0.0);  // + 0.0: -0 -> 0
  return std::strtod(b, nullptr);
}

std::string json_scalar_text(const Json& v) {
  if (v.is_number_float()) {
    const double x = v.get<double>();
    return std::isfinite(x) ? float_text(x) : "null";
  }
  return v.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string json_line(const Json& v) {
  return inline_text(v);
}

std::string json_document(const Json& object) {
  if (!object.is_object() || object.empty()) return inline_text(object) + "\n";
  std::string out = "{";
  bool first = true;
  for (const auto& [key, member] : object.items()) {
    out += std::string(first ? "\n" : ",\n") + "  " + json_scalar_text(Json(key)) + ": " +
           inline_text(member);
    first = false;
  }
  return out + "\n}\n";
}

Json parse_json(const std::string& text, const std::string& source, const std::string& what) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw InputError(source + ": not " + what + " (" + e.what() + ")");
  }
}

}  // namespace bs
