// Golden-image lists: parsing, rendering and checking (see golden.hpp).
#include "capture/golden.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "capture/png_io.hpp"
#include "capture/scene_source.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace bs::capture {

namespace fs = std::filesystem;

namespace {
std::string time_tag(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", t);
  return buf;
}

// width / height of a case: absent (0: the scenario's) or a whole number in [16, 8192].
int size_key(const toml::table& c, const char* key, const std::string& who) {
  const toml::node* n = c.get(key);
  if (!n) return 0;
  const auto v = n->value_exact<std::int64_t>();
  if (!v || *v < 16 || *v > 8192)
    throw InputError(who + ": " + key + " must be a whole number in [16, 8192]");
  return static_cast<int>(*v);
}

// A number of a table within [lo, hi] (absent: def).
double number_key(const toml::table& t, const char* key, double def, double lo, double hi,
                  const std::string& who) {
  const toml::node* n = t.get(key);
  if (!n) return def;
  const auto v = n->value<double>();
  if (!v || !(*v >= lo && *v <= hi))
    throw InputError(who + " must be a number in [" + time_tag(lo) + ", " + time_tag(hi) + "]");
  return *v;
}

}  // namespace

GoldenList load_golden_list(const std::string& path) {
  GoldenList list;
  list.path = path;
  toml::table doc;
  try {
    doc = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ":" + std::to_string(e.source().begin.line) + ": " +
                     std::string(e.description()));
  }
  const fs::path base = fs::path(path).parent_path();
  list.baselines = (base / doc["baselines"].value_or(std::string("."))).lexically_normal().string();
  while (list.baselines.size() > 1 && list.baselines.back() == '/') list.baselines.pop_back();
  if (list.baselines.empty()) list.baselines = ".";
  const auto* cases = doc["case"].as_array();
  if (!cases || cases->empty()) throw InputError(path + ": no [[case]] entries");
  for (size_t i = 0; i < cases->size(); ++i) {
    const auto* c = (*cases)[i].as_table();
    const std::string where = path + ": case " + std::to_string(i + 1);
    if (!c) throw InputError(where + ": not a table");
    for (const auto& [k, v] : *c) {
      static const std::vector<std::string> known = {"name",  "scenario", "times", "cameras",
                                                     "width", "height",   "set",   "tolerance"};
      if (std::find(known.begin(), known.end(), std::string(k.str())) == known.end())
        throw InputError(where + ": unknown key '" + std::string(k.str()) +
                         "' (allowed: name, scenario, times, cameras, width, height, set, "
                         "tolerance)");
    }
    GoldenShot proto;
    proto.name = (*c)["name"].value_or(std::string());
    if (proto.name.empty() || proto.name.find_first_of("/\\ ") != std::string::npos)
      throw InputError(where + ": 'name' must be a non-empty file stem without '/' or spaces");
    const std::string scen = (*c)["scenario"].value_or(std::string());
    if (scen.empty()) throw InputError(where + " (" + proto.name + "): 'scenario' is required");
    proto.scenario = (base / scen).lexically_normal().string();
    const std::string who = where + " (" + proto.name + ")";
    proto.width = size_key(*c, "width", who);
    proto.height = size_key(*c, "height", who);
    if (const auto* s = (*c)["set"].as_array()) {
      for (const auto& e : *s) {
        const auto v = e.value_exact<std::string>();
        if (!v) throw InputError(who + ": 'set' entries are strings (\"section.key=value\")");
        proto.sets.push_back(*v);
      }
    } else if ((*c).contains("set")) {
      throw InputError(who + ": 'set' is an array of strings");
    }
    if (const auto* t = (*c)["tolerance"].as_table()) {
      for (const auto& [k, v] : *t)
        if (k != "rms" && k != "pixel" && k != "bad_fraction")
          throw InputError(who + ": unknown tolerance key '" + std::string(k.str()) +
                           "' (allowed: rms, pixel, bad_fraction)");
      auto& tol = proto.tolerance;
      tol.rms_tolerance = number_key(*t, "rms", tol.rms_tolerance, 0, 255, who + ": tolerance.rms");
      const double px =
          number_key(*t, "pixel", tol.pixel_tolerance, 0, 255, who + ": tolerance.pixel");
      if (px != std::round(px))
        throw InputError(who + ": tolerance.pixel must be a whole number of levels");
      tol.pixel_tolerance = static_cast<int>(px);
      tol.bad_fraction =
          number_key(*t, "bad_fraction", tol.bad_fraction, 0, 1, who + ": tolerance.bad_fraction");
    } else if ((*c).contains("tolerance")) {
      throw InputError(who + ": 'tolerance' is a table, e.g. { rms = 2.0, pixel = 32 }");
    }
    std::vector<double> times;
    if (const auto* a = (*c)["times"].as_array())
      for (const auto& e : *a) {
        auto v = e.value<double>();
        if (!v || !(*v >= 0) || !std::isfinite(*v))
          throw InputError(who + ": times must be finite numbers >= 0");
        times.push_back(*v);
      }
    if (times.empty()) times.push_back(0.0);
    std::vector<std::string> cams;
    if (const auto* a = (*c)["cameras"].as_array())
      for (const auto& e : *a) {
        const auto v = e.value_exact<std::string>();
        if (!v || v->empty() || v->find_first_of("/\\ ") != std::string::npos)
          throw InputError(who + ": 'cameras' entries are camera preset names");
        cams.push_back(*v);
      }
    if (cams.empty()) cams.push_back("");
    for (double t : times)
      for (const auto& cam : cams) {
        GoldenShot s = proto;
        s.time = t;
        s.camera = cam;
        if (times.size() > 1) s.name += "_t" + time_tag(t);
        if (cams.size() > 1) s.name += "_" + cam;
        for (const auto& other : list.shots)
          if (other.name == s.name)
            throw InputError(who + ": baseline name '" + s.name +
                             "' is used twice (each shot needs its own baseline)");
        list.shots.push_back(s);
      }
  }
  return list;
}

namespace {
// The shot's scenario with its overrides.
Scenario shot_scenario(const GoldenShot& shot) {
  Scenario p = Scenario::load_file(shot.scenario);
  for (const auto& s : shot.sets) p.apply_override(s);
  return p;
}
}  // namespace

render::Image render_golden_shot(const GoldenShot& shot, render::FrameRenderer& fr) {
  Scenario p = shot_scenario(shot);
  if (!shot.camera.empty()) p.set("render.camera.preset", shot.camera, "golden list");
  if (shot.width) p.set("render.width", static_cast<std::int64_t>(shot.width), "golden list");
  if (shot.height) p.set("render.height", static_cast<std::int64_t>(shot.height), "golden list");
  auto model = std::make_shared<const Model>(Model::build(p, shot.scenario));
  SimulationSource src(model);
  const FrameSnapshot snap = src.at(shot.time);
  return fr.render(snap, render::RenderOptions::from_params(p, model->hull.radius));
}

std::vector<GoldenOutcome> run_golden(const GoldenList& list, const std::string& mode,
                                      const std::vector<std::string>& only,
                                      const std::string& out_root) {
  if (mode != "check" && mode != "update")
    throw InputError("golden: mode must be check or update, got '" + mode + "'");
  for (const auto& n : only)
    if (std::none_of(list.shots.begin(), list.shots.end(),
                     [&](const GoldenShot& s) { return s.name == n; }))
      throw InputError(list.path + ": no case named '" + n + "'");
  // One renderer for the list, with the backend of its first case (render.backend, e.g. through
  // `golden check LIST --set render.backend=egl`).
  render::GlBackend backend = render::GlBackend::Auto;
  if (!list.shots.empty())
    backend =
        render::gl_backend_from_name(shot_scenario(list.shots.front()).text("render.backend"));
  render::FrameRenderer fr(backend);
  std::vector<GoldenOutcome> out;
  for (const auto& shot : list.shots) {
    if (!only.empty() && std::find(only.begin(), only.end(), shot.name) == only.end()) continue;
    GoldenOutcome o;
    o.name = shot.name;
    const render::Image img = render_golden_shot(shot, fr);
    const std::string baseline = list.baselines + "/" + shot.name + ".png";
    if (mode == "update") {
      make_dir(list.baselines, "folder");
      write_png(baseline, img);
      o.passed = true;
    } else {
      o.missing = !fs::exists(baseline);
      o.result = compare_and_report(img, baseline, out_root + "/" + shot.name, shot.tolerance);
      o.passed = !o.missing && o.result.passed;
      if (!o.passed) o.images_dir = out_root + "/" + shot.name;
    }
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace bs::capture
