// Hulme (1982) added mass and damping of the floating hemisphere, read from the reference CSVs
// (ka -> {added_mass, damping}, normalized as in the files): heave from ../shared/reference,
// surge (Table 2) from tests/data. Shared by the BIM tests.
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace bs::bim::test {

inline std::map<double, std::pair<double, double>> read_hulme(const std::string& path) {
  std::ifstream in(path);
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

inline std::map<double, std::pair<double, double>> hulme() {
  return read_hulme(std::string(BUOYSCOPE_REFERENCE_DIR) + "/hulme-1982-hemisphere-heave.csv");
}

#ifdef BUOYSCOPE_SOURCE_DIR
inline std::map<double, std::pair<double, double>> hulme_surge() {
  return read_hulme(std::string(BUOYSCOPE_SOURCE_DIR) +
                    "/tests/data/hulme-1982-hemisphere-surge.csv");
}
#endif

}  // namespace bs::bim::test
