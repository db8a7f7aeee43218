// Entry point of the importable extension module (build/python/buoyscope*.so):
//   PYTHONPATH=build/python /usr/bin/python3 -c "import buoyscope"
#include "registry.hpp"

PYBIND11_MODULE(buoyscope, m) {
  bs::script::bind_buoyscope(m);
  m.attr("embedded") = false;
}
