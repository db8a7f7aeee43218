// The outputs of one producer in a folder and their manifest. `buoyscope simulate` keeps
// RUN_DIR/run.manifest, `buoyscope render` OUT_DIR/render.manifest: written last (atomically,
// core/atomic_file.hpp), after every output is in place, it lists each file with its size and
// CRC-32 (core/crc32.hpp) and says whether the run is complete or stopped early (partial):
//
//   # buoyscope manifest: the files of one run, written after all of them
//   producer = "simulate"
//   status = "complete"          # or "partial"; then stopped = "at t = 3.2 s: ..." says why
//   [[file]]
//   name = "timeseries.csv"
//   bytes = 24811
//   crc32 = "5d41402a"
//
// So a folder describes one run: a reader (`render RUN_DIR`) checks every listed file and refuses
// a folder where one is missing, changed or corrupt (a flipped bit), e.g. after a rerun into it
// that was killed half way. A rerun removes the earlier run's files that it does not write again
// (a frames.bsrec of an earlier `--record` run, PNGs of other frames) before its manifest is
// written, so no stale file stays beside the new outputs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bs {

inline constexpr const char* kRunManifest = "run.manifest";        // simulate
inline constexpr const char* kRenderManifest = "render.manifest";  // render

struct ManifestFile {
  std::string name;  // inside the folder
  std::uint64_t bytes = 0;
  std::uint32_t crc32 = 0;
};

struct Manifest {
  std::string producer;
  std::string status = "complete";  // "complete" or "partial"
  std::string stopped;              // partial: why the run stopped
  std::vector<ManifestFile> files;
  bool partial() const { return status == "partial"; }
  const ManifestFile* find(const std::string& name) const;
  std::string to_text() const;
};

// The manifest DIR/NAME; nullopt when there is none; InputError naming the file when it cannot
// be read or is not a manifest.
std::optional<Manifest> read_manifest(const std::string& dir, const std::string& name);

// Every file the manifest lists is present with its size and CRC; otherwise InputError naming
// the first file that differs and what differs.
void verify_manifest(const std::string& dir, const Manifest& m);

// The files one run of a producer writes into a folder.
class RunFiles {
 public:
  // `known` are the fixed names this producer may write (also removed as stale when an earlier
  // run left them and this one does not write them: folders without a manifest).
  RunFiles(std::string dir, std::string manifest_name, std::string producer,
           std::vector<std::string> known = {});
  const std::string& dir() const { return dir_; }
  // A file this run has committed (under its final name).
  void add(const std::string& name);
  // Outputs derived from the earlier run that become stale with this one: the files of the
  // manifest `manifest_name` in the same folder (and the manifest itself), e.g. render.manifest
  // for a new simulation.
  void also_stale(const std::string& manifest_name);
  // Removes the stale files (earlier run's files not written now, leftover NAME.tmp of a killed
  // run), then writes the manifest with each added file's size and CRC. Returns the names of the
  // earlier run's files removed (the .tmp leftovers go silently).
  // Throws InputError naming the manifest when it cannot be written.
  std::vector<std::string> commit(const std::string& status = "complete",
                                  const std::string& stopped = "");
  const std::vector<std::string>& written() const { return written_; }

 private:
  std::string dir_, manifest_, producer_;
  std::vector<std::string> known_, earlier_, derived_manifests_, written_;
};

}  // namespace bs
