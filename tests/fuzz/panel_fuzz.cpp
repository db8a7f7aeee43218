// Fuzz target: panel declarations, the keyword arguments of the Python panel calls
// (buoyscope.Panel.section / slider / checkbox / combo, engine/script/panel_bindings.cpp) as TOML
// tables, converted with the same rules as the bindings, then values moved to:
//   [[control]]
//   type = "slider"            # slider | checkbox | combo | section
//   param = "waves.frequency_hz"   # section: name = "Waves"
//   label = "wave frequency"   # optional, as are unit, min, max, step, value, help, choices
//   [[move]]
//   param = "waves.frequency_hz"
//   value = 1.2                # display units, as the window or Panel.set passes it
// Each declaration goes to ui::Panel; an accepted initial value and every accepted move are
// applied to a scenario as the explorer does (Session::set validates against the declaration).
// Properties: a value a control accepts is accepted by its parameter; a rejected declaration
// adds no control.
#include <toml++/toml.h>

#include <cstdint>

#include "fuzz.hpp"
#include "session/panel.hpp"

namespace {

std::optional<bs::ParamValue> display_value(const toml::node* n) {
  if (!n) return std::nullopt;
  if (auto i = n->value_exact<std::int64_t>()) return bs::ParamValue(*i);
  if (auto d = n->value_exact<double>()) return bs::ParamValue(*d);
  if (auto b = n->value_exact<bool>()) return bs::ParamValue(*b);
  if (auto s = n->value_exact<std::string>()) return bs::ParamValue(*s);
  throw bs::InputError("value: a number, true/false or a string");
}

std::optional<double> number(const toml::table& t, const char* key) {
  const toml::node* n = t.get(key);
  if (!n) return std::nullopt;
  if (auto i = n->value_exact<std::int64_t>()) return static_cast<double>(*i);
  if (auto d = n->value_exact<double>()) return *d;
  throw bs::InputError(std::string(key) + ": a number");
}

std::string text(const toml::table& t, const char* key) {
  const toml::node* n = t.get(key);
  if (!n) return "";
  if (auto s = n->value_exact<std::string>()) return *s;
  throw bs::InputError(std::string(key) + ": a string");
}

// One declaration, converted as panel_bindings.cpp converts the Python arguments.
void declare(bs::ui::Panel& p, const toml::table& t) {
  const std::string type = text(t, "type"), param = text(t, "param");
  if (type == "section") return p.section(text(t, "name"));
  bs::ui::ControlOptions o;
  o.label = text(t, "label");
  o.help = text(t, "help");
  const auto value = display_value(t.get("value"));
  if (type == "slider") {
    o.unit = text(t, "unit");
    o.min = number(t, "min");
    o.max = number(t, "max");
    o.step = number(t, "step");
    if (value) {
      if (const auto* i = std::get_if<std::int64_t>(&*value))
        o.initial = static_cast<double>(*i);
      else if (const auto* d = std::get_if<double>(&*value))
        o.initial = *d;
      else
        throw bs::InputError("panel slider '" + param + "': value must be a number");
    }
    p.slider(param, o);
  } else if (type == "checkbox") {
    if (value && !std::holds_alternative<bool>(*value))
      throw bs::InputError("panel checkbox '" + param + "': value must be True or False");
    o.initial = value;
    p.checkbox(param, o);
  } else if (type == "combo") {
    if (const auto* a = t.get_as<toml::array>("choices"))
      for (const auto& c : *a) {
        auto s = c.value_exact<std::string>();
        if (!s) throw bs::InputError("choices: strings");
        o.choices.push_back(*s);
      }
    if (value && !std::holds_alternative<std::string>(*value))
      throw bs::InputError("panel combo '" + param + "': value must be a string");
    o.initial = value;
    p.combo(param, o);
  } else {
    throw bs::InputError("type: slider, checkbox, combo or section");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  toml::table doc;
  try {
    doc = toml::parse(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const toml::parse_error&) {
    return 0;
  }
  bs::ui::Panel panel;
  bs::Scenario s;
  if (const auto* controls = doc.get_as<toml::array>("control"))
    for (const auto& c : *controls) {
      const auto* t = c.as_table();
      if (!t) continue;
      const size_t before = panel.controls().size();
      bool accepted = false;
      bs::fuzz::expect_user_errors([&] {
        declare(panel, *t);
        accepted = true;
      });
      if (!accepted)
        bs::fuzz::require(panel.controls().size() == before,
                          "a rejected declaration adds no control");
      else if (panel.controls().size() > before && panel.controls().back().initial) {
        const auto& ctl = panel.controls().back();
        try {
          s.set(ctl.param, *ctl.initial, "panel initial value");
        } catch (const bs::InputError& e) {
          std::fprintf(stderr, "%s\n", e.what());
          bs::fuzz::require(false, "an initial value the control accepts suits its parameter");
        }
      }
    }
  if (const auto* moves = doc.get_as<toml::array>("move"))
    for (const auto& m : *moves) {
      const auto* t = m.as_table();
      if (!t) continue;
      bs::fuzz::expect_user_errors([&] {
        const auto v = display_value(t->get("value"));
        if (!v) return;
        const std::string param = text(*t, "param");
        const bs::ParamValue pv = panel.value_for(param, *v);
        try {
          s.set(param, pv, "panel");
        } catch (const bs::InputError& e) {
          std::fprintf(stderr, "%s\n", e.what());
          bs::fuzz::require(false, "a value the control accepts suits its parameter");
        }
      });
    }
  return 0;
}
