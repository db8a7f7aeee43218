// `buoyscope hydrostatics`: calm-water hydrostatics of the scenario's hull at its initial pose as
// JSON: volume, centre of buoyancy, waterplane, restoring coefficients, equilibrium draft for the
// total mass, the hull mesh report and the infinite-frequency added mass (source panels).
#include <iostream>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/json.hpp"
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

// The numbers as printed: 8 significant digits.
constexpr int kDigits = 8;
Json num(double x) {
  return json_number(x, kDigits);
}
Json vec(const Vec3& v) {
  return Json::array({num(v.x()), num(v.y()), num(v.z())});
}
Json mat(const Mat6& m) {
  Json rows = Json::array();
  for (int i = 0; i < 6; ++i) {
    Json row = Json::array();
    for (int j = 0; j < 6; ++j) row.push_back(num(m(i, j)));
    rows.push_back(row);
  }
  return rows;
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

  const Json j = {
      {"hull",
       {{"source", hull.from_file ? hull.file : std::string("procedural hemisphere")},
        {"faces", hull.mesh.faces.size()},
        {"vertices", hull.mesh.vertices.size()},
        {"flipped", hull.flipped},
        {"closed_volume", num(hull.props.volume)},
        {"centre_of_volume_body", vec(hull.props.centroid)},
        {"surface_area", num(hull.props.surface_area)}}},
      {"mass", num(m.total_mass())},
      {"centre_of_gravity", vec(cg_in)},
      {"displaced_volume", num(h.volume)},
      {"displaced_mass", num(m.rho * h.volume)},
      {"centre_of_buoyancy", vec(h.buoyancy_centre)},
      {"wetted_area", num(h.wetted_area)},
      {"wetted_panels", wet.count()},
      {"waterplane_area", num(h.waterplane_area)},
      {"waterplane_centroid", {num(h.waterplane_centroid.x()), num(h.waterplane_centroid.y())}},
      {"waterplane_moments",
       {{"int_y2", num(h.wp_ixx)}, {"int_x2", num(h.wp_iyy)}, {"int_xy", num(h.wp_ixy)}}},
      {"C33", num(h.stiffness(2, 2))},
      {"C44", num(h.stiffness(3, 3))},
      {"C55", num(h.stiffness(4, 4))},
      {"stiffness", mat(h.stiffness)},
      {"equilibrium",
       {{"heave", num(eq.heave)},
        {"draft", num(eq.draft)},
        {"offset_from_initial", num(eq.heave - X.z())}}},
      {"added_mass_inf", mat(A)},
      {"added_mass_asymmetry", num(am.asymmetry)}};
  std::cout << json_document(j, kDigits);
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
