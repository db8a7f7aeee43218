// What a script declares for the explorer: the panel, per-frame callbacks and keyboard
// shortcuts, plus the explorer's own session when a window is running. One registry per binary
// (the app's embedded interpreter, or the importable extension module).
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "session/panel.hpp"
#include "session/replay_control.hpp"
#include "session/session.hpp"

namespace bs::script {

struct KeyBinding {
  std::string key;  // normalized name: "a".."z", "0".."9", "f1".."f12"
  pybind11::function fn;
  std::string help;
};

struct Registry {
  std::shared_ptr<ui::Panel> panel = std::make_shared<ui::Panel>();
  std::vector<pybind11::function> frame_callbacks;
  std::vector<KeyBinding> keys;
  std::shared_ptr<ui::Session> explorer;      // set by `buoyscope explore SCENARIO`
  std::shared_ptr<ui::ReplayControl> replay;  // set by `buoyscope explore RUN_DIR ...`
  // What callbacks get and buoyscope.explorer() returns: the session, the recorded-run
  // explorer, or None.
  pybind11::object explorer_object() const {
    if (replay) return pybind11::cast(replay);
    if (explorer) return pybind11::cast(explorer);
    return pybind11::none();
  }
  void clear_callbacks() {
    frame_callbacks.clear();
    keys.clear();
  }
};

Registry& registry();

// Keys the explorer uses itself (scripts cannot rebind them).
const std::vector<std::string>& reserved_keys();
// "A" -> "a", "F5" -> "f5"; throws InputError for anything else.
std::string normalize_key(const std::string& key);

// Adds every class and function of the `buoyscope` module to m.
void bind_buoyscope(pybind11::module_& m);

}  // namespace bs::script
