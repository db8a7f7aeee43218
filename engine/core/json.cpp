// JSON text of the program's files; see json.hpp.
#include "core/json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.hpp"

namespace bs {

namespace {

// "%.Ng" with the fewest N in [digits, 17] that reads back as x; -0 as -0.0 (read back as a
// float).
std::string float_text(double x, int digits) {
  if (x == 0 && std::signbit(x)) return "-0.0";
  char b[40];
  for (; digits <= 17; ++digits) {
    std::snprintf(b, sizeof b, "%.*g", digits, x);
    if (std::strtod(b, nullptr) == x) break;
  }
  return b;
}

// A table: a non-empty object of non-empty objects or array of non-empty arrays.
bool is_table(const Json& v) {
  if (v.empty() || !(v.is_object() || v.is_array())) return false;
  for (const auto& row : v)
    if (row.type() != v.type() || row.empty()) return false;
  return true;
}

constexpr const char* kBreak = "\n    ";  // a line break inside a nested value

std::string inline_text(const Json& v, int digits) {
  if (!v.is_object() && !v.is_array()) return json_scalar_text(v, digits);
  const bool table = is_table(v);
  std::string out = v.is_object() ? "{" : "[";
  bool first = true, after_table = false;
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (table)
      out += std::string(first ? "" : ",") + kBreak;
    else if (!first)
      out += after_table ? std::string(",") + kBreak : std::string(", ");
    if (v.is_object()) out += json_scalar_text(Json(it.key())) + ": ";
    out += inline_text(*it, digits);
    after_table = is_table(*it);
    first = false;
  }
  return out + (v.is_object() ? "}" : "]");
}

}  // namespace

Json json_number(double x, int digits) {
  if (!std::isfinite(x)) return nullptr;
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, x + 0.0);  // + 0.0: -0 -> 0
  return std::strtod(b, nullptr);
}

std::string json_scalar_text(const Json& v, int digits) {
  if (v.is_number_float()) {
    const double x = v.get<double>();
    return std::isfinite(x) ? float_text(x, digits) : "null";
  }
  return v.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string json_line(const Json& v, int digits) {
  return inline_text(v, digits);
}

std::string json_document(const Json& object, int digits) {
  if (!object.is_object() || object.empty()) return inline_text(object, digits) + "\n";
  std::string out = "{";
  for (auto it = object.begin(); it != object.end(); ++it)
    out += std::string(it == object.begin() ? "\n" : ",\n") + "  " +
           json_scalar_text(Json(it.key())) + ": " + inline_text(*it, digits);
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
