// The embedded Python interpreter used by `buoyscope script` and `buoyscope explore --script`:
// the `buoyscope` module is built in (the same bindings as the extension module), scripts run
// as __main__ with `buoyscope` and `bs` pre-imported. An uncaught exception prints Python's
// traceback (file and line) and gives a non-zero exit code; files already written are kept.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pybind11 {
class error_already_set;
}

namespace bs::ui {
class Panel;
class Session;
struct ReplayControl;
}  // namespace bs::ui

namespace bs::script {

class Host {
 public:
  Host();  // starts the interpreter (one Host per process)
  ~Host();
  Host(const Host&) = delete;
  Host& operator=(const Host&) = delete;

  // Runs FILE with sys.argv = [FILE, args...]. Returns 0, the SystemExit code, 2 for an uncaught
  // buoyscope.InputError, 1 for any other exception (traceback printed to stderr).
  int run_file(const std::string& path, const std::vector<std::string>& args);

  // Explorer integration.
  void set_explorer(std::shared_ptr<ui::Session> s);
  // The recorded-run explorer's controls (`explore RUN_DIR ... --script`).
  void set_replay(std::shared_ptr<ui::ReplayControl> r);
  std::shared_ptr<ui::Panel> panel() const;  // what the script declared (may be empty)
  // Calls the per-frame callbacks; a callback that raises prints its traceback and is removed.
  // Returns false when one raised. sys.exit(code) in a callback (per-frame or key) asks the
  // explorer to close: exit_requested() then holds the code.
  bool call_frame_callbacks();
  std::optional<int> exit_requested() const { return exit_code_; }
  // Runs the script binding for `key` (normalized name); false when unbound.
  bool call_key(const std::string& key);
  std::vector<std::pair<std::string, std::string>> key_help() const;  // (key, help)

 private:
  struct Impl;
  // A callback raised: prints what happened; false for SystemExit (the exit code is kept).
  bool callback_failed(pybind11::error_already_set& e, const std::string& what);
  std::unique_ptr<Impl> impl_;
  std::optional<int> exit_code_;
};

}  // namespace bs::script
