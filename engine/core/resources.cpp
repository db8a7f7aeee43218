// Shipped files relative to the program; see resources.hpp.
#include "core/resources.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "core/error.hpp"
#include "core/process.hpp"

namespace bs {

namespace fs = std::filesystem;

std::string module_path() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&module_path), &info) == 0 || !info.dli_fname) return "";
  std::error_code ec;
  const fs::path p = fs::canonical(info.dli_fname, ec);
  return ec ? std::string() : p.string();
}

std::vector<std::string> resource_dirs() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("BUOYSCOPE_DATA_DIR"); env && *env) out.emplace_back(env);
  const std::string exe = executable_path();
  // The Python module before the interpreter's folders (those are Python's, not buoyscope's): the
  // pip-installed package's own copy (SITE/buoyscope/share/buoyscope), BUILD/python/.. or
  // PREFIX/lib/python3/dist-packages/../../..
  const std::string mod = module_path();
  if (!mod.empty() && mod != exe) {
    const fs::path dir = fs::path(mod).parent_path();
    out.push_back((dir / "share" / "buoyscope").string());
    out.push_back((dir.parent_path() / "share" / "buoyscope").string());
    out.push_back((dir.parent_path().parent_path().parent_path() / "share" / "buoyscope").string());
  }
  if (!exe.empty()) {
    const fs::path bin = fs::path(exe).parent_path();
    out.push_back((bin.parent_path() / "share" / "buoyscope").string());  // PREFIX/bin/..
    out.push_back((bin / "share" / "buoyscope").string());                // build tree
  }
  return out;
}

std::string resource_dir() {
  const auto dirs = resource_dirs();
  for (const auto& d : dirs)
    if (fs::is_directory(d)) return d;
  std::string where;
  for (const auto& d : dirs) where += (where.empty() ? "" : ", ") + d;
  throw InputError("cannot find buoyscope's shipped files (scenarios, scripts); looked in " +
                   (where.empty() ? std::string("(no program path)") : where) +
                   "; set BUOYSCOPE_DATA_DIR to the share/buoyscope folder");
}

std::string resource_path(const std::string& rel) {
  const std::string p = resource_dir() + "/" + rel;
  if (!fs::exists(p)) throw InputError(p + ": missing from buoyscope's shipped files");
  return p;
}

}  // namespace bs
