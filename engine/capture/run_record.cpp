// Recorded-run writer and reader (format in run_record.hpp).
#include "capture/run_record.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace bs::capture {

namespace {

constexpr char kMagic[9] = "BSREC001";
constexpr std::uint32_t kVersion = 2;

struct Out {
  std::vector<unsigned char> b;
  template <class T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    b.insert(b.end(), p, p + sizeof(T));
  }
  void d(double v) { put(v); }
  void v3(const Vec3& v) { d(v.x()), d(v.y()), d(v.z()); }
  void u32(std::uint32_t v) { put(v); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  }
  void vecs(const std::vector<Vec3>& v) {
    u32(static_cast<std::uint32_t>(v.size()));
    for (const auto& x : v) v3(x);
  }
  void reals(const std::vector<double>& v) {
    u32(static_cast<std::uint32_t>(v.size()));
    for (double x : v) d(x);
  }
  void tris(const std::vector<std::array<int, 3>>& t) {
    u32(static_cast<std::uint32_t>(t.size()));
    for (const auto& x : t)
      for (int k = 0; k < 3; ++k) put(static_cast<std::int32_t>(x[static_cast<size_t>(k)]));
  }
};

struct In {
  const unsigned char* p;
  const unsigned char* end;
  std::string where;
  template <class T>
  T get() {
    if (p + sizeof(T) > end) throw InputError(where + ": record ends early (corrupt file)");
    T v;
    std::memcpy(&v, p, sizeof(T));
    p += sizeof(T);
    return v;
  }
  double d() { return get<double>(); }
  Vec3 v3() {
    const double x = d(), y = d(), z = d();
    return Vec3(x, y, z);
  }
  std::uint32_t count(size_t item) {
    const auto n = get<std::uint32_t>();
    if (static_cast<size_t>(end - p) < n * item)
      throw InputError(where + ": count larger than the record (corrupt file)");
    return n;
  }
  std::string str() {
    const auto n = count(1);
    std::string s(reinterpret_cast<const char*>(p), n);
    p += n;
    return s;
  }
  std::vector<Vec3> vecs() {
    std::vector<Vec3> v(count(24));
    for (auto& x : v) x = v3();
    return v;
  }
  std::vector<double> reals() {
    std::vector<double> v(count(8));
    for (auto& x : v) x = d();
    return v;
  }
  std::vector<std::array<int, 3>> tris() {
    std::vector<std::array<int, 3>> t(count(12));
    for (auto& x : t)
      for (auto& k : x) k = get<std::int32_t>();
    return t;
  }
};

void write_all(std::FILE* f, const void* p, size_t n, const std::string& path) {
  if (std::fwrite(p, 1, n, f) != n) throw InputError(path + ": write failed (disk full?)");
}

void write_record(std::FILE* f, char tag, const Out& o, const std::string& path) {
  const auto len = static_cast<std::uint64_t>(o.b.size());
  write_all(f, &tag, 1, path);
  write_all(f, &len, 8, path);
  write_all(f, o.b.data(), o.b.size(), path);
}

}  // namespace

RunRecorder::RunRecorder(const std::string& run_dir, double fps)
    : path_(run_dir + "/" + kRecordFile), fps_(fps) {
  if (!(fps > 0)) throw InputError(path_ + ": recording needs render.fps > 0");
  file_ = std::make_unique<AtomicFile>(path_);
  f_ = file_->get();
  write_all(f_, kMagic, 8, path_);
  write_all(f_, &kVersion, 4, path_);
  write_all(f_, &fps_, 8, path_);
  const std::uint32_t reserved = 0;
  write_all(f_, &reserved, 4, path_);
}

RunRecorder::~RunRecorder() {
  try {
    finish();
  } catch (...) {
  }
}

void RunRecorder::finish() {
  if (!f_) return;
  f_ = nullptr;
  file_->commit();
}

void RunRecorder::add(const FrameSnapshot& s) {
  if (!f_) throw std::logic_error("RunRecorder::add after finish");
  if (s.hull && s.hull.get() != last_hull_) {
    Out h;
    h.vecs(s.hull->vertices);
    h.tris(s.hull->triangles);
    write_record(f_, 'H', h, path_);
    last_hull_ = s.hull.get();
  }
  Out o;
  const auto& fs = s.free_surface;
  const bool tris_follow = frames_ == 0 || fs.triangles != last_tris_;
  o.put(static_cast<std::uint8_t>(tris_follow));
  if (tris_follow) {
    o.tris(fs.triangles);
    last_tris_ = fs.triangles;
  }
  o.d(s.t);
  o.v3(s.position);
  o.d(s.orientation.w()), o.d(s.orientation.x()), o.d(s.orientation.y()), o.d(s.orientation.z());
  o.d(s.hull_radius);
  o.put(static_cast<std::uint8_t>(s.pendulum));
  o.v3(s.pendulum_pivot), o.v3(s.pendulum_bob), o.v3(s.pendulum_axis);
  o.d(s.pendulum_mass), o.d(s.eta7), o.d(s.eta7_dot);
  o.d(s.waves.amplitude), o.d(s.waves.k), o.d(s.waves.omega);
  o.d(s.waves.direction.x()), o.d(s.waves.direction.y()), o.d(s.waves.t);
  o.u32(static_cast<std::uint32_t>(s.waves.components.size()));
  for (const auto& c : s.waves.components) {
    o.d(c.amplitude), o.d(c.k), o.d(c.omega);
    o.d(c.direction.x()), o.d(c.direction.y()), o.d(c.phase);
  }
  o.d(s.wave_frequency_hz), o.d(s.wave_amplitude), o.d(s.clutch_torque);
  o.d(s.pto_power), o.d(s.mean_power), o.d(s.energy_absorbed);
  o.str(s.hydro_model);
  o.vecs(s.markers);
  o.put(static_cast<std::int32_t>(fs.nx));
  o.put(static_cast<std::int32_t>(fs.ny));
  o.vecs(fs.nodes);
  o.vecs(fs.sources);
  o.reals(fs.disturbance_eta);
  o.reals(fs.disturbance_phi);
  o.u32(static_cast<std::uint32_t>(s.wetted.size()));
  for (const auto& w : s.wetted) {
    o.vecs(w.polygon);
    o.d(w.pressure);
  }
  write_record(f_, 'F', o, path_);
  ++frames_;
}

void RunRecorder::advance(Simulation& sim, double t_end, double rate,
                          const std::function<void(const Sample&)>& on_sample, bool include_start) {
  // Frame times k / fps up to t_end; the solver steps are the same as one advance_to(t_end)
  // because advance_to never shortens a step and keeps its sample counter between calls.
  for (;;) {
    const double tk = static_cast<double>(next_k_) / fps_;
    if (tk > t_end + 1e-12 * std::max(1.0, t_end)) break;
    sim.advance_to(tk, rate, on_sample, include_start);
    include_start = false;
    add(sim.snapshot_at(tk));
    ++next_k_;
  }
  sim.advance_to(t_end, rate, on_sample, include_start);
}

RunReader::RunReader(const std::string& run_dir) : path_(run_dir + "/" + kRecordFile) {
  f_.reset(std::fopen(path_.c_str(), "rb"));
  if (!f_)
    throw InputError(path_ +
                     ": no recorded run here (record one with `buoyscope simulate "
                     "SCENARIO --record --out " +
                     run_dir + "`)");
  char magic[8];
  std::uint32_t version = 0, reserved = 0;
  if (std::fread(magic, 1, 8, f_.get()) != 8 || std::memcmp(magic, kMagic, 8) != 0)
    throw InputError(path_ + ": not a buoyscope recording (bad magic)");
  if (std::fread(&version, 4, 1, f_.get()) != 1 || version < 1 || version > kVersion)
    throw InputError(path_ + ": unsupported recording version " + std::to_string(version));
  version_ = version;
  if (std::fread(&fps_, 8, 1, f_.get()) != 1 || std::fread(&reserved, 4, 1, f_.get()) != 1 ||
      !(fps_ > 0))
    throw InputError(path_ + ": corrupt header");
  // Index the records; stop at a truncated tail (interrupted recording).
  std::fseek(f_.get(), 0, SEEK_END);
  const long size = std::ftell(f_.get());
  long at = 24;
  long hull = -1, tris = -1;  // latest hull record, latest frame carrying triangles
  while (at + 9 <= size) {
    std::fseek(f_.get(), at, SEEK_SET);
    char tag;
    std::uint64_t len;
    unsigned char flag = 0;
    if (std::fread(&tag, 1, 1, f_.get()) != 1 || std::fread(&len, 8, 1, f_.get()) != 1) break;
    if (len > static_cast<std::uint64_t>(size - at - 9)) break;
    if (tag == 'H') {
      hull = at;
    } else if (tag == 'F') {
      if (len == 0 || std::fread(&flag, 1, 1, f_.get()) != 1) break;
      if (flag) tris = static_cast<long>(offsets_.size());
      offsets_.push_back(at);
      hull_before_.push_back(hull);
      tris_before_.push_back(tris);
    } else {
      throw InputError(path_ + ": unknown record '" + std::string(1, tag) + "' (corrupt file)");
    }
    at += 9 + static_cast<long>(len);
  }
  if (offsets_.empty()) throw InputError(path_ + ": the recording holds no frames");
}

namespace {
std::vector<unsigned char> read_record(std::FILE* f, long at, char want, const std::string& path) {
  std::fseek(f, at, SEEK_SET);
  char tag;
  std::uint64_t len;
  if (std::fread(&tag, 1, 1, f) != 1 || std::fread(&len, 8, 1, f) != 1 || tag != want)
    throw InputError(path + ": corrupt record index");
  std::vector<unsigned char> b(len);
  if (len && std::fread(b.data(), 1, len, f) != len) throw InputError(path + ": truncated record");
  return b;
}

FrameSnapshot decode_frame(const std::vector<unsigned char>& b, const std::string& where,
                           std::uint32_t version, bool& tris_follow) {
  In in{b.data(), b.data() + b.size(), where};
  FrameSnapshot s;
  tris_follow = in.get<std::uint8_t>() != 0;
  if (tris_follow) s.free_surface.triangles = in.tris();
  s.t = in.d();
  s.position = in.v3();
  const double w = in.d(), x = in.d(), y = in.d(), z = in.d();
  s.orientation = Quat(w, x, y, z);
  s.hull_radius = in.d();
  s.pendulum = in.get<std::uint8_t>() != 0;
  s.pendulum_pivot = in.v3();
  s.pendulum_bob = in.v3();
  s.pendulum_axis = in.v3();
  s.pendulum_mass = in.d();
  s.eta7 = in.d();
  s.eta7_dot = in.d();
  s.waves.amplitude = in.d();
  s.waves.k = in.d();
  s.waves.omega = in.d();
  const double dx = in.d(), dy = in.d();
  s.waves.direction = Vec2(dx, dy);
  s.waves.t = in.d();
  if (version >= 2) {
    const std::uint32_t n = in.get<std::uint32_t>();
    for (std::uint32_t i = 0; i < n; ++i) {
      WaveDescriptor::Component c;
      c.amplitude = in.d();
      c.k = in.d();
      c.omega = in.d();
      const double cx = in.d(), cy = in.d();
      c.direction = Vec2(cx, cy);
      c.phase = in.d();
      s.waves.components.push_back(c);
    }
  } else {
    s.waves.components.push_back({s.waves.amplitude, s.waves.k, s.waves.omega, s.waves.direction, 0.0});
  }
  s.wave_frequency_hz = in.d();
  s.wave_amplitude = in.d();
  s.clutch_torque = in.d();
  s.pto_power = in.d();
  s.mean_power = in.d();
  s.energy_absorbed = in.d();
  s.hydro_model = in.str();
  s.markers = in.vecs();
  auto& fs = s.free_surface;
  fs.nx = in.get<std::int32_t>();
  fs.ny = in.get<std::int32_t>();
  fs.nodes = in.vecs();
  fs.sources = in.vecs();
  fs.disturbance_eta = in.reals();
  fs.disturbance_phi = in.reals();
  const auto n = in.count(4);
  s.wetted.resize(n);
  for (auto& wp : s.wetted) {
    wp.polygon = in.vecs();
    wp.pressure = in.d();
  }
  return s;
}
}  // namespace

FrameSnapshot RunReader::frame(long i) {
  if (i < 0 || i >= frames()) throw std::out_of_range("RunReader::frame");
  const auto idx = static_cast<size_t>(i);
  if (hull_before_[idx] != hull_offset_) {
    hull_offset_ = hull_before_[idx];
    hull_.reset();
    if (hull_offset_ >= 0) {
      auto b = read_record(f_.get(), hull_offset_, 'H', path_);
      In in{b.data(), b.data() + b.size(), path_};
      auto m = std::make_shared<SurfaceMesh>();
      m->vertices = in.vecs();
      m->triangles = in.tris();
      for (const auto& t : m->triangles)
        for (int k : t)
          if (k < 0 || k >= static_cast<int>(m->vertices.size()))
            throw InputError(path_ + ": hull triangle index out of range (corrupt file)");
      hull_ = m;
    }
  }
  bool follow = false;
  FrameSnapshot s = decode_frame(read_record(f_.get(), offsets_[idx], 'F', path_), path_, version_, follow);
  if (follow) {
    tris_ = s.free_surface.triangles;
    tris_frame_ = i;
  } else {
    // "Same as before": the triangles of the latest frame that carried them.
    const long src = tris_before_[idx];
    if (src != tris_frame_ && src >= 0) {
      bool f2 = false;
      tris_ = decode_frame(read_record(f_.get(), offsets_[static_cast<size_t>(src)], 'F', path_),
                           path_, version_, f2)
                  .free_surface.triangles;
      tris_frame_ = src;
    }
    s.free_surface.triangles = tris_;
  }
  s.hull = hull_;
  return s;
}

}  // namespace bs::capture
