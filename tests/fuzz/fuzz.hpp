// Shared by the fuzz targets (tests/fuzz/*_fuzz.cpp). A target is the libFuzzer entry point
//   extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
// over one real code path. The errors a user can cause (InputError, ModelError) are the expected
// outcome of bad input and are caught here; anything else escaping a target (std::logic_error,
// std::out_of_range, a crash, a sanitizer report, a failed check of a property) is a bug.
// Built twice: with clang's -fsanitize=fuzzer,address,undefined by scripts/fuzz, and with the
// normal compiler against replay_main.cpp, which replays the seed corpora, the regressions and
// random mutations of them in the unit tier.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace bs::fuzz {

// Run `f`; the user's errors are a normal outcome.
template <class F>
void expect_user_errors(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  } catch (const ModelError&) {
  }
}

// A property of the code that must hold for every input: abort (a finding) when it does not.
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz: property violated: %s\n", what);
    std::abort();
  }
}

// A private folder for files a target writes (the code paths read files by name), on a tmpfs
// when there is one. One per process: libFuzzer's -jobs run separate processes.
inline const std::string& work_dir() {
  // Never destroyed: the exit handler that removes the folder runs after static destructors.
  static const std::string* dir = [] {
    const char* shm = "/dev/shm";
    std::filesystem::path base = std::filesystem::is_directory(shm)
                                     ? std::filesystem::path(shm)
                                     : std::filesystem::temp_directory_path();
    auto* d = new std::string((base / ("buoyscope-fuzz-" + std::to_string(getpid()))).string());
    std::filesystem::create_directories(*d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(*dir, ec);
    });
    return d;
  }();
  return *dir;
}

inline std::string write_input(const std::string& name, const uint8_t* data, size_t size) {
  const std::string path = work_dir() + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

inline std::string as_text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace bs::fuzz
