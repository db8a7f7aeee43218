// `buoyscope hydrostatics`: calm-water hydrostatics of the scenario's hull at its initial pose as
// JSON: volume, centre of buoyancy, waterplane, restoring coefficients, equilibrium draft for the
// total mass, the hull mesh report and the infinite-frequency added mass (source panels).
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "core/error.hpp"
#include "geometry/hull.hpp"
#include "hydro/added_mass.hpp"
#include "hydro/fk_model.hpp"
#include "hydro/hydrostatics.hpp"

namespace bs::app {
namespace {

const char* kDescription =
    "Prints JSON for the hull ([hull] shape, panelling or mesh file) at its initial pose in\n"
    "calm water (body origin at initial.position, attitude initial.euler_deg):\n"
    "  hull: faces, closed volume and its centre (body frame), source (procedural or file)\n"
    "  displaced_volume (m^3), centre_of_buoyancy (inertial), wetted_area, waterplane_area,\n"
    "  waterplane_centroid, waterplane second moments about the body origin,\n"
    "  stiffness C33 (N/m), C44, C55 (N m/rad) and the full 6x6 matrix (about the body origin),\n"
    "  equilibrium: body-origin heave at which the total mass floats, and the draft,\n"
    "  added_mass_inf: 6x6 infinite-frequency added mass (body frame, about the body origin,\n"
    "  phi = 0 on z = 0), with its raw asymmetry.\n";

std::string vec(const Vec3& v) {
  std::ostringstream o;
  o.precision(8);
  o << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return o.str();
}
std::string mat(const Mat6& m) {
  std::ostringstream o;
  o.precision(8);
  o << "[";
  for (int i = 0; i < 6; ++i) {
    o << (i ? ",\n    [" : "\n    [");
    for (int j = 0; j < 6; ++j) o << (j ? ", " : "") << m(i, j);
    o << "]";
  }
  o << "]";
  return o.str();
}

int run(Args& args) {
  auto sets = args.values("--set");
  std::string scenario = args.positional("SCENARIO");
  args.finish();
  Scenario p = load_scenario(scenario, sets);
  Model m = Model::build(p, scenario);
  geom::HullPanels hull = geom::build_hull_panels(p, scenario);
  const Mat3 R =
      quat_from_euler(m.init_euler.x(), m.init_euler.y(), m.init_euler.z()).toRotationMatrix();
  const Vec3 X = m.init_position;
  std::vector<Vec3> pts;
  hydro::transform_points(hull.mesh.vertices, R, X, pts);
  hydro::WetSurface wet;
  hydro::clip_mesh(pts, hull.mesh.faces, hydro::PlaneLevel(), wet);
  // Centre of gravity of hull + pendulum (body frame -> inertial).
  Vec3 cg = m.hull.mass * m.hull.cg;
  if (m.pendulum.enabled) cg += m.pendulum.mass * m.pendulum.position(m.pendulum.initial_angle);
  cg /= m.total_mass();
  const Vec3 cg_in = X + R * cg;
  hydro::Hydrostatics h =
      hydro::calm_water_hydrostatics(wet, X, m.rho, m.gravity, m.total_mass(), cg_in);
  hydro::Equilibrium eq = hydro::equilibrium_heave(hull.mesh, R, X, m.rho, m.total_mass());
  hydro::InfluenceOptions io;
  io.image = true;
  io.far_factor = p.real("hydro.far_field_factor");
  const hydro::CurvedHull curved = hydro::make_curved_hull(hull.mesh);
  hydro::CurvedWet cw;
  cw.build(wet, curved, R, X);
  io.curved = &cw;
  hydro::AddedMassResult am = hydro::added_mass(wet, X, m.rho, io);
  const Mat6 A = hydro::to_body_axes(am.matrix, R);

  std::ostringstream o;
  o.precision(8);
  o << "{\n  \"hull\": {\"source\": \""
    << (hull.from_file ? hull.file : std::string("procedural hemisphere"))
    << "\", \"faces\": " << hull.mesh.faces.size()
    << ", \"vertices\": " << hull.mesh.vertices.size()
    << ", \"flipped\": " << (hull.flipped ? "true" : "false")
    << ", \"closed_volume\": " << hull.props.volume
    << ", \"centre_of_volume_body\": " << vec(hull.props.centroid)
    << ", \"surface_area\": " << hull.props.surface_area << "},\n";
  o << "  \"mass\": " << m.total_mass() << ",\n  \"centre_of_gravity\": " << vec(cg_in) << ",\n";
  o << "  \"displaced_volume\": " << h.volume << ",\n  \"displaced_mass\": " << m.rho * h.volume
    << ",\n  \"centre_of_buoyancy\": " << vec(h.buoyancy_centre)
    << ",\n  \"wetted_area\": " << h.wetted_area << ",\n  \"wetted_panels\": " << wet.count()
    << ",\n  \"waterplane_area\": " << h.waterplane_area << ",\n  \"waterplane_centroid\": ["
    << h.waterplane_centroid.x() << ", " << h.waterplane_centroid.y()
    << "],\n  \"waterplane_moments\": {\"int_y2\": " << h.wp_ixx << ", \"int_x2\": " << h.wp_iyy
    << ", \"int_xy\": " << h.wp_ixy << "},\n";
  o << "  \"C33\": " << h.stiffness(2, 2) << ",\n  \"C44\": " << h.stiffness(3, 3)
    << ",\n  \"C55\": " << h.stiffness(4, 4) << ",\n  \"stiffness\": " << mat(h.stiffness) << ",\n";
  o << "  \"equilibrium\": {\"heave\": " << eq.heave << ", \"draft\": " << eq.draft
    << ", \"offset_from_initial\": " << eq.heave - X.z() << "},\n";
  o << "  \"added_mass_inf\": " << mat(A) << ",\n  \"added_mass_asymmetry\": " << am.asymmetry
    << "\n}\n";
  std::cout << o.str();
  return 0;
}

Register reg({"hydrostatics",
              "calm-water hydrostatics and added mass of the hull (JSON)",
              "SCENARIO.toml",
              kDescription,
              {set_option()},
              run});

}  // namespace
}  // namespace bs::app
