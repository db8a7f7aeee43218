// Seed corpora for the fuzz targets, made from the files the project ships: fuzz_seeds OUT_DIR
// writes OUT_DIR/<target>/ for every target (tests/fuzz/CMakeLists.txt runs it before the smoke
// tests; scripts/fuzz before a campaign).
//   scenario   assets/scenarios/*.toml, and the resolved file of default.toml (every key)
//   set        each shipped scenario's values as `key=value` lines, and every key's default
//   mesh_obj   tests/golden/meshes/spar.obj and the procedural hull (geometry/mesh_io writers)
//   mesh_stl   both as ASCII STL (write_stl) and binary STL
//   mesh_ply   both as ASCII and binary little-endian PLY
//   mesh_gltf  both as glTF 2.0 JSON (buffer in a data: URI) and binary .glb
//   recording  recordings of shipped scenarios (RunRecorder): default.toml (froude-krylov:
//              wetted panels), case3 with tracer markers, a partial one, and a weak-scatterer
//              run on a coarse grid (free-surface nodes, sources and fields)
//   panel      the default panel (ui::Panel::default_panel) as the TOML of panel_fuzz.cpp
//   golden     tests/golden/golden.toml
//   sweep      assets/sweeps/*.toml
// fuzz_seeds --dict FILE writes a libFuzzer dictionary of the parameter keys (scripts/fuzz).
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "capture/run_record.hpp"
#include "core/params.hpp"
#include "geometry/hull.hpp"
#include "geometry/mesh_io.hpp"
#include "physics/model.hpp"
#include "physics/simulation.hpp"
#include "session/panel.hpp"

namespace fs = std::filesystem;
using bs::geom::PanelMesh;

namespace {

const std::string kRoot = BUOYSCOPE_SOURCE_DIR;

void put(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

template <class T>
void raw(std::string& b, T v) {
  b.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// Fan triangles of every face.
std::vector<std::array<int, 3>> triangles(const PanelMesh& m) {
  std::vector<std::array<int, 3>> t;
  for (const auto& f : m.faces)
    for (size_t i = 1; i + 1 < f.size(); ++i) t.push_back({f[0], f[i], f[i + 1]});
  return t;
}

std::string binary_stl(const PanelMesh& m) {
  std::string b(80, ' ');
  b.replace(0, 19, "buoyscope fuzz seed");
  const auto tris = triangles(m);
  raw(b, static_cast<std::uint32_t>(tris.size()));
  for (const auto& t : tris) {
    const bs::Vec3 &a = m.vertices[t[0]], &c1 = m.vertices[t[1]], &c2 = m.vertices[t[2]];
    const bs::Vec3 n = (c1 - a).cross(c2 - a).normalized();
    for (const bs::Vec3* p : {&n, &a, &c1, &c2})
      for (int k = 0; k < 3; ++k) raw(b, static_cast<float>((*p)[k]));
    raw(b, static_cast<std::uint16_t>(0));
  }
  return b;
}

std::string ply(const PanelMesh& m, bool binary) {
  std::ostringstream h;
  h << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
    << "comment buoyscope fuzz seed\nelement vertex " << m.vertices.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.faces.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string b = h.str();
  if (!binary) {
    std::ostringstream o;
    o.precision(9);
    for (const auto& v : m.vertices) o << v.x() << " " << v.y() << " " << v.z() << "\n";
    for (const auto& f : m.faces) {
      o << f.size();
      for (int i : f) o << " " << i;
      o << "\n";
    }
    return b + o.str();
  }
  for (const auto& v : m.vertices)
    for (int k = 0; k < 3; ++k) raw(b, static_cast<float>(v[k]));
  for (const auto& f : m.faces) {
    raw(b, static_cast<std::uint8_t>(f.size()));
    for (int i : f) raw(b, static_cast<std::int32_t>(i));
  }
  return b;
}

std::string base64(const std::string& in) {
  static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    for (int s : {18, 12, 6, 0}) out += a[(v >> s) & 63];
  }
  if (i < in.size()) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
    out += a[(v >> 18) & 63];
    out += a[(v >> 12) & 63];
    out += i + 1 < in.size() ? a[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// glTF 2.0: one mesh, float positions and uint32 indices in one buffer.
std::string gltf(const PanelMesh& m, bool glb) {
  std::string bin;
  bs::Vec3 lo = m.vertices[0], hi = m.vertices[0];
  for (const auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
    for (int k = 0; k < 3; ++k) raw(bin, static_cast<float>(v[k]));
  }
  const size_t vbytes = bin.size();
  const auto tris = triangles(m);
  for (const auto& t : tris)
    for (int i : t) raw(bin, static_cast<std::uint32_t>(i));
  while (bin.size() % 4) bin += '\0';
  std::ostringstream j;
  j.precision(9);
  j << "{\"asset\":{\"version\":\"2.0\",\"generator\":\"buoyscope fuzz seed\"},"
    << "\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],"
    << "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1}]}],"
    << "\"buffers\":[{\"byteLength\":" << bin.size();
  if (!glb) j << ",\"uri\":\"data:application/octet-stream;base64," << base64(bin) << "\"";
  j << "}],\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":" << vbytes
    << ",\"target\":34962},{\"buffer\":0,\"byteOffset\":" << vbytes
    << ",\"byteLength\":" << tris.size() * 12 << ",\"target\":34963}],"
    << "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":" << m.vertices.size()
    << ",\"type\":\"VEC3\",\"min\":[" << lo.x() << "," << lo.y() << "," << lo.z() << "],\"max\":["
    << hi.x() << "," << hi.y() << "," << hi.z() << "]},{\"bufferView\":1,\"componentType\":5125,"
    << "\"count\":" << tris.size() * 3 << ",\"type\":\"SCALAR\"}]}";
  std::string json = j.str();
  if (!glb) return json;
  while (json.size() % 4) json += ' ';
  std::string b = "glTF";
  raw(b, static_cast<std::uint32_t>(2));
  raw(b, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  raw(b, static_cast<std::uint32_t>(json.size()));
  b += "JSON";
  b += json;
  raw(b, static_cast<std::uint32_t>(bin.size()));
  b.append("BIN\0", 4);
  b += bin;
  return b;
}

void meshes(const std::string& out) {
  const PanelMesh spar = bs::geom::read_mesh(kRoot + "/tests/golden/meshes/spar.obj");
  const PanelMesh hull = bs::geom::hemisphere_panels(0.25, 0.1, 8, 4, true);
  for (const auto& dir : {"mesh_obj", "mesh_stl", "mesh_ply", "mesh_gltf"})
    fs::create_directories(out + "/" + dir);
  fs::copy_file(kRoot + "/tests/golden/meshes/spar.obj", out + "/mesh_obj/spar.obj",
                fs::copy_options::overwrite_existing);
  const std::pair<const char*, const PanelMesh*> both[] = {{"spar", &spar}, {"hull", &hull}};
  for (const auto& [name, m] : both) {
    const std::string n = name;
    if (n == "hull") bs::geom::write_obj(*m, out + "/mesh_obj/hull.obj");
    bs::geom::write_stl(*m, out + "/mesh_stl/" + n + "-ascii.stl");
    put(out + "/mesh_stl/" + n + "-binary.stl", binary_stl(*m));
    put(out + "/mesh_ply/" + n + "-ascii.ply", ply(*m, false));
    put(out + "/mesh_ply/" + n + "-binary.ply", ply(*m, true));
    put(out + "/mesh_gltf/" + n + ".gltf", gltf(*m, false));
    put(out + "/mesh_gltf/" + n + ".glb", gltf(*m, true));
  }
}

void scenarios(const std::string& out) {
  fs::create_directories(out + "/scenario");
  fs::create_directories(out + "/set");
  for (const auto& e : fs::directory_iterator(kRoot + "/assets/scenarios")) {
    const std::string name = e.path().filename().string();
    fs::copy_file(e.path(), out + "/scenario/" + name, fs::copy_options::overwrite_existing);
    const bs::Scenario s = bs::Scenario::load_file(e.path().string());
    std::string lines;
    for (const auto& spec : s.table().all())
      if (!s.is_default(spec.key))
        lines += spec.key + "=" + bs::Scenario::format_value(spec, s.value(spec.key)) + "\n";
    put(out + "/set/" + e.path().stem().string() + ".txt", lines);
  }
  const bs::Scenario def = bs::Scenario::load_file(kRoot + "/assets/scenarios/default.toml");
  put(out + "/scenario/default.resolved.toml", def.to_toml());
  std::string all;
  for (const auto& spec : def.table().all())
    all += spec.key + "=" + bs::Scenario::format_value(spec, spec.def) + "\n";
  put(out + "/set/every-key.txt", all);
}

// `frames` frames at 10 frames/s of a shipped scenario with overrides.
void record(const std::string& dir, const std::string& scenario,
            const std::vector<std::string>& sets, int frames, bool partial) {
  bs::Scenario p = bs::Scenario::load_file(kRoot + "/assets/scenarios/" + scenario);
  for (const auto& s : sets) p.apply_override(s);
  auto model = std::make_shared<const bs::Model>(bs::Model::build(p, scenario));
  bs::Simulation sim(model);
  fs::create_directories(dir);
  bs::capture::RunRecorder rec(dir, 10);
  rec.advance(sim, (frames - 1) / 10.0, 0, {}, true);
  rec.finish(partial);
}

void recordings(const std::string& out) {
  const std::string d = out + "/recording", tmp = out + "/recording.tmp";
  fs::create_directories(d);
  struct Case {
    const char* name;
    const char* scenario;
    std::vector<std::string> sets;
    int frames;
    bool partial;
  } cases[] = {
      {"default", "default.toml", {}, 3, false},
      {"markers", "case3-no-pendulum.toml", {"markers.count=3"}, 2, false},
      {"partial", "vacuum-pitch-moment.toml", {}, 2, true},
      {"weak-scatterer",
       "default.toml",
       {"hydro.model=\"weak-scatterer\"", "hydro.bim.nodes_per_wavelength=6",
        "hydro.bim.beach_width=0.5", "hydro.bim.inner_radius=0.3", "hull.radial_sections=8",
        "hull.vertical_sections=4", "waves.frequency_hz=1.4"},
       1,
       false},
  };
  for (const auto& c : cases) {
    record(tmp, c.scenario, c.sets, c.frames, c.partial);
    fs::rename(tmp + "/" + bs::capture::kRecordFile, d + "/" + c.name + ".bsrec");
  }
  fs::remove_all(tmp);
}

std::string toml_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) o += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return o + "\"";
}

void panel(const std::string& out) {
  fs::create_directories(out + "/panel");
  const bs::ui::Panel p = bs::ui::Panel::default_panel();
  std::ostringstream o;
  o.precision(10);
  std::string section;
  for (const auto& c : p.controls()) {
    if (c.section != section) {
      o << "[[control]]\ntype = \"section\"\nname = " << toml_string(c.section) << "\n\n";
      section = c.section;
    }
    o << "[[control]]\ntype = ";
    if (c.type == bs::ui::ControlType::Slider) {
      o << "\"slider\"\nparam = " << toml_string(c.param) << "\nlabel = " << toml_string(c.label)
        << "\nunit = " << toml_string(c.unit) << "\nmin = " << c.min << "\nmax = " << c.max
        << "\nstep = " << c.step << "\nvalue = " << (c.min + c.max) / 2 << "\n\n";
    } else if (c.type == bs::ui::ControlType::Checkbox) {
      o << "\"checkbox\"\nparam = " << toml_string(c.param) << "\nvalue = true\n\n";
    } else {
      o << "\"combo\"\nparam = " << toml_string(c.param) << "\nchoices = [";
      for (size_t i = 0; i < c.choices.size(); ++i)
        o << (i ? ", " : "") << toml_string(c.choices[i]);
      o << "]\n\n";
    }
  }
  o << "[[control]]\ntype = \"checkbox\"\nparam = \"pendulum.enabled\"\nvalue = false\n\n"
    << "[[move]]\nparam = \"waves.frequency_hz\"\nvalue = 1.25\n\n"
    << "[[move]]\nparam = \"pendulum.initial_angle\"\nvalue = -90\n\n"
    << "[[move]]\nparam = \"hydro.model\"\nvalue = \"none\"\n\n"
    << "[[move]]\nparam = \"pendulum.enabled\"\nvalue = true\n";
  put(out + "/panel/default-panel.toml", o.str());
}

// libFuzzer dictionary (-dict=) for the TOML targets: every parameter key, section and choice,
// and the keys of golden lists and panel declarations.
void dictionary(const std::string& path) {
  std::set<std::string> words = {"true", "false", "infinite", "nan", "inf",   "=",
                                 "[[",   "]]",    "\"\"\"",   "'''", "1e300", "-0.0"};
  for (const char* k :
       {"baselines",    "[[case]]",    "name",     "scenario",  "times",    "cameras",
        "width",        "height",      "set",      "tolerance", "rms",      "pixel",
        "bad_fraction", "[[control]]", "[[move]]", "type",      "slider",   "checkbox",
        "combo",        "section",     "param",    "label",     "unit",     "min",
        "max",          "step",        "value",    "help",      "choices",  "deg",
        "cm",           "rpm",         "base",     "combine",   "grid",     "zip",
        "description",  "[[axis]]",    "key",      "values",    "linspace", "logspace",
        "[[perturb]]",  "normal",      "uniform",  "replicas",  "seed",     "[set]"})
    words.insert(k);
  for (const auto& spec : bs::ParamTable::global().all()) {
    words.insert(spec.key);
    words.insert(spec.name());
    words.insert("[" + spec.section() + "]");
    for (const auto& c : spec.choices) words.insert("\"" + c + "\"");
  }
  std::ofstream o(path);
  for (const auto& w : words) {
    o << '"';
    for (char c : w) {
      if (c == '"' || c == '\\') o << '\\';
      o << c;
    }
    o << "\"\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--dict") {
    dictionary(argv[2]);
    return 0;
  }
  if (argc != 2) {
    std::cerr << "usage: fuzz_seeds OUT_DIR | fuzz_seeds --dict FILE\n";
    return 2;
  }
  const std::string out = argv[1];
  try {
    scenarios(out);
    meshes(out);
    recordings(out);
    panel(out);
    fs::create_directories(out + "/golden");
    fs::copy_file(kRoot + "/tests/golden/golden.toml", out + "/golden/golden.toml",
                  fs::copy_options::overwrite_existing);
    fs::create_directories(out + "/sweep");
    for (const auto& e : fs::directory_iterator(kRoot + "/assets/sweeps"))
      if (e.path().extension() == ".toml")
        fs::copy_file(e.path(), out + "/sweep/" + e.path().filename().string(),
                      fs::copy_options::overwrite_existing);
  } catch (const std::exception& e) {
    std::cerr << "fuzz_seeds: " << e.what() << "\n";
    return 1;
  }
  std::cout << "fuzz_seeds: seed corpora in " << out << "\n";
  return 0;
}
