// Registration of the geometry layer: the [hull] panelling and mesh parameters.
#include "geometry/hull.hpp"

namespace {
const bool registered =
    (bs::register_param_group({20, "geometry", &bs::geom::declare_hull_params}), true);
}  // namespace
