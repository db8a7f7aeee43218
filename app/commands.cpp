// Shared CLI helpers: argument parsing, scenario loading with --set, atomic writes, progress.
#include "commands.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"

namespace bs::app {

std::vector<Command>& commands() {
  static std::vector<Command> list;
  return list;
}

Args::Args(const std::string& command, const std::vector<std::string>& argv)
    : command_(command), argv_(argv), used_(argv.size(), false) {
  for (const auto& a : argv)
    if (a == "--help" || a == "-h") help_ = true;
}

bool Args::flag(const std::string& name) {
  for (size_t i = 0; i < argv_.size(); ++i)
    if (!used_[i] && argv_[i] == name) {
      used_[i] = true;
      return true;
    }
  return false;
}

std::optional<std::string> Args::value(const std::string& name) {
  auto v = values(name);
  if (v.size() > 1) throw InputError(name + " given more than once");
  if (v.empty()) return std::nullopt;
  return v[0];
}

std::vector<std::string> Args::values(const std::string& name) {
  std::vector<std::string> out;
  for (size_t i = 0; i < argv_.size(); ++i) {
    if (used_[i]) continue;
    if (argv_[i] == name) {
      if (i + 1 >= argv_.size()) throw InputError(name + " needs a value");
      used_[i] = used_[i + 1] = true;
      out.push_back(argv_[i + 1]);
      ++i;
    } else if (argv_[i].rfind(name + "=", 0) == 0) {
      used_[i] = true;
      out.push_back(argv_[i].substr(name.size() + 1));
    }
  }
  return out;
}

std::optional<double> Args::number(const std::string& name, double min, double max) {
  auto v = value(name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  double x = std::strtod(v->c_str(), &end);
  if (end == v->c_str() || *end != '\0' || !std::isfinite(x))
    throw InputError(name + " " + *v + ": not a number");
  if (x < min || x > max)
    throw InputError(name + " " + *v + ": out of range [" + std::to_string(min) + ", " +
                     std::to_string(max) + "]");
  return x;
}

std::optional<long> Args::integer(const std::string& name, long min, long max) {
  auto v = value(name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  long x = std::strtol(v->c_str(), &end, 10);
  if (end == v->c_str() || *end != '\0') throw InputError(name + " " + *v + ": not an integer");
  if (x < min || x > max)
    throw InputError(name + " " + *v + ": out of range [" + std::to_string(min) + ", " +
                     std::to_string(max) + "]");
  return x;
}

std::string Args::positional(const std::string& what) {
  auto p = optional_positional();
  if (!p) throw InputError("missing " + what + " (see buoyscope " + command_ + " --help)");
  return *p;
}

std::optional<std::string> Args::optional_positional() {
  for (size_t i = 0; i < argv_.size(); ++i)
    if (!used_[i] && (argv_[i].empty() || argv_[i][0] != '-')) {
      used_[i] = true;
      return argv_[i];
    }
  return std::nullopt;
}

void Args::finish() {
  for (size_t i = 0; i < argv_.size(); ++i)
    if (!used_[i])
      throw InputError("unexpected argument '" + argv_[i] + "' (see buoyscope " + command_ +
                       " --help)");
}

ParamSet load_scenario(const std::string& path, const std::vector<std::string>& sets) {
  ParamSet p = ParamSet::load_file(path);
  for (const auto& s : sets) p.apply_override(s);
  return p;
}

void make_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError(dir + ": cannot create output folder (" + ec.message() + ")");
}

void write_text_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write");
    out << text;
    out.flush();
    if (!out) throw InputError(path + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError(path + ": cannot write (" + ec.message() + ")");
}

static double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

Progress::Progress(std::string label, double total)
    : label_(std::move(label)), total_(total), tty_(isatty(STDERR_FILENO)), start_(now_s()) {}

void Progress::update(double done) {
  if (!tty_ || total_ <= 0) return;
  const double t = now_s();
  if (t - last_ < 0.1 && done < total_) return;
  last_ = t;
  const double f = std::clamp(done / total_, 0.0, 1.0);
  const double el = t - start_;
  const double eta = f > 1e-6 ? el * (1 - f) / f : 0.0;
  const int width = 30, fill = static_cast<int>(f * width);
  std::string bar(fill, '#');
  bar += std::string(width - fill, '.');
  std::fprintf(stderr, "\r%s [%s] %5.1f%%  elapsed %5.1fs  ETA %5.1fs ", label_.c_str(),
               bar.c_str(), 100 * f, el, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!tty_) return;
  update(total_);
  std::fprintf(stderr, "\n");
}

}  // namespace bs::app
