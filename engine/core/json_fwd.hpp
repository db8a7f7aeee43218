// The JSON value type of the program's files, declared without nlohmann's whole header (for
// headers that only pass values on); core/json.hpp has the type and the text layout.
#pragma once

#include <nlohmann/json_fwd.hpp>

namespace bs {

// Objects keep their members in insertion order: a file's keys come out in the order written.
using Json = nlohmann::ordered_json;

}  // namespace bs
