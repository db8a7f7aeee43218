// One string quoting for the project's text outputs: a double-quoted string with backslash
// escapes (\" \\ \n \t \r, other control characters as \u00XX), valid as a JSON string and as a
// TOML basic string (summary.json, run.manifest, sweep tables).
#pragma once

#include <string>

namespace bs {

std::string quote_string(const std::string& s);

}  // namespace bs
