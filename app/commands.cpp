// Shared CLI helpers: argument parsing, scenario loading with --set, atomic writes, progress.
#include "commands.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/error.hpp"
#include "core/text.hpp"

namespace bs::app {

std::vector<Command>& commands() {
  static std::vector<Command> list;
  return list;
}

const Command* find_command(const std::string& name) {
  for (const auto& c : commands())
    if (c.name == name) return &c;
  return nullptr;
}

Option set_option() {
  return {"--set", "section.key=value",
          "override a parameter with TOML value syntax (--set waves.amplitude=0.03, --set "
          "hydro.model='\"weak-scatterer\"'; strings may go bare: --set pto.type=linear)",
          true};
}

// Word-wrap `text` to `width` columns, every line after the first indented by `indent`.
std::string wrap(const std::string& text, size_t width, size_t indent) {
  std::string out, line;
  size_t start = 0;
  auto flush = [&] {
    if (!out.empty()) out += "\n" + std::string(indent, ' ');
    out += line;
    line.clear();
  };
  while (start < text.size()) {
    size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && indent + line.size() + 1 + word.size() > width) flush();
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  if (!line.empty()) flush();
  return out;
}

std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

std::string Command::help() const {
  std::string h = "usage: buoyscope " + name;
  if (!arguments.empty()) h += " " + arguments;
  if (!options.empty()) h += " [options]";
  h += "\n\n" + description;
  if (!description.empty() && description.back() != '\n') h += "\n";
  if (options.empty()) return h;
  h += "\noptions:\n";
  for (const auto& o : options) {
    std::string lead = "  " + o.name + (o.value.empty() ? "" : " " + o.value);
    if (o.repeat) lead += " (repeatable)";
    const size_t col = 26;
    if (lead.size() + 2 > col) {
      h += lead + "\n" + std::string(col, ' ');
    } else {
      h += lead + std::string(col - lead.size(), ' ');
    }
    h += wrap(o.help, 100, col) + "\n";
  }
  h += "  --help                  this text\n";
  return h;
}

const Option* Command::option(const std::string& n) const {
  for (const auto& o : options)
    if (o.name == n) return &o;
  return nullptr;
}

Args::Args(const Command& command, std::vector<std::string> argv)
    : command_(&command), argv_(std::move(argv)), used_(argv_.size(), false) {}

const Option& Args::declared(const std::string& name, bool takes_value) const {
  const Option* o = command_->option(name);
  if (!o || o->value.empty() == takes_value)
    throw std::logic_error("buoyscope " + command_->name + ": option " + name +
                           " is read but not declared " + (takes_value ? "with" : "without") +
                           " a value");
  return *o;
}

bool Args::flag(const std::string& name) {
  declared(name, false);
  bool seen = false;
  for (size_t i = 0; i < argv_.size(); ++i)
    if (!used_[i] && argv_[i] == name) {
      if (seen) throw InputError(name + " given more than once");
      used_[i] = true;
      seen = true;
    }
  return seen;
}

std::optional<std::string> Args::value(const std::string& name) {
  if (declared(name, true).repeat)
    throw std::logic_error("buoyscope " + command_->name + ": " + name + " is repeatable");
  auto v = values(name);
  if (v.size() > 1) throw InputError(name + " given more than once");
  if (v.empty()) return std::nullopt;
  return v[0];
}

std::vector<std::string> Args::values(const std::string& name) {
  declared(name, true);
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
    throw InputError(name + " " + *v + ": out of range [" + short_number(min) + ", " +
                     short_number(max) + "]");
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
  if (!p) throw InputError("missing " + what + " (see buoyscope " + command_->name + " --help)");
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

std::vector<std::string> Args::rest() {
  std::vector<std::string> out;
  for (size_t i = 0; i < argv_.size(); ++i)
    if (!used_[i]) {
      used_[i] = true;
      out.push_back(argv_[i]);
    }
  return out;
}

void Args::finish() {
  for (size_t i = 0; i < argv_.size(); ++i) {
    if (used_[i]) continue;
    std::string msg = "unexpected argument '" + argv_[i] + "'";
    const std::string& a = argv_[i];
    if (a.size() > 1 && a[0] == '-') {
      std::vector<std::string> names = {"--help"};
      for (const auto& o : command_->options) names.push_back(o.name);
      const std::string name = a.substr(0, a.find('='));
      const std::string best = closest_name(name, names, std::max<size_t>(2, name.size() / 4));
      if (!best.empty() && best != name) msg += " (did you mean '" + best + "'?)";
    }
    throw InputError(msg + " (see buoyscope " + command_->name + " --help)");
  }
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& sets) {
  Scenario p = Scenario::load_file(path);
  for (const auto& s : sets) p.apply_override(s);
  return p;
}

static double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

Option progress_option() {
  return {"--progress", "MODE",
          "auto (default: a bar on a terminal, else a line every 10 %), bar, plain or none"};
}

ProgressMode progress_mode(Args& args) {
  const auto v = args.value("--progress");
  if (!v || *v == "auto") return ProgressMode::Auto;
  if (*v == "bar") return ProgressMode::Bar;
  if (*v == "plain") return ProgressMode::Plain;
  if (*v == "none") return ProgressMode::None;
  throw InputError("--progress " + *v + ": expected auto, bar, plain or none");
}

Progress::Progress(std::string label, double total, ProgressMode mode, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      mode_(mode == ProgressMode::Auto
                ? (isatty(STDERR_FILENO) ? ProgressMode::Bar : ProgressMode::Plain)
                : mode),
      start_(now_s()) {}

std::string Progress::counts() const {
  std::string s;
  if (!unit_.empty())
    s = short_number(std::min(done_, total_)) + " of " + short_number(total_) + " " + unit_ + ", ";
  if (!note_.empty()) s += note_ + ", ";
  return s;
}

void Progress::update(double done) {
  if (mode_ == ProgressMode::None || total_ <= 0) return;
  done_ = done;
  const double t = now_s();
  const double f = std::clamp(done / total_, 0.0, 1.0);
  const double el = t - start_;
  const double eta = f > 1e-6 ? el * (1 - f) / f : 0.0;
  if (mode_ == ProgressMode::Plain) {
    const int decile = static_cast<int>(std::floor(f * 10 + 1e-9));
    if (decile <= printed_decile_) return;
    printed_decile_ = decile;
    std::fprintf(stderr, "%s: %3d%% (%selapsed %.1f s, ETA %.1f s)\n", label_.c_str(), 10 * decile,
                 counts().c_str(), el, eta);
    std::fflush(stderr);
    return;
  }
  if (t - last_ < 0.1 && done < total_) return;
  last_ = t;
  const int width = 30, fill = static_cast<int>(f * width);
  std::string bar(fill, '#');
  bar += std::string(width - fill, '.');
  char line[512];
  int n = std::snprintf(line, sizeof line, "\r%s [%s] %5.1f%%  elapsed %5.1fs  ETA %5.1fs ",
                        label_.c_str(), bar.c_str(), 100 * f, el, eta);
  std::string text = n > 0 ? std::string(line, std::min<size_t>(n, sizeof line - 1)) : "\r";
  if (!note_.empty()) text += " " + note_ + " ";
  const int shown = static_cast<int>(text.size()) - 1;                   // without the \r
  if (shown < bar_width_) text += std::string(bar_width_ - shown, ' ');  // a longer note before
  bar_width_ = std::max(bar_width_, shown);
  std::fputs(text.c_str(), stderr);
  std::fflush(stderr);
}

void Progress::message(const std::string& line) {
  if (mode_ == ProgressMode::Bar && bar_width_ > 0) {
    std::fprintf(stderr, "\r%s\r", std::string(bar_width_, ' ').c_str());
    bar_width_ = 0;
    last_ = -1;  // redrawn at the next update
  }
  std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
}

Progress::~Progress() {
  if (mode_ == ProgressMode::Bar && bar_width_ > 0 && !ended_) std::fprintf(stderr, "\n");
}

void Progress::finish() {
  if (mode_ == ProgressMode::None) return;
  ended_ = true;
  // A bar at 100 % that a message then cleared stays cleared (the message said the end).
  if (mode_ == ProgressMode::Bar && bar_width_ == 0 && last_ < 0 && done_ >= total_) return;
  update(total_);
  if (mode_ == ProgressMode::Bar) std::fprintf(stderr, "\n");
}

void Progress::stop() {
  if (mode_ == ProgressMode::None) return;
  ended_ = true;
  if (mode_ == ProgressMode::Bar) std::fprintf(stderr, "\n");
  const double pct = total_ > 0 ? 100 * std::clamp(done_ / total_, 0.0, 1.0) : 0.0;
  const std::string note = note_.empty() ? "" : " (" + note_ + ")";
  if (unit_.empty())
    std::fprintf(stderr, "%s: stopped at %.0f %%%s, elapsed %.1f s\n", label_.c_str(), pct,
                 note.c_str(), now_s() - start_);
  else
    std::fprintf(stderr, "%s: stopped at %s of %s %s (%.0f %%), elapsed %.1f s\n", label_.c_str(),
                 short_number(std::max(done_, 0.0)).c_str(), short_number(total_).c_str(),
                 unit_.c_str(), pct, now_s() - start_);
}

std::string count_text(std::size_t n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

std::string wall_time_text(double s) {
  char b[48];
  if (!(s >= 0) || !std::isfinite(s)) return "?";
  if (s < 10)
    std::snprintf(b, sizeof b, "%.1f s", s);
  else if (s < 60)
    std::snprintf(b, sizeof b, "%.0f s", s);
  else if (s < 3600) {
    const long r = std::lround(s);
    std::snprintf(b, sizeof b, "%ld min %02ld s", r / 60, r % 60);
  } else if (s < 86400 * 3) {
    const long r = std::lround(s / 60);
    std::snprintf(b, sizeof b, "%ld h %02ld min", r / 60, r % 60);
  } else {
    std::snprintf(b, sizeof b, "%.1f days", s / 86400);
  }
  return b;
}

std::string byte_size_text(double bytes) {
  char b[48];
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (bytes >= 999.5 && u < 5) bytes /= 1000, ++u;
  if (u == 0)
    std::snprintf(b, sizeof b, "%.0f B", bytes);
  else
    std::snprintf(b, sizeof b, "%.3g %s", bytes, units[u]);
  return b;
}

WallEstimate::WallEstimate(double total, double min_wall_s, double min_fraction)
    : total_(total), min_wall_(min_wall_s), min_fraction_(min_fraction), created_(now_s()) {}

bool WallEstimate::update(double done) {
  if (made_) return false;
  const double t = now_s();
  if (first_ < 0) {
    first_ = t;
    first_done_ = done;
    return false;
  }
  const double did = done - first_done_, span = t - first_;
  if (!(did > 0)) return false;
  if (span < min_wall_ && did < min_fraction_ * (total_ - first_done_) && done < total_)
    return false;
  made_ = true;
  measured_s_ = span;
  done_at_ = done;
  total_s_ = (t - created_) + span / did * std::max(0.0, total_ - done);
  return true;
}

std::string WallEstimate::text() const {
  return "estimated " + wall_time_text(total_s_) + " wall time (from the first " +
         wall_time_text(measured_s_) + ")";
}

}  // namespace bs::app
