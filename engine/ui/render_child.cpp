// The explorer's `buoyscope render` child; see render_child.hpp.
#include "ui/render_child.hpp"

#include <cctype>
#include <cstdlib>

#include "core/error.hpp"

namespace bs::ui {

RenderChild::RenderChild(const std::vector<std::string>& argv) {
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

RenderChild::~RenderChild() = default;  // Child: SIGTERM and wait while it runs

void RenderChild::take() {
  std::string& out = child_.output();
  text_.append(out);
  out.clear();
  // The bar redraws "\rrender [###   ]  42.0%  elapsed ..." in place: the last number before '%'.
  const size_t pct = text_.rfind('%');
  if (pct != std::string::npos) {
    size_t a = pct;
    while (a > 0 && (std::isdigit(static_cast<unsigned char>(text_[a - 1])) || text_[a - 1] == '.'))
      --a;
    if (a < pct) progress_ = std::atof(text_.substr(a, pct - a).c_str()) / 100.0;
  }
  if (text_.size() > 65536) text_.erase(0, text_.size() - 8192);
}

bool RenderChild::poll() {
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

std::string RenderChild::last_message() const {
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

}  // namespace bs::ui
