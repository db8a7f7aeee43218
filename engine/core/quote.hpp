// String quoting for the TOML the program writes (run.manifest, render.manifest): a
// double-quoted string with backslash escapes (\" \\ \n \t \r, other control characters as
// \u00XX), a TOML basic string. JSON strings are nlohmann's (core/json.hpp).
#pragma once

#include <string>

namespace bs {

std::string quote_string(const std::string& s);

}  // namespace bs
