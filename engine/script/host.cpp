// Embedded interpreter; see host.hpp.
#include "script/host.hpp"

#include <pybind11/embed.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "core/error.hpp"
#include "registry.hpp"

namespace py = pybind11;

PYBIND11_EMBEDDED_MODULE(buoyscope, m) {
  bs::script::bind_buoyscope(m);
  m.attr("embedded") = true;
}

namespace bs::script {

namespace {

// Prints the active Python error; returns the exit code it stands for (core/error.hpp): bad input
// (an InputError, 2) and a model that cannot go on (a ModelError, 3) are the message and where it
// was raised, as the command line prints them; any other error its whole traceback (1, Python's
// own code).
int report(py::error_already_set& e) {
  if (e.matches(PyExc_KeyboardInterrupt)) {  // Ctrl-C / SIGTERM, not caught by the script
    std::string where;
    try {
      py::list frames = py::module_::import("traceback").attr("extract_tb")(e.trace());
      if (!frames.empty()) {
        py::object last = frames[frames.size() - 1];
        where = " at " + py::str(last.attr("filename")).cast<std::string>() + ":" +
                py::str(last.attr("lineno")).cast<std::string>();
      }
    } catch (...) {
    }
    const std::string what = py::str(e.value());
    std::cerr << "script: interrupted" << where << (what.empty() ? "" : " (" + what + ")")
              << "; what the script wrote before is kept\n";
    return kExitInterrupted;
  }
  if (e.matches(PyExc_SystemExit)) {
    py::object code = e.value().attr("code");
    if (code.is_none()) return kExitOk;
    if (py::isinstance<py::int_>(code)) return code.cast<int>();
    std::cerr << std::string(py::str(code)) << "\n";
    return kExitFailure;
  }
  py::object mod = py::module_::import("buoyscope");
  const bool input = PyErr_GivenExceptionMatches(e.type().ptr(), mod.attr("InputError").ptr());
  const bool model = PyErr_GivenExceptionMatches(e.type().ptr(), mod.attr("ModelError").ptr());
  if (input || model) {
    std::string where;
    try {
      py::list frames = py::module_::import("traceback").attr("extract_tb")(e.trace());
      if (!frames.empty()) {
        py::object last = frames[frames.size() - 1];
        where = py::str(last.attr("filename")).cast<std::string>() + ":" +
                py::str(last.attr("lineno")).cast<std::string>() + ": ";
      }
    } catch (...) {
    }
    std::cerr << where << (model ? "model error: " : "error: ") << std::string(py::str(e.value()))
              << "\n";
    return model ? kExitModel : kExitInput;
  }
  try {
    py::object tb = py::module_::import("traceback");
    py::object lines = tb.attr("format_exception")(e.type(), e.value(), e.trace());
    std::cerr << py::str("").attr("join")(lines).cast<std::string>() << std::flush;
  } catch (...) {
    std::cerr << e.what() << "\n";
  }
  return kExitFailure;
}

}  // namespace

struct Host::Impl {
  // No Python signal handlers at start (the explorer's own loop); run_file installs them for a
  // script.
  py::scoped_interpreter interp{false};
  py::module_ mod;
};

Host::Host() : impl_(std::make_unique<Impl>()) {
  impl_->mod = py::module_::import("buoyscope");
}

Host::~Host() {
  registry().clear_callbacks();
  registry().explorer.reset();
  registry().replay.reset();
  registry().panel->clear();
  impl_->mod = py::module_();
}

namespace {
// The process's SIGINT / SIGTERM dispositions, put back when the script is done (the explorer
// runs its script first and then its own loop, where Ctrl-C must stop the app).
struct SignalsBack {
  struct sigaction i {
  }, t{};
  SignalsBack() {
    sigaction(SIGINT, nullptr, &i);
    sigaction(SIGTERM, nullptr, &t);
  }
  ~SignalsBack() {
    sigaction(SIGINT, &i, nullptr);
    sigaction(SIGTERM, &t, nullptr);
  }
};
}  // namespace

int Host::run_file(const std::string& path, const std::vector<std::string>& args) {
  const SignalsBack signals_back;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open script");
  std::string source((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    py::module_ sys = py::module_::import("sys");
    py::list argv;
    argv.append(path);
    for (const auto& a : args) argv.append(a);
    sys.attr("argv") = argv;
    const std::string dir = std::filesystem::absolute(path).parent_path().string();
    sys.attr("path").attr("insert")(0, dir);
    py::dict g;
    g["__name__"] = "__main__";
    g["__file__"] = path;
    g["__builtins__"] = py::module_::import("builtins");
    g["buoyscope"] = impl_->mod;
    g["bs"] = impl_->mod;
    py::object builtins = py::module_::import("builtins");
    // Ctrl-C and SIGTERM raise KeyboardInterrupt in the script (its long buoyscope calls stop
    // at their next sample), so that it can keep what it computed (try / finally) and the
    // command exits 130 with a message.
    py::exec(
        "import signal as _s\n"
        "def _stop(signum, frame):\n"
        "    raise KeyboardInterrupt('signal %d' % signum)\n"
        "_s.signal(_s.SIGINT, _stop)\n"
        "_s.signal(_s.SIGTERM, _stop)\n"
        "del _s, _stop\n");
    py::object code = builtins.attr("compile")(py::bytes(source), path, "exec");
    builtins.attr("exec")(code, g);
    // Flush Python's buffered output before the C++ side writes more.
    sys.attr("stdout").attr("flush")();
    sys.attr("stderr").attr("flush")();
    return 0;
  } catch (py::error_already_set& e) {
    const int rc = report(e);
    py::module_ sys = py::module_::import("sys");
    sys.attr("stdout").attr("flush")();
    return rc;
  }
}

void Host::set_explorer(std::shared_ptr<ui::Session> s) {
  registry().explorer = std::move(s);
}

void Host::set_replay(std::shared_ptr<ui::ReplayControl> r) {
  registry().replay = std::move(r);
}

std::shared_ptr<ui::Panel> Host::panel() const {
  return registry().panel;
}

bool Host::callback_failed(py::error_already_set& e, const std::string& what) {
  if (e.matches(PyExc_SystemExit)) {  // sys.exit(code) / buoyscope.quit(code): close
    exit_code_ = report(e);
    std::cerr << "buoyscope: " << what << " called sys.exit(" << *exit_code_
              << "); closing the explorer\n";
    return false;
  }
  std::cerr << "buoyscope: " << what << " raised " << e.type().attr("__name__").cast<std::string>()
            << ":\n";
  report(e);
  return true;
}

bool Host::call_frame_callbacks() {
  auto& cbs = registry().frame_callbacks;
  bool ok = true;
  for (size_t i = 0; i < cbs.size() && !exit_code_;) {
    try {
      cbs[i](registry().explorer_object());
      ++i;
    } catch (py::error_already_set& e) {
      if (callback_failed(e, "a per-frame callback")) {
        std::cerr << "buoyscope: the per-frame callback is removed; the explorer goes on\n";
        cbs.erase(cbs.begin() + static_cast<long>(i));
      } else {
        ++i;
      }
      ok = false;
    }
  }
  return ok;
}

bool Host::call_key(const std::string& key) {
  for (auto& b : registry().keys) {
    if (b.key != key) continue;
    try {
      b.fn(registry().explorer_object());
    } catch (py::error_already_set& e) {
      callback_failed(e, "the key '" + key + "' callback");
    }
    return true;
  }
  return false;
}

std::vector<std::pair<std::string, std::string>> Host::key_help() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& b : registry().keys) out.emplace_back(b.key, b.help);
  return out;
}

}  // namespace bs::script
