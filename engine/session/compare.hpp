// Runs compared side by side: the parameters that differ between their resolved scenarios
// (the explorer's legend). GL-free.
#pragma once

#include <string>
#include <vector>

#include "core/params.hpp"

namespace bs::ui {

// Keys (in table order) whose values are not the same in every scenario; output.* (where each
// run was written) is left out. Empty for fewer than two scenarios.
std::vector<std::string> differing_keys(const std::vector<const Scenario*>& runs);

// "key = value" for each key, formatted as in scenario files.
std::vector<std::string> describe(const Scenario& s, const std::vector<std::string>& keys);

}  // namespace bs::ui
