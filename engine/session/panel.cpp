// Panel declarations and their validation against the parameter table; see panel.hpp.
#include "session/panel.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/types.hpp"

namespace bs::ui {

namespace {

std::string num(double x) {
  std::ostringstream o;
  o.precision(10);
  o << x;
  return o.str();
}

struct UnitPair {
  const char* from;
  const char* to;
  double factor;
};
const UnitPair kUnits[] = {
    {"rad", "deg", 180.0 / kPi},  {"rad/s", "deg/s", 180.0 / kPi},
    {"rad/s", "rpm", 30.0 / kPi}, {"m", "cm", 100.0},
    {"m", "mm", 1000.0},          {"kg", "g", 1000.0},
    {"s", "ms", 1000.0},          {"deg", "rad", kPi / 180.0},
    {"W", "mW", 1000.0},
};

const char* type_name(ControlType t) {
  switch (t) {
    case ControlType::Slider:
      return "slider";
    case ControlType::Checkbox:
      return "checkbox";
    case ControlType::Combo:
      return "combo";
  }
  return "control";
}

}  // namespace

std::optional<double> unit_scale(const std::string& param_unit, const std::string& display_unit) {
  if (display_unit.empty() || display_unit == param_unit) return 1.0;
  for (const auto& u : kUnits)
    if (param_unit == u.from && display_unit == u.to) return u.factor;
  return std::nullopt;
}

void Panel::section(const std::string& name) {
  if (name.empty()) throw InputError("panel section: the name must not be empty");
  current_ = name;
}

const ParamSpec& Panel::spec_for(const std::string& param, const char* what) const {
  const ParamSpec* s = table_->find(param);
  if (!s) {
    std::string msg = std::string("panel ") + what + " '" + param + "': unknown parameter";
    const std::string best = table_->closest(param);
    if (!best.empty()) msg += " (did you mean '" + best + "'?)";
    throw InputError(msg);
  }
  if (find(param))
    throw InputError(std::string("panel ") + what + " '" + param +
                     "': the parameter already has a control");
  return *s;
}

const Control& Panel::add(Control c) {
  if (std::find(sections_.begin(), sections_.end(), c.section) == sections_.end())
    sections_.push_back(c.section);
  controls_.push_back(std::move(c));
  return controls_.back();
}

const Control& Panel::slider(const std::string& param, const ControlOptions& o) {
  const ParamSpec& s = spec_for(param, "slider");
  const std::string who = "panel slider '" + param + "'";
  if (s.kind != ParamKind::Real && s.kind != ParamKind::Int)
    throw InputError(who + ": a slider needs a real or integer parameter; " + param + " is " +
                     s.range_text() +
                     (s.kind == ParamKind::Bool     ? " (use a checkbox)"
                      : s.kind == ParamKind::Choice ? " (use a combo)"
                                                    : ""));
  Control c;
  c.type = ControlType::Slider;
  c.param = param;
  c.label = o.label.empty() ? s.name() : o.label;
  c.unit = o.unit.empty() ? s.unit : o.unit;
  c.help = o.help.empty() ? s.help : o.help;
  c.section = current_;
  const auto scale = unit_scale(s.unit, c.unit);
  if (!scale)
    throw InputError(who + ": unit '" + c.unit +
                     "' cannot be converted from the parameter's unit '" + s.unit + "' (use '" +
                     s.unit + "' or a known conversion: rad->deg, m->cm, ...)");
  c.scale = *scale;
  const bool wide = std::abs(s.min) >= 1e6 || std::abs(s.max) >= 1e6;
  if ((!o.min || !o.max) && wide)
    throw InputError(who + ": give min= and max= (the parameter's declared range " +
                     s.range_text() + " is too wide for a slider)");
  c.min = o.min ? *o.min : s.min * c.scale;
  c.max = o.max ? *o.max : s.max * c.scale;
  if (!std::isfinite(c.min) || !std::isfinite(c.max))
    throw InputError(who + ": min and max must be finite numbers");
  if (c.min > c.max)
    throw InputError(who + ": min " + num(c.min) + " is greater than max " + num(c.max));
  if (c.min == c.max) throw InputError(who + ": min and max are both " + num(c.min));
  const double pmin = c.from_display(c.min), pmax = c.from_display(c.max);
  const double lo = std::min(pmin, pmax), hi = std::max(pmin, pmax);
  const double tol = 1e-12 * std::max(1.0, std::max(std::abs(s.min), std::abs(s.max)));
  if (lo < s.min - tol || hi > s.max + tol)
    throw InputError(who + ": range [" + num(c.min) + ", " + num(c.max) + "] " + c.unit +
                     " is outside the parameter's declared range " + s.range_text() +
                     (c.scale != 1 ? " " + s.unit : std::string()));
  c.step = o.step.value_or(s.kind == ParamKind::Int ? 1.0 : 0.0);
  if (!(c.step >= 0) || c.step > c.max - c.min)
    throw InputError(who + ": step " + num(c.step) +
                     " must be >= 0 and at most max - min = " + num(c.max - c.min));
  if (s.kind == ParamKind::Int && (c.scale != 1 || c.step != std::round(c.step) || c.step < 1))
    throw InputError(who + ": an integer parameter needs a whole step >= 1 and no unit conversion");
  if (o.initial) c.initial = value_for_control(c, *o.initial);
  return add(std::move(c));
}

const Control& Panel::checkbox(const std::string& param, const ControlOptions& o) {
  const ParamSpec& s = spec_for(param, "checkbox");
  const std::string who = "panel checkbox '" + param + "'";
  if (s.kind != ParamKind::Bool)
    throw InputError(who + ": a checkbox needs a true/false parameter; " + param + " is " +
                     s.range_text());
  if (o.min || o.max || o.step || !o.choices.empty() || !o.unit.empty())
    throw InputError(who + ": a checkbox takes no min, max, step, unit or choices");
  Control c;
  c.type = ControlType::Checkbox;
  c.param = param;
  c.label = o.label.empty() ? s.name() : o.label;
  c.help = o.help.empty() ? s.help : o.help;
  c.section = current_;
  if (o.initial) c.initial = value_for_control(c, *o.initial);
  return add(std::move(c));
}

const Control& Panel::combo(const std::string& param, const ControlOptions& o) {
  const ParamSpec& s = spec_for(param, "combo");
  const std::string who = "panel combo '" + param + "'";
  if (s.kind != ParamKind::Choice)
    throw InputError(who + ": a combo needs a parameter with a list of choices; " + param + " is " +
                     s.range_text());
  if (o.min || o.max || o.step || !o.unit.empty())
    throw InputError(who + ": a combo takes no min, max, step or unit");
  Control c;
  c.type = ControlType::Combo;
  c.param = param;
  c.label = o.label.empty() ? s.name() : o.label;
  c.help = o.help.empty() ? s.help : o.help;
  c.section = current_;
  c.choices = o.choices.empty() ? s.choices : o.choices;
  for (const auto& ch : c.choices)
    if (std::find(s.choices.begin(), s.choices.end(), ch) == s.choices.end())
      throw InputError(who + ": '" + ch + "' is not one of the parameter's choices " +
                       s.range_text());
  if (o.initial) c.initial = value_for_control(c, *o.initial);
  return add(std::move(c));
}

const Control* Panel::find(const std::string& param) const {
  for (const auto& c : controls_)
    if (c.param == param) return &c;
  return nullptr;
}

void Panel::clear() {
  controls_.clear();
  sections_.clear();
  current_ = "Parameters";
}

ParamValue Panel::value_for_control(const Control& c, const ParamValue& v) const {
  const std::string who = std::string("panel ") + type_name(c.type) + " '" + c.param + "'";
  const ParamSpec& s = *table_->find(c.param);
  switch (c.type) {
    case ControlType::Slider: {
      double d = 0;
      if (const double* x = std::get_if<double>(&v))
        d = *x;
      else if (const auto* i = std::get_if<std::int64_t>(&v))
        d = static_cast<double>(*i);
      else
        throw InputError(who + ": expects a number");
      if (!(d >= c.min - 1e-12 * std::abs(c.min) && d <= c.max + 1e-12 * std::abs(c.max)))
        throw InputError(who + ": " + num(d) + " " + c.unit + " is outside the slider range [" +
                         num(c.min) + ", " + num(c.max) + "] " + c.unit);
      if (s.kind == ParamKind::Int) {
        if (d != std::round(d)) throw InputError(who + ": expects a whole number");
        return static_cast<std::int64_t>(d);
      }
      return c.from_display(d);
    }
    case ControlType::Checkbox:
      if (!std::holds_alternative<bool>(v)) throw InputError(who + ": expects true or false");
      return v;
    case ControlType::Combo: {
      const std::string* str = std::get_if<std::string>(&v);
      if (!str) throw InputError(who + ": expects one of its choices (a string)");
      if (std::find(c.choices.begin(), c.choices.end(), *str) == c.choices.end()) {
        std::string list;
        for (const auto& ch : c.choices) list += (list.empty() ? "" : ", ") + ("\"" + ch + "\"");
        throw InputError(who + ": \"" + *str + "\" is not one of " + list);
      }
      return v;
    }
  }
  return v;
}

ParamValue Panel::value_for(const std::string& param, const ParamValue& display_value) const {
  const Control* c = find(param);
  if (!c) throw InputError("panel: no control for parameter '" + param + "'");
  return value_for_control(*c, display_value);
}

namespace {

// The default panel, written down once: default_panel() builds it and default_panel_script()
// writes it as the shipped assets/scripts/panel_default.py (tests/session keeps the two equal).
struct DefaultControl {
  const char* section;
  ControlType type;
  const char* param;
  const char* label;
  const char* unit;  // sliders only
  double min, max, step;
};
const DefaultControl kDefaultPanel[] = {
    {"Waves", ControlType::Slider, "waves.frequency_hz", "wave frequency", "Hz", 0.3, 2.0, 0.01},
    {"Waves", ControlType::Slider, "waves.amplitude", "wave amplitude", "cm", 0.0, 10.0, 0.1},
    {"Power take-off", ControlType::Slider, "pto.torque", "clutch torque", "N m", 0.0, 1.0, 0.005},
    {"Pendulum", ControlType::Slider, "pendulum.initial_angle", "initial angle", "deg", -180.0,
     180.0, 1.0},
    {"Pendulum", ControlType::Slider, "pendulum.mass", "pendulum mass", "kg", 0.0, 5.0, 0.05},
    {"Hydrodynamics", ControlType::Combo, "hydro.model", "hydro model", "", 0, 0, 0},
};

std::string py_number(double x) {
  std::ostringstream o;
  o.precision(10);
  o << x;
  std::string s = o.str();
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

Panel Panel::default_panel(const ParamTable& table) {
  Panel p(table);
  for (const auto& d : kDefaultPanel) {
    p.section(d.section);
    ControlOptions o;
    o.label = d.label;
    if (d.type == ControlType::Slider) {
      o.unit = d.unit;
      o.min = d.min;
      o.max = d.max;
      o.step = d.step;
      p.slider(d.param, o);
    } else {
      p.combo(d.param, o);
    }
  }
  return p;
}

std::string default_panel_script() {
  std::string s =
      "\"\"\"The explorer's default panel, written out as a script: copy it and edit to make your "
      "own.\n"
      "   buoyscope explore assets/scenarios/default.toml --script "
      "assets/scripts/panel_default.py\n"
      "Each control is bound to a parameter of the scenario table; min/max/step/value are in the\n"
      "control's display unit (a unit other than the parameter's must be a known conversion, "
      "e.g.\n"
      "rad -> deg, m -> cm). What a change does is fixed per parameter (buoyscope.apply_mode): "
      "the\n"
      "clutch torque applies at once (live), the others restart the run at t = 0 (reset).\n"
      "Generated from the C++ default panel (engine/session/panel.cpp); tests/session keeps them "
      "equal.\"\"\"\n"
      "panel = bs.panel\n";
  std::string section;
  for (const auto& d : kDefaultPanel) {
    if (section != d.section) {
      section = d.section;
      s += "panel.section(\"" + section + "\")\n";
    }
    if (d.type == ControlType::Slider) {
      s += "panel.slider(\"" + std::string(d.param) + "\", label=\"" + d.label + "\", unit=\"" +
           d.unit + "\",\n             min=" + py_number(d.min) + ", max=" + py_number(d.max) +
           ", step=" + py_number(d.step) + ")\n";
    } else {
      s += "panel.combo(\"" + std::string(d.param) + "\", label=\"" + d.label + "\")\n";
    }
  }
  return s;
}

}  // namespace bs::ui
