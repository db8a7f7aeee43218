// Reference data of the tests: every file lives in tests/data/ and names its source in its header
// comment. A missing or unreadable file stops the test with a message naming it.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace bs::test {

inline std::string data_path(const std::string& name) {
  return std::string(BUOYSCOPE_TEST_DATA_DIR) + "/" + name;
}

// The text of tests/data/NAME; throws (the test fails) naming the file when it cannot be read.
inline std::string read_data(const std::string& name) {
  const std::string path = data_path(name);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the test's reference data file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace bs::test
