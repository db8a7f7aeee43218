// `buoyscope export RUN_DIR --time T --format gltf|glb|obj|ply [--out FILE]`: one moment of a run
// as meshes for Blender (geometry/scene_export.hpp). The frame comes from the run's recording
// (frames.bsrec) when T is one of its frame times, otherwise the run is simulated again from its
// scenario.resolved.toml up to T (the same run, bit for bit).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "core/error.hpp"
#include "geometry/scene_export.hpp"
#include "physics/simulation.hpp"
#ifdef HAVE_BUOYSCOPE_CAPTURE
#include "capture/run_record.hpp"
#endif

namespace bs::app {
namespace {

const char* kDescription =
    "Writes the scene of RUN_DIR (a folder of `buoyscope simulate`) at time T as meshes for\n"
    "Blender, through assimp's exporter: hull, wetted, pendulum_arm, pendulum_bob and\n"
    "free_surface (each a named mesh with a material; PLY merges them into one mesh).\n"
    "Formats: gltf (glTF 2: .gltf + .bin), glb (binary glTF 2), obj (+ .mtl), ply (ASCII).\n"
    "glTF and OBJ are Y-up (their convention; Blender's importers turn them back to Z-up), PLY\n"
    "keeps buoyscope's Z-up coordinates. The frame is the recorded one (simulate --record)\n"
    "when T is a frame time of frames.bsrec; otherwise the run is simulated again from\n"
    "RUN_DIR/scenario.resolved.toml up to T. Default FILE: RUN_DIR/export/t<T>.<ext>.\n";

FrameSnapshot frame_at(const std::string& dir, double t, std::string& source) {
#ifdef HAVE_BUOYSCOPE_CAPTURE
  if (std::filesystem::exists(dir + "/frames.bsrec")) {
    capture::RunReader rec(dir);
    const double k = t * rec.fps();
    const long ki = std::lround(k);
    if (std::abs(k - static_cast<double>(ki)) < 1e-6 && ki >= 0 && ki < rec.frames()) {
      source = rec.path() + " (frame " + std::to_string(ki) + ")";
      return rec.frame(ki);
    }
  }
#endif
  const std::string scenario = dir + "/scenario.resolved.toml";
  if (!std::filesystem::exists(scenario))
    throw InputError(dir +
                     ": not a run folder (no scenario.resolved.toml; run `buoyscope "
                     "simulate SCENARIO --out " +
                     dir + "` first)");
  auto model = std::make_shared<const Model>(Model::build(Scenario::load_file(scenario), scenario));
  // A moment after the run's end is not of this run: refused, not simulated on.
  if (t > model->duration + 1e-9)
    throw InputError("--time " + short_number(t) + ": after the end of the run in " + dir + " (" +
                     short_number(model->duration) + " s); allowed: [0, " +
                     short_number(model->duration) + "] s");
  Simulation sim(model);
  sim.advance_to(t, 0, nullptr);
  source = scenario + " (simulated to t = " + short_number(t) + " s)";
  return sim.snapshot_at(t);
}

int run(Args& args) {
  const auto t = args.number("--time", 0, 1e6);
  const auto format = args.value("--format");
  const auto out = args.value("--out");
  const std::string dir = args.positional("RUN_DIR");
  args.finish();
  if (!t) throw InputError("--time T is required (seconds)");
  const std::string fmt = format.value_or("gltf");
  std::string ext;
  for (const auto& [f, e] : geom::export_formats())
    if (f == fmt) ext = e;
  if (ext.empty()) throw InputError("--format " + fmt + ": expected gltf, glb, obj or ply");
  if (!std::filesystem::is_directory(dir)) throw InputError(dir + ": no such run folder");
  std::string source;
  const FrameSnapshot s = frame_at(dir, *t, source);
  const std::string path = out ? *out : dir + "/export/t" + short_number(*t) + "." + ext;
  const auto meshes = geom::frame_meshes(s);
  geom::export_meshes(meshes, path, fmt);
  std::cerr << "wrote " << path << " (" << meshes.size() << " meshes:";
  for (const auto& m : meshes) std::cerr << " " << m.name;
  std::cerr << ") from " << source << "\n";
  return 0;
}

Register reg({"export",
              "one moment of a run as meshes for Blender (glTF, OBJ, PLY)",
              "RUN_DIR",
              kDescription,
              {{"--time", "T", "the moment, in seconds of simulated time (required)"},
               {"--format", "FORMAT", "gltf (default), glb, obj or ply"},
               {"--out", "FILE", "output file (default RUN_DIR/export/t<T>.<ext>)"}},
              run});

}  // namespace
}  // namespace bs::app
