// JSON files read back with nlohmann: a file parses and its value survives dump and parse again;
// the awkward text the property tests put into a run's strings.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "common/files.hpp"

namespace bs::test {

// Quotes, backslashes, a newline, a tab, a control character and UTF-8 of 2, 3 and 4 bytes.
inline const std::string kAwkwardText =
    "say \"hi\" \\ back\\slash\nnew line\ttab \x01 caf\xc3\xa9 \xe6\xb3\xa2 \xf0\x9f\x8c\x8a";

// The value of the JSON file `path`; a test failure unless it parses and round-trips (parse,
// dump, parse gives the same value).
inline nlohmann::ordered_json expect_json_file(const std::string& path) {
  const std::string text = slurp(path);
  nlohmann::ordered_json v;
  try {
    v = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::ordered_json::exception& e) {
    ADD_FAILURE() << path << ": not JSON (" << e.what() << "):\n" << text;
    return v;
  }
  EXPECT_EQ(nlohmann::ordered_json::parse(v.dump()), v) << path;
  return v;
}

// Checks every *.json file under `dir` as expect_json_file does; returns how many there were.
inline int expect_json_files(const std::string& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".json") {
      expect_json_file(e.path().string());
      ++n;
    }
  return n;
}

}  // namespace bs::test
