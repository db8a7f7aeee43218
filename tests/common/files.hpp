// Files in tests: a fresh scratch folder under the build tree and a whole file read back.
// BUOYSCOPE_BINARY_DIR is defined for every test target (tests/CMakeLists.txt).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace bs::test {

// BUILD/test-tmp/NAME, emptied (removed and created again).
inline std::string fresh_tmpdir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(BUOYSCOPE_BINARY_DIR) / "test-tmp" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

// The bytes of a file ("" when it cannot be read).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace bs::test
