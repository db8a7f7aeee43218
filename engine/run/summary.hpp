// Reading a run's summary.json back (the sweep table, the terminal's brief): its scalars in file
// order with nested objects flattened ("window.t0_s"), from the text or from the summary itself
// (the HDF5 run file). What each key is and its unit: the summary table
// (physics/summary_keys.hpp).
#pragma once

#include <string>
#include <vector>

#include "core/json_fwd.hpp"

namespace bs::run {

struct JsonScalar {
  std::string key;  // nested objects joined with '.'
  enum Kind { Number, String, Bool, Null } kind = Null;
  std::string text;   // the number as the files write it (core/json.hpp), the string's value,
                      // "true"/"false", ""
  double number = 0;  // Number: the value; Bool: 0/1; Null: NaN
};

// The scalars of a JSON object; an array of scalars gives key[0], key[1], ... (nested arrays
// and objects in arrays are an error). InputError naming `source` when it is not an object.
std::vector<JsonScalar> summary_scalars(const Json& object, const std::string& source);
// The same of a JSON text; InputError naming `source` on malformed text.
std::vector<JsonScalar> json_scalars(const std::string& text, const std::string& source);

}  // namespace bs::run
