// Python <-> C++ conversions; see convert.hpp.
#include "script/convert.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/json.hpp"

namespace py = pybind11;

namespace bs::script {

py::object to_py(const ParamSpec& s, const ParamValue& v) {
  switch (s.kind) {
    case ParamKind::Real:
    case ParamKind::Depth:
      return py::float_(std::get<double>(v));
    case ParamKind::Int:
      return py::int_(std::get<std::int64_t>(v));
    case ParamKind::Bool:
      return py::bool_(std::get<bool>(v));
    case ParamKind::Choice:
    case ParamKind::Text:
      return py::str(std::get<std::string>(v));
    case ParamKind::VecOrWord:
      if (const auto* w = std::get_if<std::string>(&v)) return py::str(*w);
      return py::cast(std::get<std::vector<double>>(v));
    case ParamKind::Vec:
      return py::cast(std::get<std::vector<double>>(v));
    case ParamKind::Mat3: {
      const auto& m = std::get<std::vector<double>>(v);
      py::list rows;
      for (int i = 0; i < 3; ++i) rows.append(py::make_tuple(m[3 * i], m[3 * i + 1], m[3 * i + 2]));
      return py::list(rows);
    }
  }
  return py::none();
}

bool is_number(const py::handle& o) {
  if (py::isinstance<py::bool_>(o)) return false;
  return py::isinstance<py::float_>(o) || py::isinstance<py::int_>(o) ||
         py::hasattr(o, "__float__");
}

static std::vector<double> numbers(const py::handle& o, const std::string& what) {
  std::vector<double> out;
  if (py::isinstance<py::str>(o) || !py::hasattr(o, "__iter__"))
    throw InputError(what + " must be a list of numbers");
  for (auto item : o) {
    if (is_number(item)) {
      out.push_back(item.cast<double>());
    } else if (py::hasattr(item, "__iter__") && !py::isinstance<py::str>(item)) {
      for (auto x : item) {
        if (!is_number(x)) throw InputError(what + " must contain numbers only");
        out.push_back(x.cast<double>());
      }
    } else {
      throw InputError(what + " must contain numbers only");
    }
  }
  return out;
}

// Python value -> ParamValue for parameter `s` (type errors name the key and allowed values).
ParamValue from_py(const ParamSpec& s, const py::handle& o) {
  auto bad = [&]() {
    return InputError(s.key + " = " + std::string(py::repr(o)) + ": expected " + s.range_text());
  };
  switch (s.kind) {
    case ParamKind::Real:
      if (!is_number(o)) throw bad();
      return o.cast<double>();
    case ParamKind::Depth:
      if (py::isinstance<py::str>(o)) {
        if (o.cast<std::string>() == "infinite") return std::numeric_limits<double>::infinity();
        throw bad();
      }
      if (!is_number(o)) throw bad();
      return o.cast<double>();
    case ParamKind::Int: {
      if (py::isinstance<py::bool_>(o) || !py::isinstance<py::int_>(o)) {
        if (is_number(o)) {
          const double d = o.cast<double>();
          if (d == std::round(d)) return static_cast<std::int64_t>(d);
        }
        throw bad();
      }
      return o.cast<std::int64_t>();
    }
    case ParamKind::Bool:
      if (!py::isinstance<py::bool_>(o)) throw bad();
      return o.cast<bool>();
    case ParamKind::Choice:
    case ParamKind::Text:
      if (!py::isinstance<py::str>(o)) throw bad();
      return o.cast<std::string>();
    case ParamKind::VecOrWord:
      if (py::isinstance<py::str>(o)) return o.cast<std::string>();
      return numbers(o, s.key);
    case ParamKind::Vec:
    case ParamKind::Mat3:
      return numbers(o, s.key);
  }
  throw bad();
}

const ParamSpec& spec_of(const Scenario& p, const std::string& key) {
  p.value(key);  // throws "unknown parameter ... did you mean"
  return *p.table().find(key);
}

static const char* kind_str(ParamKind k) {
  switch (k) {
    case ParamKind::Real:
      return "real";
    case ParamKind::Int:
      return "int";
    case ParamKind::Bool:
      return "bool";
    case ParamKind::Choice:
      return "choice";
    case ParamKind::Text:
      return "text";
    case ParamKind::Vec:
      return "vec";
    case ParamKind::Mat3:
      return "mat3";
    case ParamKind::Depth:
      return "depth";
    case ParamKind::VecOrWord:
      return "vec_or_word";
  }
  return "?";
}

py::dict spec_dict(const ParamSpec& s) {
  py::dict d;
  d["key"] = s.key;
  d["kind"] = kind_str(s.kind);
  d["unit"] = s.unit;
  d["default"] = to_py(s, s.def);
  if (s.kind == ParamKind::Real || s.kind == ParamKind::Int || s.kind == ParamKind::Vec ||
      s.kind == ParamKind::Mat3 || s.kind == ParamKind::Depth || s.kind == ParamKind::VecOrWord) {
    d["min"] = s.min;
    d["max"] = s.max;
  }
  if (s.kind == ParamKind::Choice || s.kind == ParamKind::VecOrWord) d["choices"] = s.choices;
  d["help"] = s.help;
  d["range"] = s.range_text();
  return d;
}

Scenario load(const std::string& path, const std::vector<std::string>& sets) {
  Scenario p = Scenario::load_file(path);
  for (const auto& s : sets) p.apply_override(s);
  return p;
}

namespace {

py::object json_to_py(const Json& v) {
  switch (v.type()) {
    case Json::value_t::object: {
      py::dict d;
      for (auto it = v.begin(); it != v.end(); ++it) d[py::str(it.key())] = json_to_py(*it);
      return d;
    }
    case Json::value_t::array: {
      py::list l;
      for (const auto& e : v) l.append(json_to_py(e));
      return l;
    }
    case Json::value_t::string:
      return py::str(v.get_ref<const std::string&>());
    case Json::value_t::boolean:
      return py::bool_(v.get<bool>());
    case Json::value_t::number_integer:
      return py::int_(v.get<std::int64_t>());
    case Json::value_t::number_unsigned:
      return py::int_(v.get<std::uint64_t>());
    case Json::value_t::number_float:
      return py::float_(v.get<double>());
    default:
      return py::none();
  }
}

}  // namespace

py::object json_loads(const std::string& s) {
  return json_to_py(parse_json(s, "summary"));
}

}  // namespace bs::script
