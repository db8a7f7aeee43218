// Run-folder manifests and stale-file removal; see run_files.hpp.
#include "core/run_files.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/crc32.hpp"
#include "core/error.hpp"
#include "core/quote.hpp"
#include "core/version.hpp"

namespace bs {

namespace fs = std::filesystem;

namespace {

std::string hex32(std::uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "%08x", v);
  return b;
}

bool plain_name(const std::string& n) {
  return !n.empty() && n != "." && n != ".." && n.find('/') == std::string::npos &&
         n.find('\0') == std::string::npos;
}

// "frame_*.png" matches "frame_000012.png".
bool matches(const std::string& pattern, const std::string& name) {
  const auto star = pattern.find('*');
  if (star == std::string::npos) return pattern == name;
  const std::string pre = pattern.substr(0, star), post = pattern.substr(star + 1);
  return name.size() >= pre.size() + post.size() && name.compare(0, pre.size(), pre) == 0 &&
         name.compare(name.size() - post.size(), post.size(), post) == 0;
}

}  // namespace

const ManifestFile* Manifest::find(const std::string& name) const {
  for (const auto& f : files)
    if (f.name == name) return &f;
  return nullptr;
}

std::string Manifest::to_text() const {
  std::ostringstream o;
  o << "# buoyscope manifest: the files of one run, written after all of them\n";
  o << "producer = " << quote_string(producer) << "\n";
  o << "program = " << quote_string(provenance_line()) << "\n";
  o << "status = " << quote_string(status) << "\n";
  if (!stopped.empty()) o << "stopped = " << quote_string(stopped) << "\n";
  for (const auto& f : files)
    o << "\n[[file]]\nname = " << quote_string(f.name) << "\nbytes = " << f.bytes << "\ncrc32 = \""
      << hex32(f.crc32) << "\"\n";
  return o.str();
}

std::optional<Manifest> read_manifest(const std::string& dir, const std::string& name) {
  const std::string path = dir + "/" + name;
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  const std::string bad = path + ": not a valid buoyscope manifest";
  toml::table doc;
  try {
    doc = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(bad + " (" + std::string(e.description()) + ")");
  }
  Manifest m;
  const auto producer = doc["producer"].value<std::string>();
  const auto status = doc["status"].value<std::string>();
  if (!producer || !status || (*status != "complete" && *status != "partial"))
    throw InputError(bad + " (producer or status missing)");
  m.producer = *producer;
  m.status = *status;
  m.stopped = doc["stopped"].value_or(std::string());
  if (const auto* files = doc["file"].as_array()) {
    for (const auto& node : *files) {
      const auto* t = node.as_table();
      if (!t) throw InputError(bad + " ([[file]] is not a table)");
      const auto n = (*t)["name"].value<std::string>();
      const auto bytes = (*t)["bytes"].value<std::int64_t>();
      const auto crc = (*t)["crc32"].value<std::string>();
      if (!n || !plain_name(*n) || !bytes || *bytes < 0 || !crc || crc->size() != 8 ||
          crc->find_first_not_of("0123456789abcdef") != std::string::npos)
        throw InputError(bad + " (a [[file]] entry needs name, bytes and an 8-digit crc32)");
      ManifestFile f;
      f.name = *n;
      f.bytes = static_cast<std::uint64_t>(*bytes);
      f.crc32 = static_cast<std::uint32_t>(std::stoul(*crc, nullptr, 16));
      m.files.push_back(std::move(f));
    }
  }
  return m;
}

void verify_manifest(const std::string& dir, const Manifest& m) {
  for (const auto& f : m.files) {
    const std::string path = dir + "/" + f.name;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
      throw InputError(path + ": listed in the folder's manifest but missing (the folder was " +
                       "changed after the run, or a rerun into it was interrupted)");
    const FileDigest d = digest_file(path);
    if (d.bytes != f.bytes)
      throw InputError(path + ": " + std::to_string(d.bytes) + " bytes, the manifest says " +
                       std::to_string(f.bytes) +
                       " (the file was cut short or replaced after the run)");
    if (d.crc != f.crc32)
      throw InputError(path + ": checksum mismatch (CRC-32 " + hex32(d.crc) +
                       ", the manifest says " + hex32(f.crc32) +
                       "): the file is corrupt or was changed after the run");
  }
}

RunFiles::RunFiles(std::string dir, std::string manifest_name, std::string producer,
                   std::vector<std::string> known)
    : dir_(std::move(dir)),
      manifest_(std::move(manifest_name)),
      producer_(std::move(producer)),
      known_(std::move(known)) {
  try {
    if (auto m = read_manifest(dir_, manifest_))
      for (const auto& f : m->files) earlier_.push_back(f.name);
  } catch (const InputError&) {
    // An unreadable earlier manifest: this run's manifest replaces it; the known names still go.
  }
}

void RunFiles::add(const std::string& name) {
  if (std::find(written_.begin(), written_.end(), name) == written_.end()) written_.push_back(name);
}

void RunFiles::also_stale(const std::string& manifest_name) {
  derived_manifests_.push_back(manifest_name);
}

std::vector<std::string> RunFiles::commit(const std::string& status, const std::string& stopped) {
  std::set<std::string> candidates(earlier_.begin(), earlier_.end());
  for (const auto& k : known_)
    if (k.find('*') == std::string::npos) candidates.insert(k);
  for (const auto& dm : derived_manifests_) {
    candidates.insert(dm);
    try {
      if (auto m = read_manifest(dir_, dm))
        for (const auto& f : m->files) candidates.insert(f.name);
    } catch (const InputError&) {
    }
  }
  std::vector<std::string> removed;
  std::error_code ec;
  for (const auto& n : candidates) {
    if (n == manifest_ || std::find(written_.begin(), written_.end(), n) != written_.end())
      continue;
    const std::string p = dir_ + "/" + n;
    if (fs::is_regular_file(fs::symlink_status(p, ec)) && fs::remove(p, ec)) removed.push_back(n);
  }
  // Temporaries a killed run left (NAME.tmp of this producer's outputs).
  std::vector<fs::path> temporaries;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() <= 4 || n.compare(n.size() - 4, 4, ".tmp") != 0 || !e.is_regular_file(ec))
      continue;
    const std::string stem = n.substr(0, n.size() - 4);
    bool ours = candidates.count(stem) > 0 || stem == manifest_ ||
                std::find(written_.begin(), written_.end(), stem) != written_.end();
    for (const auto& k : known_) ours = ours || matches(k, stem);
    if (ours) temporaries.push_back(e.path());
  }
  for (const auto& p : temporaries) fs::remove(p, ec);
  Manifest m;
  m.producer = producer_;
  m.status = status;
  m.stopped = stopped;
  for (const auto& n : written_) {
    const FileDigest d = digest_file(dir_ + "/" + n);
    m.files.push_back({n, d.bytes, d.crc});
  }
  write_file_atomic(dir_ + "/" + manifest_, m.to_text());
  return removed;
}

}  // namespace bs
