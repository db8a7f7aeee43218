// Text helpers shared by every "did you mean" message: one edit distance (Levenshtein) and the
// closest of a list of names.
#pragma once

#include <string>
#include <vector>

namespace bs {

// Insertions, deletions and substitutions that turn a into b.
size_t edit_distance(const std::string& a, const std::string& b);

// The candidate closest to name, "" when none is within max_distance edits (a candidate that
// starts with a non-empty name counts as close: "sim" -> "simulate").
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates,
                         size_t max_distance);

}  // namespace bs
