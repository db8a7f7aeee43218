// Python <-> C++ conversions shared by the binding files: parameter values (checked against their
// declarations, errors naming the key and the allowed values), the parameter table as dicts, JSON.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "core/params.hpp"

namespace bs::script {

pybind11::object to_py(const ParamSpec& s, const ParamValue& v);
bool is_number(const pybind11::handle& o);
// Python value -> ParamValue for parameter `s` (type errors name the key and allowed values).
ParamValue from_py(const ParamSpec& s, const pybind11::handle& o);
// The declaration of `key` (InputError "unknown parameter ... did you mean").
const ParamSpec& spec_of(const Scenario& p, const std::string& key);
pybind11::dict spec_dict(const ParamSpec& s);
Scenario load(const std::string& path, const std::vector<std::string>& sets);
// A JSON text (a summary.json) as Python values, read by nlohmann's parser: dict (in the file's
// order), list, str, int (a number written without a fraction or exponent), float, bool, None.
pybind11::object json_loads(const std::string& s);

}  // namespace bs::script
