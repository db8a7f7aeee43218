// The "weak-scatterer" HydroModel; see bim_model.hpp.
#include "bim/bim_model.hpp"

#include "bim/studies.hpp"
#include "bim/weak_scatterer.hpp"
#include "core/error.hpp"
#include "hydro/added_mass.hpp"
#include "hydro/options.hpp"
#include "physics/model.hpp"
#include "scene/snapshot.hpp"

namespace bs::bim {
namespace {

BodyState body_state(const BodyKinematics& k) {
  BodyState b;
  b.t = k.t;
  b.x = k.position;
  b.R = k.R;
  b.V = k.R * k.v;
  b.W = k.R * k.w;
  return b;
}

class WeakScattererModel final : public HydroModel {
 public:
  explicit WeakScattererModel(const Model& m) {
    const Scenario& p = m.params;
    const geom::PanelMesh& hull = m.hull.geometry->mesh;
    StudyConfig c;
    // Grid hole: the largest horizontal distance of an underwater hull vertex from the axis.
    c.radius = 0;
    for (const Vec3& v : hull.vertices)
      if (v.z() <= 1e-9) c.radius = std::max(c.radius, v.head<2>().norm());
    if (!(c.radius > 0)) c.radius = m.hull.radius;
    c.rho = m.rho;
    c.g = m.gravity;
    try {
      apply_params(p, c);
    } catch (const InputError& e) {
      throw InputError(m.source + ": " + e.what());
    }
    if (std::isfinite(m.depth))
      throw InputError(m.source +
                       ": hydro.model = \"weak-scatterer\" needs deep water "
                       "(waves.depth = inf); the BIM has no bottom boundary");
    // Grid spacing from the incident wave frequency (calm water: the scenario's frequency).
    const double omega = 2 * kPi * m.wave_spec.frequency_hz;
    BimOptions o = make_options(c, omega);
    const hydro::DragOptions drag = hydro::drag_options(m);
    const hydro::IncidentPressureOptions pressure = hydro::pressure_options(m);
    o.drag = true;
    o.drag_cd = drag.cd;
    o.drag_rot = drag.c_rot;
    o.drag_model = drag.model;
    o.far_field_centre = m.init_position.head<2>();
    o.fk_quadratic = pressure.quadratic;
    o.quadrature_degree = pressure.degree;
    o.incident_terms = p.flag("hydro.bim.incident_terms");
    o.added_mass_rate = p.flag("hydro.bim.added_mass_rate");
    o.disturbance_quadratic = p.flag("hydro.bim.disturbance_quadratic");
    o.added_mass_rate_current = p.text("hydro.bim.added_mass_rate_scheme") == "current";
    o.memory_rate_following = p.text("hydro.bim.memory_rate") == "following";
    o.memory_rate_reciprocal = p.text("hydro.bim.memory_rate") == "reciprocal";
    o.impulsive_convective = p.text("hydro.bim.impulsive_velocity") == "convective";
    bim_ = std::make_unique<WeakScatterer>(o, m.waves, &hull);
    const double dt = m.dt;
    if (dt > bim_->max_time_step())
      throw InputError(m.source + ": solver time step " + std::to_string(dt) +
                       " s is above the stability limit " + std::to_string(bim_->max_time_step()) +
                       " s of the weak-scatterer free-surface grid (smallest spacing " +
                       std::to_string(bim_->grid().min_spacing()) +
                       " m); raise solver.steps_per_period or hydro.bim.near_spacing");
    if (bim_->grid().size() > 40000)
      throw InputError(m.source + ": [hydro.bim] gives " + std::to_string(bim_->grid().size()) +
                       " free-surface nodes (more than 40000); lower nodes_per_wavelength, "
                       "inner_radius or beach_width");
  }
  std::string name() const override { return "weak-scatterer"; }
  bool expensive() const override { return true; }
  std::vector<LoadPart> load_parts() const override {
    const bool q = bim_->options().disturbance_quadratic;
    const std::string when = q ? "" : " (not applied: hydro.bim.disturbance_quadratic = false)";
    return {{"hydrostatic", true, "-rho g z on the wetted surface (clipped at the incident wave)"},
            {"froude_krylov", true, "incident-wave pressure on the wetted surface"},
            {"memory", true, "diffraction and radiation memory pressure p_MEM (eq. 4.16)"},
            {"impulsive_velocity", true,
             "velocity part of the impulsive pressure: coupling b nu (eq. 4.18) and the "
             "incident-impulsive cross term"},
            {"added_mass_rate", true, "-(dA/dt) nu from the change of the wetted surface"},
            {"drag", true, "viscous drag (hydro.drag_*)"},
            {"waterline_disturbance", q,
             "pressure band between the incident and the disturbed waterline" + when},
            {"velocity_squared", q, "the disturbance-squared pressure -rho/2 |grad phi1|^2" + when},
            {"far_field", false,
             "not applied: momentum flux through a control circle (hydro.bim.far_field_radius)"}};
  }
  int state_size() const override { return bim_->state_size(); }
  void initial_state(double* y) const override {
    for (int i = 0; i < bim_->state_size(); ++i) y[i] = 0;
  }

  void evaluate(const BodyKinematics& k, const double* y, HydroOutput& out, double* ydot) override {
    const BodyState b = body_state(k);
    if (!masked_) {
      bim_->update_mask(b);
      masked_ = true;
    }
    BimLoads L;
    bim_->evaluate(b, y, ydot, &L);
    out = HydroOutput{};
    out.wrench = hydro::wrench_to_body(L.total(), k.R);
    out.added_mass = hydro::to_body_axes(L.added_mass, k.R);
    out.wrench_hydrostatic = hydro::wrench_to_body(L.hydrostatic, k.R);
    out.wrench_froude_krylov = hydro::wrench_to_body(L.froude_krylov, k.R);
    out.wrench_damping = hydro::wrench_to_body(L.drag, k.R);
    auto force = [&](const Vec3& f) {
      Vec6 w;
      w << f, Vec3::Zero();
      return hydro::wrench_to_body(w, k.R);
    };
    out.parts = {out.wrench_hydrostatic,
                 out.wrench_froude_krylov,
                 hydro::wrench_to_body(L.memory, k.R),
                 hydro::wrench_to_body(L.coupling + L.impulsive_incident, k.R),
                 hydro::wrench_to_body(L.added_mass_rate, k.R),
                 out.wrench_damping,
                 hydro::wrench_to_body(L.waterline_disturbance, k.R),
                 hydro::wrench_to_body(L.velocity_squared, k.R),
                 force(L.far_field)};
    out.wetted_area = L.wetted_area;
    out.displaced_volume = L.volume;
  }

  void on_step_accepted(const BodyKinematics& k, double* y) override {
    const BodyState b = body_state(k);
    if (!masked_) {
      bim_->update_mask(b);
      masked_ = true;
    }
    bim_->accept(b, y);
  }

  struct Memo final : HydroMemo {
    BimMemo bim;
  };
  std::shared_ptr<const HydroMemo> memo() const override {
    auto m = std::make_shared<Memo>();
    m->bim = bim_->memo();
    return m;
  }
  void restore(const BodyKinematics& k, const double*, const HydroMemo* memo) override {
    const auto* m = dynamic_cast<const Memo*>(memo);
    bim_->restore(body_state(k), m ? &m->bim : nullptr);
    masked_ = true;
  }

  void fill_snapshot(const BodyKinematics& k, const double* y, FrameSnapshot& s) const override {
    const FreeSurfaceGrid& g = bim_->grid();
    const Waves& w = bim_->waves();
    FreeSurfaceSnapshot& fs = s.free_surface;
    // Active nodes only (the ones inside the waterline carry no unknowns), renumbered.
    const int N = g.size();
    const std::vector<char>& act = bim_->active();
    std::vector<int> id(N, -1);
    fs = FreeSurfaceSnapshot{};
    for (int i = 0; i < N; ++i) {
      if (!act[i]) continue;
      id[i] = static_cast<int>(fs.nodes.size());
      const Vec2 p = k.position.head<2>() + g.offset(i);
      fs.nodes.emplace_back(p.x(), p.y(), w.elevation(p.x(), p.y(), k.t));
      fs.sources.push_back(fs.nodes.back() + Vec3(0, 0, g.desing(i)));
      fs.disturbance_eta.push_back(y[i]);
      fs.disturbance_phi.push_back(y[N + i]);
      fs.source_strength.push_back(bim_->source_strength(id[i]));
    }
    for (const auto& c : g.cells()) {
      const int a = id[c[0]], b = id[c[1]], cc = id[c[2]], d = id[c[3]];
      if (a >= 0 && b >= 0 && cc >= 0) fs.triangles.push_back({a, b, cc});
      if (a >= 0 && cc >= 0 && d >= 0) fs.triangles.push_back({a, cc, d});
    }
    const hydro::WetSurface& wet = bim_->wet();
    const std::vector<double>& pr = bim_->panel_pressure();
    s.wetted.clear();
    for (int p = 0; p < wet.count(); ++p) {
      WettedPanel wp;
      wp.polygon = wet.polygon(p);
      wp.pressure = p < static_cast<int>(pr.size()) ? pr[p] : 0.0;
      s.wetted.push_back(std::move(wp));
    }
  }

 private:
  std::unique_ptr<WeakScatterer> bim_;
  bool masked_ = false;
};

}  // namespace

std::unique_ptr<HydroModel> make_weak_scatterer_model(const Model& m) {
  return std::make_unique<WeakScattererModel>(m);
}

}  // namespace bs::bim
