// The explorer's `buoyscope render` children; see render_launcher.hpp.
#include "render_launcher.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>

#include "core/error.hpp"
#include "core/process.hpp"

namespace bs::app {
namespace {

class RenderChild final : public ui::RenderTask {
 public:
  explicit RenderChild(const std::vector<std::string>& argv) {
    SpawnOptions o;
    o.argv = argv;
    o.in = Redirect::Null();
    o.out = Redirect::Null();
    o.err = Redirect::Capture();  // its progress bar and messages
    try {
      child_ = spawn(o);
    } catch (const SpawnError& e) {
      throw InputError("cannot start " + argv[0] + " render: " + e.cause());
    }
  }
  // Child_: SIGTERM and wait while it runs.

  bool poll() override {
    if (done_) return true;
    child_.read_output(0);
    take();
    if (const auto st = child_.try_wait()) {  // reads what is left of its output
      take();
      done_ = true;
      exit_code_ = st->shell_code();
      if (exit_code_ == 0) progress_ = 1;
    }
    return done_;
  }
  double progress() const override { return progress_; }
  int exit_code() const override { return exit_code_; }
  // The child's last line of output that is not its progress bar (its message or error).
  std::string message() const override {
    size_t end = text_.size();
    while (end > 0) {
      const size_t nl = text_.find_last_of("\n\r", end - 1);
      const size_t a = nl == std::string::npos ? 0 : nl + 1;
      const std::string line = text_.substr(a, end - a);
      if (!line.empty() && line.find('%') == std::string::npos) return line;
      if (nl == std::string::npos) break;
      end = nl;
    }
    return "";
  }

 private:
  void take() {
    std::string& out = child_.output();
    text_.append(out);
    out.clear();
    // The bar redraws "\rrender [###   ]  42.0%  elapsed ..." in place: the last number before
    // '%'.
    const size_t pct = text_.rfind('%');
    if (pct != std::string::npos) {
      size_t a = pct;
      while (a > 0 &&
             (std::isdigit(static_cast<unsigned char>(text_[a - 1])) || text_[a - 1] == '.'))
        --a;
      if (a < pct) progress_ = std::atof(text_.substr(a, pct - a).c_str()) / 100.0;
    }
    if (text_.size() > 65536) text_.erase(0, text_.size() - 8192);
  }

  Child child_;
  bool done_ = false;
  int exit_code_ = -1;
  double progress_ = 0;
  std::string text_;
};

std::string exact(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

}  // namespace

ui::RenderLauncher render_launcher() {
  return [](const ui::RangeRender& r) -> std::unique_ptr<ui::RenderTask> {
    const std::string exe = executable_path();
    if (exe.empty()) throw InputError("cannot find the buoyscope executable (/proc/self/exe)");
    std::vector<std::string> argv{
        exe,       "render",       r.run_dir,    "--out",           r.out_dir,
        "--start", exact(r.start), "--duration", exact(r.duration), "--progress",
        "bar"};
    for (const auto& a : r.render_sets) argv.insert(argv.end(), {"--set", a});
    if (!r.camera.empty()) argv.insert(argv.end(), {"--camera", r.camera});
    return std::make_unique<RenderChild>(argv);
  };
}

}  // namespace bs::app
