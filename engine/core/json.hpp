// JSON written and read by the program (summary.json, done.json, failed.json, the JSON that
// `hydrostatics` and `decay` print): values are nlohmann JSON (ordered objects,
// core/json_fwd.hpp), written in one layout and read back by nlohmann's parser.
// The layout: a document's top-level members one a line, indented 2; nested objects and arrays
// inline ({"t0_s": 30, "t1_s": 60}, [0, 0, -0.1]), except a table - an object whose members are
// all objects (summary.json's load_means.parts) or an array whose elements are all arrays (a
// matrix) - whose rows start a line each, indented 4, as does the member after it. Strings are
// escaped by nlohmann (UTF-8 as is, bytes that are not UTF-8 as U+FFFD); a number in floating
// point is written with the fewest of `digits` (10 unless said) to 17 significant digits that
// read back as the same double (%.10g for the summary's numbers, which json_number rounds to 10
// digits), an integer as is.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/json_fwd.hpp"

namespace bs {

// x rounded to `digits` significant digits, as the file will show it (so that the value read
// back is the value held); null when not finite; -0 as 0.
Json json_number(double x, int digits = 10);
// The text of a scalar (number, string, bool, null) as the files write it.
std::string json_scalar_text(const Json& v, int digits = 10);
// One line: {"case": "c0000", "scenario_digest": "..."} (no newline at the end).
std::string json_line(const Json& v, int digits = 10);
// A document: an object in the layout above, with a newline at the end.
std::string json_document(const Json& object, int digits = 10);
// The value of a JSON text; InputError "SOURCE: not WHAT (the parser's message)" when the text
// is not JSON.
Json parse_json(const std::string& text, const std::string& source,
                const std::string& what = "valid JSON");

}  // namespace bs
