// Recorded-run writer and reader (format in run_record.hpp).
#include "capture/run_record.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "core/crc32.hpp"
#include "core/error.hpp"
#include "core/run_files.hpp"

namespace bs::capture {

std::string verify_recorded_run(const std::string& dir) {
  const auto m = read_manifest(dir, kRunManifest);
  if (!m)
    throw InputError(dir + ": no " + std::string(kRunManifest) +
                     " (the run there did not finish, or was written by an older buoyscope); "
                     "record it again with `buoyscope simulate SCENARIO --record --out " +
                     dir + "`");
  if (!m->find(kRecordFile))
    throw InputError(dir + ": the run there was simulated without --record (" +
                     std::string(kRecordFile) + " is not part of it); record it with " +
                     "`buoyscope simulate SCENARIO --record --out " + dir + "`");
  verify_manifest(dir, *m);
  return m->partial() ? (m->stopped.empty() ? std::string("stopped early") : m->stopped) : "";
}

namespace {

constexpr char kMagic[9] = "BSREC001";
constexpr std::uint32_t kVersion = 3;
constexpr long kHeaderSize = 24;
constexpr long kRecordOverhead = 13;  // tag, length, CRC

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
  double d() {
    const double v = get<double>();
    if (!std::isfinite(v)) throw InputError(where + ": a non-finite number (corrupt file)");
    return v;
  }
  void done() const {
    if (p != end) throw InputError(where + ": record longer than its contents (corrupt file)");
  }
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

void write_record(AtomicFile& f, char tag, const Out& o) {
  const auto len = static_cast<std::uint64_t>(o.b.size());
  unsigned char head[9];
  head[0] = static_cast<unsigned char>(tag);
  std::memcpy(head + 1, &len, 8);
  const std::uint32_t crc = crc32(o.b.data(), o.b.size(), crc32(head, 9));
  f.write(head, 9);
  f.write(o.b.data(), o.b.size());
  f.write(&crc, 4);
}

}  // namespace

RunRecorder::RunRecorder(const std::string& run_dir, double fps)
    : path_(run_dir + "/" + kRecordFile), fps_(fps) {
  if (!(fps > 0)) throw InputError(path_ + ": recording needs render.fps > 0");
  file_ = std::make_unique<AtomicFile>(path_);
  f_ = file_->get();
  unsigned char head[kHeaderSize];
  std::memcpy(head, kMagic, 8);
  std::memcpy(head + 8, &kVersion, 4);
  std::memcpy(head + 12, &fps_, 8);
  const std::uint32_t crc = crc32(head, 20);
  std::memcpy(head + 20, &crc, 4);
  file_->write(head, sizeof head);
}

RunRecorder::~RunRecorder() = default;  // an unfinished file_ removes its temporary

void RunRecorder::finish(bool partial) {
  if (!f_) return;
  Out e;
  e.put(static_cast<std::uint64_t>(frames_));
  e.put(static_cast<std::uint8_t>(partial));
  write_record(*file_, 'E', e);
  f_ = nullptr;
  file_->commit();
}

void RunRecorder::add(const FrameSnapshot& s) {
  if (!f_) throw std::logic_error("RunRecorder::add after finish");
  if (s.hull && s.hull.get() != last_hull_) {
    Out h;
    h.vecs(s.hull->vertices);
    h.tris(s.hull->triangles);
    write_record(*file_, 'H', h);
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
  write_record(*file_, 'F', o);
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

namespace {

std::string at_byte(const std::string& path, long index, long at) {
  return path + ": record " + std::to_string(index) + " at byte " + std::to_string(at);
}

// Reads the record at `at` (tag, payload) and checks its CRC; returns the offset after it.
long read_record(std::FILE* f, long size, long at, long index, const std::string& path, char& tag,
                 std::vector<unsigned char>& payload) {
  const std::string where = at_byte(path, index, at);
  unsigned char head[9];
  if (at + 9 > size || std::fseek(f, at, SEEK_SET) != 0 || std::fread(head, 1, 9, f) != 9)
    throw InputError(where + ": the file ends inside a record (cut short)");
  std::uint64_t len;
  std::memcpy(&len, head + 1, 8);
  if (len > static_cast<std::uint64_t>(size - at - kRecordOverhead))
    throw InputError(where + ": the file ends inside a record (cut short or corrupt length)");
  payload.resize(len);
  std::uint32_t stored = 0;
  if ((len && std::fread(payload.data(), 1, len, f) != len) || std::fread(&stored, 4, 1, f) != 1)
    throw InputError(where + ": read error");
  if (crc32(payload.data(), payload.size(), crc32(head, 9)) != stored)
    throw InputError(where + ": checksum mismatch (corrupt file)");
  tag = static_cast<char>(head[0]);
  return at + kRecordOverhead + static_cast<long>(len);
}

std::vector<std::array<int, 3>> checked_tris(In& in, size_t vertices, const char* what) {
  auto t = in.tris();
  for (const auto& tri : t)
    for (int k : tri)
      if (k < 0 || static_cast<size_t>(k) >= vertices)
        throw InputError(in.where + ": " + what + " index out of range (corrupt file)");
  return t;
}

// Decodes a frame record; `tris` are the free-surface triangles in force (updated when the
// record carries new ones); every count and index is checked against what it refers to.
FrameSnapshot decode_frame(const std::vector<unsigned char>& b, const std::string& where,
                           std::vector<std::array<int, 3>>& tris, bool& tris_follow) {
  In in{b.data(), b.data() + b.size(), where};
  FrameSnapshot s;
  const auto follow = in.get<std::uint8_t>();
  if (follow > 1) throw InputError(where + ": bad triangle flag (corrupt file)");
  tris_follow = follow != 0;
  std::vector<std::array<int, 3>> new_tris;
  if (tris_follow) new_tris = in.tris();
  s.t = in.d();
  s.position = in.v3();
  const double w = in.d(), x = in.d(), y = in.d(), z = in.d();
  s.orientation = Quat(w, x, y, z);
  if (!(std::abs(s.orientation.squaredNorm() - 1) < 1e-6))
    throw InputError(where + ": orientation is not a unit quaternion (corrupt file)");
  s.hull_radius = in.d();
  if (!(s.hull_radius > 0)) throw InputError(where + ": hull radius <= 0 (corrupt file)");
  const auto pendulum = in.get<std::uint8_t>();
  if (pendulum > 1) throw InputError(where + ": bad pendulum flag (corrupt file)");
  s.pendulum = pendulum != 0;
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
  const std::uint32_t n_components = in.get<std::uint32_t>();
  if (n_components > b.size() / 48)
    throw InputError(where + ": wave component count out of range (corrupt file)");
  for (std::uint32_t i = 0; i < n_components; ++i) {
    WaveDescriptor::Component c;
    c.amplitude = in.d();
    c.k = in.d();
    c.omega = in.d();
    const double cx = in.d(), cy = in.d();
    c.direction = Vec2(cx, cy);
    c.phase = in.d();
    s.waves.components.push_back(c);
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
  const size_t nn = fs.nodes.size();
  if (fs.nx < 0 || fs.ny < 0 ||
      (fs.nx > 0 && fs.ny > 0 &&
       static_cast<std::int64_t>(fs.nx) * fs.ny != static_cast<std::int64_t>(nn)))
    throw InputError(where + ": free-surface grid size does not match its nodes (corrupt file)");
  if ((!fs.disturbance_eta.empty() && fs.disturbance_eta.size() != nn) ||
      (!fs.disturbance_phi.empty() && fs.disturbance_phi.size() != nn))
    throw InputError(where + ": free-surface fields do not match its nodes (corrupt file)");
  if (tris_follow) {
    for (const auto& tri : new_tris)
      for (int k : tri)
        if (k < 0 || static_cast<size_t>(k) >= nn)
          throw InputError(where + ": free-surface triangle index out of range (corrupt file)");
    tris = std::move(new_tris);
  } else {
    for (const auto& tri : tris)
      for (int k : tri)
        if (static_cast<size_t>(k) >= nn)
          throw InputError(where + ": free-surface triangle index out of range (corrupt file)");
  }
  fs.triangles = tris;
  const auto n = in.count(4);
  s.wetted.resize(n);
  for (auto& wp : s.wetted) {
    wp.polygon = in.vecs();
    wp.pressure = in.d();
  }
  in.done();
  return s;
}

std::shared_ptr<SurfaceMesh> decode_hull(const std::vector<unsigned char>& b,
                                         const std::string& where) {
  In in{b.data(), b.data() + b.size(), where};
  auto m = std::make_shared<SurfaceMesh>();
  m->vertices = in.vecs();
  m->triangles = checked_tris(in, m->vertices.size(), "hull triangle");
  in.done();
  return m;
}

}  // namespace

RunReader::RunReader(const std::string& run_dir) : path_(run_dir + "/" + kRecordFile) {
  f_.reset(std::fopen(path_.c_str(), "rb"));
  if (!f_)
    throw InputError(path_ +
                     ": no recorded run here (record one with `buoyscope simulate "
                     "SCENARIO --record --out " +
                     run_dir + "`)");
  unsigned char head[kHeaderSize];
  if (std::fread(head, 1, kHeaderSize, f_.get()) != kHeaderSize ||
      std::memcmp(head, kMagic, 8) != 0)
    throw InputError(path_ + ": not a buoyscope recording (bad magic)");
  std::uint32_t version = 0, crc = 0;
  std::memcpy(&version, head + 8, 4);
  std::memcpy(&crc, head + 20, 4);
  if (version == 1 || version == 2)
    throw InputError(path_ + ": recorded by an older buoyscope (format " + std::to_string(version) +
                     (version == 1 ? ", without checksums" : ", without the wave components") +
                     "); record the run again with `buoyscope simulate SCENARIO --record`");
  if (version != kVersion)
    throw InputError(path_ + ": unsupported recording version " + std::to_string(version));
  if (crc32(head, 20) != crc) throw InputError(path_ + ": header checksum mismatch (corrupt file)");
  std::memcpy(&fps_, head + 12, 8);
  if (!(fps_ > 0) || !std::isfinite(fps_)) throw InputError(path_ + ": corrupt header");
  // Index and check every record: CRC, contents, the end record last.
  std::fseek(f_.get(), 0, SEEK_END);
  const long size = std::ftell(f_.get());
  long at = kHeaderSize, index = 0;
  long hull = -1, tris = -1;  // latest hull record, latest frame carrying triangles
  bool ended = false;
  std::vector<unsigned char> b;
  std::vector<std::array<int, 3>> current_tris;
  while (!ended) {
    if (at >= size)
      throw InputError(path_ + ": no end record after " + std::to_string(offsets_.size()) +
                       " frames (the file was cut short)");
    char tag = 0;
    const long next = read_record(f_.get(), size, at, index, path_, tag, b);
    const std::string where = at_byte(path_, index, at);
    if (tag == 'H') {
      decode_hull(b, where);
      hull = at;
    } else if (tag == 'F') {
      bool follow = false;
      decode_frame(b, where, current_tris, follow);
      if (follow) tris = static_cast<long>(offsets_.size());
      offsets_.push_back(at);
      hull_before_.push_back(hull);
      tris_before_.push_back(tris);
    } else if (tag == 'E') {
      In in{b.data(), b.data() + b.size(), where};
      const auto frames = in.get<std::uint64_t>();
      const auto partial = in.get<std::uint8_t>();
      in.done();
      if (frames != offsets_.size() || partial > 1)
        throw InputError(where + ": end record does not match the frames (corrupt file)");
      partial_ = partial != 0;
      ended = true;
      if (next != size) throw InputError(where + ": data after the end record (corrupt file)");
    } else {
      throw InputError(where + ": unknown record type (corrupt file)");
    }
    at = next;
    ++index;
  }
  if (offsets_.empty()) throw InputError(path_ + ": the recording holds no frames");
}

FrameSnapshot RunReader::frame(long i) {
  if (i < 0 || i >= frames()) throw std::out_of_range("RunReader::frame");
  const auto idx = static_cast<size_t>(i);
  std::fseek(f_.get(), 0, SEEK_END);
  const long size = std::ftell(f_.get());
  std::vector<unsigned char> b;
  char tag = 0;
  if (hull_before_[idx] != hull_offset_) {
    hull_offset_ = hull_before_[idx];
    hull_.reset();
    if (hull_offset_ >= 0) {
      read_record(f_.get(), size, hull_offset_, -1, path_, tag, b);
      if (tag != 'H') throw InputError(path_ + ": changed while reading (corrupt record index)");
      hull_ = decode_hull(b, path_);
    }
  }
  // "Same as before": the triangles of the latest frame that carried them.
  const long src = tris_before_[idx];
  if (src != tris_frame_) {
    tris_.clear();
    if (src >= 0 && src != i) {
      read_record(f_.get(), size, offsets_[static_cast<size_t>(src)], src, path_, tag, b);
      bool f2 = false;
      decode_frame(b, path_, tris_, f2);
    }
    tris_frame_ = src;
  }
  read_record(f_.get(), size, offsets_[idx], i, path_, tag, b);
  if (tag != 'F') throw InputError(path_ + ": changed while reading (corrupt record index)");
  bool follow = false;
  FrameSnapshot s = decode_frame(b, path_ + ": frame " + std::to_string(i), tris_, follow);
  if (follow) tris_frame_ = i;
  s.hull = hull_;
  return s;
}

}  // namespace bs::capture
