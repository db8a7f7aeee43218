// Hulme (1982) heave added mass and damping of the floating hemisphere, read from the reference
// CSV (ka -> {added_mass, damping}, normalized as in the file). Shared by the BIM tests.
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace bs::bim::test {

inline std::map<double, std::pair<double, double>> hulme() {
  std::ifstream in(std::string(BUOYSCOPE_REFERENCE_DIR) + "/hulme-1982-hemisphere-heave.csv");
  std::map<double, std::pair<double, double>> m;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'k') continue;
    std::istringstream s(line);
    double ka, a, b;
    char c;
    s >> ka >> c >> a >> c >> b;
    m[ka] = {a, b};
  }
  return m;
}

}  // namespace bs::bim::test
