// ParaView export: frames of a run as VTK XML PolyData (.vtp, ASCII) and the collection
// RUN_DIR/vtk/run.pvd that lists them with their times, so ParaView opens the run as an
// animation (File > Open run.pvd). A small writer of the documented format (VTK's "VTK File
// Formats", XML PolyData and the ParaView Data collection), not VTK's library. Per frame k:
//   hull_k.vtp      the whole hull surface (inertial), point data "submerged" (1 below the
//                   incident surface)
//   wetted_k.vtp    the wetted panels (polygons) with cell data "pressure" (Pa, total at the
//                   centroid) and "area" (m^2)
//   pendulum_k.vtp  pivot and bob (points), the arm (a line) and the bob (a vertex), point data
//                   "mass" (kg; 0 at the pivot)
//   surface_k.vtp   the free surface: the model's free-surface grid (weak-scatterer) or a grid of
//                   the incident sea around the hull; point data "elevation" (m, total),
//                   "incident_elevation", "disturbance_elevation" (m), "disturbance_potential"
//                   (m^2/s), "source_strength" (m/s; 0 without a free-surface solution)
//   sources_k.vtp   the desingularized free-surface source points with "source_strength"
//                   (weak-scatterer only)
// The collection has one DataSet per file (timestep = t, part = 0..4, name = the piece).
// tests/cli/check_vtk_export.py reads every file back with VTK's own reader (python3-vtk9).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "run/run.hpp"
#include "scene/snapshot.hpp"

namespace bs::run {

// The files of one or more frames in a folder, and the collection file listing them.
class VtkSeries {
 public:
  // dir: the folder of the files (created); the collection is dir/run.pvd.
  explicit VtkSeries(std::string dir);
  // Writes the frame's pieces (each file atomically); run.pvd is rewritten every 100 frames (a
  // run cut short still opens) and by finish(). Returns the paths written.
  std::vector<std::string> add(const FrameSnapshot& s);
  void finish() const { write_collection(); }
  long frames() const { return frames_; }
  // The names of the files written so far, relative to dir() (run.pvd first).
  std::vector<std::string> files() const;
  const std::string& dir() const { return dir_; }

  // One piece as VTK XML PolyData text (tests, other writers).
  struct Piece {
    std::string name;  // "hull", "wetted", ...
    std::string xml;
  };
  static std::vector<Piece> pieces(const FrameSnapshot& s);

 private:
  void write_collection() const;
  std::string dir_;
  long frames_ = 0;
  struct Entry {
    double t;
    int part;
    std::string name, file;
  };
  std::vector<Entry> entries_;
};

// The `simulate --export vtk` sink: the frame at every `rate` Hz sample time (the output times
// when rate = output.rate_hz) into RUN_DIR/vtk/.
SinkFactory vtk_sink(double rate);

}  // namespace bs::run
