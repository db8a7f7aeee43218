// VTK XML PolyData frames and the ParaView collection; see vtk_export.hpp.
#include "run/vtk_export.hpp"

#include <cmath>
#include <cstdio>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace bs::run {

namespace {

// One PolyData piece: points, vertices, lines, polygons, point and cell arrays.
struct Poly {
  std::vector<Vec3> points;
  std::vector<std::vector<long>> verts, lines, polys;
  std::vector<std::pair<std::string, std::vector<double>>> point_data, cell_data;

  long add(const Vec3& p) {
    points.push_back(p);
    return static_cast<long>(points.size()) - 1;
  }
};

void number(std::string& o, double x) {
  char b[32];
  const int n = std::snprintf(b, sizeof b, "%.9g", x + 0.0);
  o.append(b, static_cast<size_t>(n));
}

void array(std::string& o, const std::string& name, const std::vector<double>& v, int comps = 1) {
  o += "        <DataArray type=\"Float64\"";
  if (!name.empty()) o += " Name=\"" + name + "\"";
  if (comps > 1) o += " NumberOfComponents=\"" + std::to_string(comps) + "\"";
  o += " format=\"ascii\">\n          ";
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) o += (i % 12 == 0) ? "\n          " : " ";
    number(o, v[i]);
  }
  o += "\n        </DataArray>\n";
}

void cells(std::string& o, const char* tag, const std::vector<std::vector<long>>& c) {
  if (c.empty()) return;
  std::string conn, offs;
  long off = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    for (long id : c[i]) conn += std::to_string(id) + " ";
    off += static_cast<long>(c[i].size());
    offs += std::to_string(off) + " ";
  }
  o += std::string("      <") + tag + ">\n";
  o += "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n          " +
       conn + "\n        </DataArray>\n";
  o += "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n          " + offs +
       "\n        </DataArray>\n";
  o += std::string("      </") + tag + ">\n";
}

std::string xml(const Poly& p) {
  std::string o =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n"
      "  <PolyData>\n";
  o += "    <Piece NumberOfPoints=\"" + std::to_string(p.points.size()) + "\" NumberOfVerts=\"" +
       std::to_string(p.verts.size()) + "\" NumberOfLines=\"" + std::to_string(p.lines.size()) +
       "\" NumberOfStrips=\"0\" NumberOfPolys=\"" + std::to_string(p.polys.size()) + "\">\n";
  o += "      <PointData>\n";
  for (const auto& [n, v] : p.point_data) array(o, n, v);
  o += "      </PointData>\n      <CellData>\n";
  for (const auto& [n, v] : p.cell_data) array(o, n, v);
  o += "      </CellData>\n      <Points>\n";
  std::vector<double> xyz;
  for (const auto& q : p.points) xyz.insert(xyz.end(), {q.x(), q.y(), q.z()});
  array(o, "Points", xyz, 3);
  o += "      </Points>\n";
  cells(o, "Verts", p.verts);
  cells(o, "Lines", p.lines);
  cells(o, "Polys", p.polys);
  o += "    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return o;
}

Poly hull_piece(const FrameSnapshot& s) {
  Poly p;
  if (!s.hull) return p;
  const Mat3 R = s.orientation.toRotationMatrix();
  std::vector<double> sub;
  for (const auto& v : s.hull->vertices) {
    const Vec3 x = s.position + R * v;
    p.add(x);
    sub.push_back(x.z() < s.waves.elevation(x.x(), x.y()) ? 1.0 : 0.0);
  }
  for (const auto& t : s.hull->triangles) p.polys.push_back({t[0], t[1], t[2]});
  p.point_data.emplace_back("submerged", std::move(sub));
  return p;
}

Poly wetted_piece(const FrameSnapshot& s) {
  Poly p;
  std::vector<double> pressure, area;
  for (const auto& w : s.wetted) {
    std::vector<long> ids;
    Vec3 n = Vec3::Zero();
    for (size_t i = 0; i < w.polygon.size(); ++i) {
      ids.push_back(p.add(w.polygon[i]));
      n += w.polygon[i].cross(w.polygon[(i + 1) % w.polygon.size()]);
    }
    p.polys.push_back(std::move(ids));
    pressure.push_back(w.pressure);
    area.push_back(0.5 * n.norm());
  }
  p.cell_data.emplace_back("pressure", std::move(pressure));
  p.cell_data.emplace_back("area", std::move(area));
  return p;
}

Poly pendulum_piece(const FrameSnapshot& s) {
  Poly p;
  if (!s.pendulum) return p;
  const long a = p.add(s.pendulum_pivot), b = p.add(s.pendulum_bob);
  p.verts.push_back({b});
  p.lines.push_back({a, b});
  p.point_data.emplace_back("mass", std::vector<double>{0.0, s.pendulum_mass});
  return p;
}

// The model's free surface, or a grid of the incident sea around the hull.
Poly surface_piece(const FrameSnapshot& s) {
  Poly p;
  std::vector<double> total, incident, dist, phi, sigma;
  const FreeSurfaceSnapshot& fs = s.free_surface;
  if (!fs.nodes.empty()) {
    for (size_t i = 0; i < fs.nodes.size(); ++i) {
      const Vec3& n = fs.nodes[i];
      const double d = i < fs.disturbance_eta.size() ? fs.disturbance_eta[i] : 0.0;
      p.add(Vec3(n.x(), n.y(), n.z() + d));
      incident.push_back(n.z());
      dist.push_back(d);
      total.push_back(n.z() + d);
      phi.push_back(i < fs.disturbance_phi.size() ? fs.disturbance_phi[i] : 0.0);
      sigma.push_back(i < fs.source_strength.size() ? fs.source_strength[i] : 0.0);
    }
    for (const auto& t : fs.triangles) p.polys.push_back({t[0], t[1], t[2]});
  } else {
    const double lambda = s.waves.k > 0 ? 2 * kPi / s.waves.k : 4 * s.hull_radius;
    const double L = std::max(4 * s.hull_radius, lambda);
    const int n = std::clamp(static_cast<int>(std::ceil(2 * L / (lambda / 24))), 16, 120);
    const double h = 2 * L / n;
    const Vec2 c(std::round(s.position.x() / h) * h, std::round(s.position.y() / h) * h);
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const double x = c.x() - L + i * h, y = c.y() - L + j * h, e = s.waves.elevation(x, y);
        p.add(Vec3(x, y, e));
        incident.push_back(e);
        total.push_back(e);
        dist.push_back(0.0);
        phi.push_back(0.0);
        sigma.push_back(0.0);
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const long a = j * (n + 1) + i;
        p.polys.push_back({a, a + 1, a + n + 2, a + n + 1});
      }
  }
  p.point_data.emplace_back("elevation", std::move(total));
  p.point_data.emplace_back("incident_elevation", std::move(incident));
  p.point_data.emplace_back("disturbance_elevation", std::move(dist));
  p.point_data.emplace_back("disturbance_potential", std::move(phi));
  p.point_data.emplace_back("source_strength", std::move(sigma));
  return p;
}

Poly sources_piece(const FrameSnapshot& s) {
  Poly p;
  const FreeSurfaceSnapshot& fs = s.free_surface;
  std::vector<double> sigma;
  for (size_t i = 0; i < fs.sources.size(); ++i) {
    p.verts.push_back({p.add(fs.sources[i])});
    sigma.push_back(i < fs.source_strength.size() ? fs.source_strength[i] : 0.0);
  }
  p.point_data.emplace_back("source_strength", std::move(sigma));
  return p;
}

std::string xml_attr(const std::string& x) {
  std::string o;
  for (char c : x) {
    if (c == '&')
      o += "&amp;";
    else if (c == '"')
      o += "&quot;";
    else if (c == '<')
      o += "&lt;";
    else
      o += c;
  }
  return o;
}

}  // namespace

std::vector<VtkSeries::Piece> VtkSeries::pieces(const FrameSnapshot& s) {
  std::vector<Piece> out = {{"hull", xml(hull_piece(s))},
                            {"wetted", xml(wetted_piece(s))},
                            {"pendulum", xml(pendulum_piece(s))},
                            {"surface", xml(surface_piece(s))}};
  if (!s.free_surface.sources.empty()) out.push_back({"sources", xml(sources_piece(s))});
  return out;
}

VtkSeries::VtkSeries(std::string dir) : dir_(std::move(dir)) {
  make_dir(dir_, "the VTK folder");
}

std::vector<std::string> VtkSeries::add(const FrameSnapshot& s) {
  std::vector<std::string> written;
  char idx[16];
  std::snprintf(idx, sizeof idx, "%06ld", frames_);
  const auto ps = pieces(s);
  for (size_t i = 0; i < ps.size(); ++i) {
    const std::string file = ps[i].name + "_" + idx + ".vtp";
    write_file_atomic(dir_ + "/" + file, ps[i].xml);
    entries_.push_back({s.t, static_cast<int>(i), ps[i].name, file});
    written.push_back(dir_ + "/" + file);
  }
  ++frames_;
  if (frames_ == 1 || frames_ % 100 == 0) write_collection();
  return written;
}

std::vector<std::string> VtkSeries::files() const {
  std::vector<std::string> f = {"run.pvd"};
  for (const auto& e : entries_) f.push_back(e.file);
  return f;
}

void VtkSeries::write_collection() const {
  std::string o =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& e : entries_) {
    o += "    <DataSet timestep=\"";
    number(o, e.t);
    o += "\" group=\"\" part=\"" + std::to_string(e.part) + "\" name=\"" + xml_attr(e.name) +
         "\" file=\"" + xml_attr(e.file) + "\"/>\n";
  }
  o += "  </Collection>\n</VTKFile>\n";
  write_file_atomic(dir_ + "/run.pvd", o);
}

namespace {

class VtkSink final : public SampleSink {
 public:
  VtkSink(const Model& m, const std::string& dir, double rate)
      : series_(dir + "/vtk"),
        stride_(std::max(1L, std::lround(m.output_rate / std::max(rate, 1e-12)))) {}
  void attach(const Simulation& sim) override { sim_ = &sim; }
  void add(const Sample& s) override {
    if (sim_ && count_++ % stride_ == 0) series_.add(sim_->snapshot_at(s.t));
  }
  void finish(const Model&, const RunAnalysis&) override { series_.finish(); }
  std::vector<std::string> files() const override {
    std::vector<std::string> f;
    for (const auto& name : series_.files()) f.push_back("vtk/" + name);
    return f;
  }

 private:
  VtkSeries series_;
  const Simulation* sim_ = nullptr;
  long stride_, count_ = 0;
};

}  // namespace

SinkFactory vtk_sink(double rate) {
  return [rate](const Model& m, const std::string& dir) -> std::unique_ptr<SampleSink> {
    return std::make_unique<VtkSink>(m, dir, rate > 0 ? rate : m.output_rate);
  };
}

}  // namespace bs::run
