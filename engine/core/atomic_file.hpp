// Files appear under their final name only when complete: they are written to NAME.tmp, flushed,
// checked for write errors and renamed (a rename within one folder is atomic), so a failed or
// interrupted run never leaves a half-written file where a good one was. Every output of the
// project goes through here except the fragmented MP4 (capture/video_encoder.hpp), which stays
// playable when cut short. Errors are InputError naming the path and the cause (a full disk, a
// folder without write permission: the user's environment).
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace bs {

// Write `text` to `path` atomically.
void write_file_atomic(const std::string& path, std::string_view text);

// Make the folder `dir` and its parents (nothing when it exists); InputError
// "DIR: cannot create WHAT (CAUSE)" when that fails or `dir` is a file.
void make_dir(const std::string& dir, const std::string& what = "output folder");

// A file streamed to PATH.tmp and renamed to PATH by commit(). Destroyed without commit(), the
// temporary is removed and an earlier file at PATH stays as it was.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* get() { return f_; }
  const std::string& path() const { return path_; }
  bool open() const { return f_ != nullptr; }
  void write(const void* data, size_t bytes);  // throws InputError on a short write
  // Flush, check, close and rename into place; throws InputError naming the path and the cause.
  void commit();

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
};

}  // namespace bs
