// summary.json read back; see summary.hpp.
#include "run/summary.hpp"

#include <limits>

#include "core/error.hpp"
#include "core/json.hpp"

namespace bs::run {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw InputError(source + ": not a valid summary (" + what + ")");
}

void flatten(const Json& v, const std::string& key, bool in_array, const std::string& source,
             std::vector<JsonScalar>& out) {
  if (in_array && (v.is_array() || v.is_object())) fail(source, "nested arrays are not read");
  if (v.is_object()) {
    for (const auto& [k, member] : v.items())
      flatten(member, key.empty() ? k : key + "." + k, false, source, out);
    return;
  }
  if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i)
      flatten(v[i], key + "[" + std::to_string(i) + "]", true, source, out);
    return;
  }
  JsonScalar s;
  s.key = key;
  if (v.is_string()) {
    s.kind = JsonScalar::String;
    s.text = v.get<std::string>();
  } else if (v.is_boolean()) {
    s.kind = JsonScalar::Bool;
    s.text = v.get<bool>() ? "true" : "false";
    s.number = v.get<bool>() ? 1 : 0;
  } else if (v.is_null()) {
    s.number = std::numeric_limits<double>::quiet_NaN();
  } else {
    s.kind = JsonScalar::Number;
    s.text = json_scalar_text(v);
    s.number = v.get<double>();
  }
  out.push_back(std::move(s));
}

}  // namespace

std::vector<JsonScalar> summary_scalars(const Json& object, const std::string& source) {
  if (!object.is_object()) fail(source, "not a JSON object");
  std::vector<JsonScalar> out;
  flatten(object, "", false, source, out);
  return out;
}

std::vector<JsonScalar> json_scalars(const std::string& text, const std::string& source) {
  return summary_scalars(parse_json(text, source, "a valid summary"), source);
}

}  // namespace bs::run
