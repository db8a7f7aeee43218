// Declarative description of the explorer's control panel: sliders, checkboxes and combos bound
// to named parameters of the one parameter table, grouped in sections. Scripts build a Panel
// (Python `buoyscope.Panel`); the ImGui window draws it; a headless run applies it to a Session.
// Every declaration is checked against the parameter's declaration (kind, range, choices, unit)
// and rejected with an InputError naming the control. GL-free and Python-free.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/params.hpp"

namespace bs::ui {

enum class ControlType { Slider, Checkbox, Combo };

struct Control {
  ControlType type = ControlType::Slider;
  std::string param;                  // parameter key, e.g. "waves.frequency_hz"
  std::string label;                  // shown text (default: the parameter's name)
  std::string unit;                   // display unit (default: the parameter's unit)
  double scale = 1;                   // display value = parameter value * scale (unit conversion)
  double min = 0, max = 1, step = 0;  // slider range and step, display units (step 0 = free)
  std::optional<ParamValue> initial;  // applied at start when set (parameter units)
  std::vector<std::string> choices;   // combo: the offered subset of the declared choices
  std::string section;
  std::string help;
  // Display value <-> parameter value (Real parameters; Int parameters round).
  double to_display(double v) const { return v * scale; }
  double from_display(double d) const { return d / scale; }
};

struct ControlOptions {
  std::string label, unit, help;
  std::optional<double> min, max, step;
  std::optional<ParamValue> initial;  // display units for sliders
  std::vector<std::string> choices;
};

class Panel {
 public:
  explicit Panel(const ParamTable& table = ParamTable::global()) : table_(&table) {}

  // Section that following declarations go into (created on first use, kept in order).
  void section(const std::string& name);
  // Declarations; throw InputError("panel control 'key': ...") on a bad declaration.
  const Control& slider(const std::string& param, const ControlOptions& o);
  const Control& checkbox(const std::string& param, const ControlOptions& o);
  const Control& combo(const std::string& param, const ControlOptions& o);

  const std::vector<Control>& controls() const { return controls_; }
  const std::vector<std::string>& sections() const { return sections_; }
  const Control* find(const std::string& param) const;
  bool empty() const { return controls_.empty(); }
  void clear();

  // Check a value for a control (display units for sliders) and convert it to the parameter's
  // value; throws InputError naming the control and its range.
  ParamValue value_for(const std::string& param, const ParamValue& display_value) const;

  // The default panel (wave frequency, clutch torque, initial pendulum angle, wave amplitude,
  // pendulum mass, hydro model), ranges from the parameter table narrowed to useful spans.
  static Panel default_panel(const ParamTable& table = ParamTable::global());

 private:
  const ParamSpec& spec_for(const std::string& param, const char* what) const;
  ParamValue value_for_control(const Control& c, const ParamValue& v) const;
  const Control& add(Control c);
  const ParamTable* table_;
  std::vector<Control> controls_;
  std::vector<std::string> sections_;
  std::string current_ = "Parameters";
};

// The default panel as a Python panel script: the text of assets/scripts/panel_default.py.
std::string default_panel_script();

// Display-unit conversion factor from a parameter unit to a display unit ("rad" -> "deg":
// 57.29...), or nullopt when the two are not convertible. Same unit -> 1.
std::optional<double> unit_scale(const std::string& param_unit, const std::string& display_unit);

}  // namespace bs::ui
