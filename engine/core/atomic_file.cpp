// Atomic file writing; see atomic_file.hpp.
#include "core/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"

namespace bs {

namespace {
std::string cause(int err) {
  return err ? std::string(std::strerror(err)) : std::string("write error");
}
}  // namespace

void make_dir(const std::string& dir, const std::string& what) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError(dir + ": cannot create " + what + " (" +
                     (ec ? ec.message() : std::string("a file of that name exists")) + ")");
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) throw InputError(path_ + ": cannot write (" + cause(errno) + ")");
}

AtomicFile::~AtomicFile() {
  if (!f_) return;
  std::fclose(f_);
  std::remove(tmp_.c_str());
}

void AtomicFile::write(const void* data, size_t bytes) {
  if (bytes && std::fwrite(data, 1, bytes, f_) != bytes)
    throw InputError(path_ + ": write failed (" + cause(errno) + ")");
}

void AtomicFile::commit() {
  if (!f_) return;
  errno = 0;
  const bool flushed = std::fflush(f_) == 0 && !std::ferror(f_);
  const int err = errno;
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!flushed || !closed) {
    std::remove(tmp_.c_str());
    throw InputError(path_ + ": write failed (" + cause(err ? err : errno) + ")");
  }
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) {
    std::remove(tmp_.c_str());
    throw InputError(path_ + ": cannot write (" + ec.message() + ")");
  }
}

void write_file_atomic(const std::string& path, std::string_view text) {
  AtomicFile f(path);
  f.write(text.data(), text.size());
  f.commit();
}

}  // namespace bs
