// Recorded runs: `buoyscope simulate --record` stores every FrameSnapshot needed to draw a video
// at render.fps, so `buoyscope render RUN_DIR` re-renders without simulating again (and gives the
// same pixels as rendering the scenario directly).
//
// File RUN_DIR/frames.bsrec, little-endian, doubles as IEEE-754 binary64:
//   header   "BSREC001" (8 bytes), u32 version (3), f64 fps, u32 CRC-32 of the 20 bytes before
//   records  u8 tag, u64 payload length, payload, u32 CRC-32 of tag, length and payload
//     'H' hull mesh (body frame), written before the first frame and whenever it changes:
//         u32 nv, nv x (f64 x, y, z), u32 nt, nt x (i32 a, b, c)
//     'F' frame: u8 triangles_follow (0: free-surface triangles as in the previous frame),
//         [u32 n + n x i32[3]], f64 t, position[3], orientation w x y z, hull_radius, u8 pendulum,
//         pivot[3], bob[3], axis[3], pendulum_mass, eta7, eta7_dot,
//         waves: amplitude k omega dir_x dir_y t (the reference wave),
//         u32 n + n x (f64 amplitude, k, omega, dir_x, dir_y, phase): the sea's components,
//         wave_frequency_hz wave_amplitude clutch_torque pto_power mean_power energy_absorbed,
//         str hydro_model (u32 length + bytes), markers (u32 n + n x f64[3]),
//         free surface: i32 nx, ny, nodes (u32 n + f64[3] each), sources (same),
//         disturbance_eta (u32 n + f64 each), disturbance_phi (same),
//         wetted panels: u32 n, each u32 m + m x f64[3] + f64 pressure.
//     'E' end, the last record: u64 frames, u8 partial (1: the run stopped early, ModelError).
// The file is written to frames.bsrec.tmp and renamed when the recording ends (core/atomic_file),
// so a file under the final name is complete; a reader checks every CRC, the end record and the
// frame contents (finite numbers, indices in range) and reports the first problem (a flipped bit,
// a cut) as an InputError naming the file, the record and its byte offset; nothing corrupt is
// drawn. Version 1 (no checksums) and 2 (no wave components) files are refused with a message to
// record again.
#pragma once

#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "physics/simulation.hpp"
#include "scene/snapshot.hpp"

namespace bs::capture {

inline constexpr const char* kRecordFile = "frames.bsrec";

// RUN_DIR as a recorded run to read (`render RUN_DIR`, `explore RUN_DIR`): its run.manifest lists
// frames.bsrec and every listed file matches (a folder a rerun left half way, or a flipped bit,
// is refused: InputError naming the folder and how to record it again). Returns why the run
// stopped when it is partial, "" when complete.
std::string verify_recorded_run(const std::string& run_dir);

class RunRecorder {
 public:
  // Creates RUN_DIR/frames.bsrec (written to a temporary name, renamed by finish()).
  RunRecorder(const std::string& run_dir, double fps);
  ~RunRecorder();  // without finish() the temporary file is removed (a failed run leaves none)
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  double fps() const { return fps_; }
  long frames() const { return frames_; }
  void add(const FrameSnapshot& s);
  // Writes the end record and renames the file into place; partial: the run stopped early (its
  // frames up to then are kept, marked partial). Throws InputError naming the file.
  void finish(bool partial = false);
  const std::string& path() const { return path_; }

  // Advance `sim` to t_end exactly like Simulation::advance_to (same steps, same samples), and
  // record the snapshot at every frame time k / fps passed on the way (k = 0 included).
  void advance(Simulation& sim, double t_end, double rate,
               const std::function<void(const Sample&)>& on_sample, bool include_start = false);

 private:
  std::string path_;
  std::unique_ptr<AtomicFile> file_;  // frames.bsrec.tmp until finish()
  std::FILE* f_ = nullptr;            // file_'s stream while recording
  double fps_;
  long frames_ = 0;
  long next_k_ = 0;
  const SurfaceMesh* last_hull_ = nullptr;
  std::vector<std::array<int, 3>> last_tris_;
};

class RunReader {
 public:
  explicit RunReader(const std::string& run_dir);  // throws InputError naming the file
  double fps() const { return fps_; }
  bool partial() const { return partial_; }  // the recorded run stopped early
  long frames() const { return static_cast<long>(offsets_.size()); }
  FrameSnapshot frame(long i);  // sequential reads are fastest
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  double fps_ = 0;
  bool partial_ = false;
  std::vector<long> offsets_;      // file offset of each frame record
  std::vector<long> hull_before_;  // offset of the hull record in force for each frame
  std::vector<long> tris_before_;  // index of the latest frame carrying triangles
  std::vector<std::array<int, 3>> tris_;
  long tris_frame_ = -1;
  std::shared_ptr<SurfaceMesh> hull_;
  long hull_offset_ = -1;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f_{nullptr, &std::fclose};
};

}  // namespace bs::capture
