// The explorer's `buoyscope render` child; see render_child.hpp.
#include "ui/render_child.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "core/error.hpp"

extern char** environ;

namespace bs::ui {

RenderChild::RenderChild(const std::vector<std::string>& argv) {
  int p[2];
  if (pipe2(p, O_CLOEXEC) != 0)
    throw InputError(std::string("cannot start `buoyscope render`: pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, p[1], 2);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int rc = posix_spawn(&pid_, argv[0].c_str(), &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(p[1]);
  if (rc != 0) {
    close(p[0]);
    throw InputError("cannot start " + argv[0] + " render: " + std::strerror(rc));
  }
  fd_ = p[0];
  fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);
}

RenderChild::~RenderChild() {
  if (!done_ && pid_ > 0) {
    kill(pid_, SIGTERM);  // render stops after the current frame and finalizes the video
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  if (fd_ >= 0) close(fd_);
}

void RenderChild::take(const char* data, size_t n) {
  text_.append(data, n);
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
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fd_, buf, sizeof buf);
    if (n > 0) {
      take(buf, static_cast<size_t>(n));
      continue;
    }
    break;  // 0: closed, -1: EAGAIN (nothing yet) or an error
  }
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    for (ssize_t n; (n = read(fd_, buf, sizeof buf)) > 0;) take(buf, static_cast<size_t>(n));
    done_ = true;
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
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
