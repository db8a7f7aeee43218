// Hulme (1982) added mass and damping of the floating hemisphere, read from tests/data (ka ->
// {added_mass, damping}, normalized as in the files): heave (Table 1) and surge (Table 2); the
// Nemoh table has the same layout. Shared by the BIM tests. A missing file or a table without
// rows stops the test naming the file.
#pragma once

#include <cctype>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/data.hpp"

namespace bs::bim::test {

inline std::map<double, std::pair<double, double>> read_hulme(const std::string& name) {
  std::istringstream in(bs::test::read_data(name));
  std::map<double, std::pair<double, double>> m;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || !std::isdigit(static_cast<unsigned char>(line[0])))
      continue;
    std::istringstream s(line);
    double ka, a, b;
    char c1, c2;
    if (!(s >> ka >> c1 >> a >> c2 >> b) || c1 != ',' || c2 != ',')
      throw std::runtime_error(bs::test::data_path(name) + ": cannot read the row '" + line + "'");
    m[ka] = {a, b};
  }
  if (m.empty()) throw std::runtime_error(bs::test::data_path(name) + ": no rows");
  return m;
}

inline std::map<double, std::pair<double, double>> hulme() {
  return read_hulme("hulme-1982-hemisphere-heave.csv");
}

inline std::map<double, std::pair<double, double>> hulme_surge() {
  return read_hulme("hulme-1982-hemisphere-surge.csv");
}

}  // namespace bs::bim::test
