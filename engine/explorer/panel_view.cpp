// ImGui layout of the explorer panel; see panel_view.hpp.
#include "explorer/panel_view.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"

namespace bs::ui {

// The panel's camera section (live and recorded-run explorers): presets and the mouse help.
void camera_section(const UiState& st, UiActions& act, int flags) {
  if (!ImGui::CollapsingHeader("Camera", flags)) return;
  for (const char* p : {"three-quarter", "side", "top", "follow"}) {
    if (ImGui::RadioButton(p, st.camera == p)) act.camera = p;
    ImGui::SameLine();
  }
  ImGui::NewLine();
  ImGui::TextDisabled("drag: orbit, wheel: zoom, right-drag: pan");
}

namespace {

void help_marker(const std::string& text) {
  if (text.empty() || !ImGui::IsItemHovered()) return;
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
  ImGui::TextUnformatted(text.c_str());
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

const char* rule_text(Apply a) {
  switch (a) {
    case Apply::Live:
      return "live";
    case Apply::Reset:
      return "resets";
    case Apply::View:
      return "view";
  }
  return "";
}

void try_set(Session& s, UiState& st, const std::string& key, const ParamValue& v) {
  try {
    const Apply a = s.set(key, v, "panel");
    st.status = key + " = " + Scenario::format_value(*s.params().table().find(key), v) + " (" +
                apply_name(a) + ")";
    st.status_error = false;
  } catch (const InputError& e) {
    st.status = e.what();
    st.status_error = true;
  }
}

void control(Session& s, const Control& c, UiState& st) {
  const std::string id = "##" + c.param;
  const ParamValue& v = s.params().value(c.param);
  const Apply rule = apply_mode(c.param);
  const float label_w = 120;
  ImGui::TextUnformatted(c.label.c_str());
  help_marker(c.help + "\n(" + c.param + "; change " + rule_text(rule) + ")");
  ImGui::SameLine(label_w);
  ImGui::SetNextItemWidth(std::max(40.0f, st.panel_now - label_w - 62));
  switch (c.type) {
    case ControlType::Slider: {
      if (const auto* iv = std::get_if<std::int64_t>(&v)) {
        int x = static_cast<int>(*iv);
        ImGui::SliderInt(id.c_str(), &x, static_cast<int>(c.min), static_cast<int>(c.max));
        if (ImGui::IsItemDeactivatedAfterEdit() || (rule == Apply::Live && ImGui::IsItemEdited()))
          try_set(s, st, c.param, static_cast<std::int64_t>(x));
      } else {
        // The edited value lives across frames while dragging (a reset applies on release).
        static std::string editing;
        static double edit_value = 0;
        double d = editing == c.param ? edit_value : c.to_display(std::get<double>(v));
        const int digits =
            c.step > 0 ? std::max(0, static_cast<int>(std::ceil(-std::log10(c.step) - 1e-9))) : 3;
        std::string f = "%." + std::to_string(std::min(digits, 6)) + "f ";
        for (char ch : c.unit) f += ch == '%' ? std::string("%%") : std::string(1, ch);
        if (ImGui::SliderScalar(id.c_str(), ImGuiDataType_Double, &d, &c.min, &c.max, f.c_str())) {
          if (c.step > 0) d = c.min + std::round((d - c.min) / c.step) * c.step;
          d = std::clamp(d, std::min(c.min, c.max), std::max(c.min, c.max));
          editing = c.param;
          edit_value = d;
          if (rule == Apply::Live) try_set(s, st, c.param, c.from_display(d));
        }
        if (ImGui::IsItemDeactivated() && editing == c.param) {
          if (rule != Apply::Live) try_set(s, st, c.param, c.from_display(edit_value));
          editing.clear();
        }
      }
      break;
    }
    case ControlType::Checkbox: {
      bool b = std::get<bool>(v);
      if (ImGui::Checkbox(id.c_str(), &b)) try_set(s, st, c.param, b);
      break;
    }
    case ControlType::Combo: {
      const std::string& cur = std::get<std::string>(v);
      if (ImGui::BeginCombo(id.c_str(), cur.c_str())) {
        for (const auto& ch : c.choices)
          if (ImGui::Selectable(ch.c_str(), ch == cur) && ch != cur) try_set(s, st, c.param, ch);
        ImGui::EndCombo();
      }
      break;
    }
  }
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  st.layout.push_back({c.param, a.x, a.y, b.x, b.y});
  ImGui::SameLine();
  ImGui::TextDisabled("%s", rule_text(rule));
}

void plot(const char* name, const char* unit, const std::vector<float>& v, float width,
          float height) {
  float lo = 0, hi = 0;
  if (!v.empty()) {
    auto [mn, mx] = std::minmax_element(v.begin(), v.end());
    lo = *mn;
    hi = *mx;
  }
  if (hi - lo < 1e-9f) {
    lo -= 1e-3f;
    hi += 1e-3f;
  }
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "%s %.3g %s", name, v.empty() ? 0.0 : v.back(), unit);
  ImGui::PlotLines((std::string("##") + name).c_str(), v.data(), static_cast<int>(v.size()), 0,
                   overlay, lo, hi, ImVec2(width, height));
}

// The window's rectangle (call between Begin and End).
void window_rect(UiState::Rect& r) {
  const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
  r.x0 = p.x;
  r.y0 = p.y;
  r.x1 = p.x + sz.x;
  r.y1 = p.y + sz.y;
}

// The live run's timeline: a bar over the run, filled as far as the worker has computed,
// the shown time as a cursor; a click or drag on the computed part seeks (scrub back, or forward
// to what is computed).
void live_timeline(const Session& s, const LiveRun& live, UiState& st, UiActions& act) {
  const double c = std::max(0.0, live.computed());
  // The bar spans solver.duration (or further once the run goes past it).
  const double span = std::max({c, s.time() + live.ahead(), s.model().duration, 1e-6});
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = std::max(40.0f, ImGui::GetContentRegionAvail().x), h = 14;
  ImGui::InvisibleButton("##live_timeline", ImVec2(w, h));
  if (ImGui::IsItemActive()) {
    const double f = std::clamp((ImGui::GetIO().MousePos.x - p.x) / w, 0.0f, 1.0f);
    act.seek = std::min(c, f * span);
  }
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  st.layout.push_back({"timeline.live", a.x, a.y, b.x, b.y});
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const auto x_of = [&](double t) { return p.x + static_cast<float>(t / span) * w; };
  dl->AddRectFilled(p, ImVec2(p.x + w, p.y + h), IM_COL32(45, 48, 56, 255));
  dl->AddRectFilled(p, ImVec2(x_of(c), p.y + h), IM_COL32(60, 110, 170, 255));
  dl->AddLine(ImVec2(x_of(s.time()), p.y - 2), ImVec2(x_of(s.time()), p.y + h + 2),
              IM_COL32(255, 220, 90, 255), 2.0f);
  const bool edge = s.time() + 0.5 / live.fps() >= c;
  ImGui::TextDisabled("computed to %.2f s (%.1f s ahead) of %.0f s%s", c, c - s.time(), span,
                      edge && st.playing ? ", waiting" : "");
  if (!live.error().empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "worker stopped");
}

}  // namespace

UiActions draw_panel(Session& s, const Panel& panel, UiState& st) {
  UiActions act;
  st.layout.clear();
  const ImGuiIO& io = ImGui::GetIO();
  const float W = io.DisplaySize.x, H = io.DisplaySize.y;
  const bool compact = W < 1000 || H < 600;
  st.panel_now = compact ? std::clamp(0.36f * W, 200.0f, st.panel_width) : st.panel_width;
  const float plots_w = compact ? std::clamp(0.34f * W, 180.0f, st.plots_width) : st.plots_width;
  const ImGuiWindowFlags fixed =
      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings;
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(st.panel_now, H), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.82f);
  const bool open = ImGui::Begin("buoyscope explorer", nullptr, fixed);
  window_rect(st.panel_rect);
  auto rect = [&st](const char* name) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    st.layout.push_back({name, a.x, a.y, b.x, b.y});
  };
  if (open) {
    ImGui::Text("t = %.2f s   dt = %.4f s   %s", s.time(), s.dt(),
                st.playing ? "playing" : "paused");
    if (const LiveRun* live = s.live()) live_timeline(s, *live, st, act);
    if (ImGui::Button(st.playing ? "Pause" : "Play")) act.toggle_play = true;
    ImGui::SameLine();
    if (ImGui::Button("Step")) act.step = true;
    ImGui::SameLine();
    if (ImGui::Button("Reset")) act.reset = true;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    ImGui::SliderFloat("##timescale", &st.time_scale, 0.05f, 4.0f, "time x %.2f",
                       ImGuiSliderFlags_Logarithmic);
    // Captures next to the run buttons: on screen at any window size.
    if (ImGui::Button("Save PNG")) act.save_png = true;
    rect("button.save_png");
    ImGui::SameLine();
    if (ImGui::Button(st.recording ? "Stop MP4" : "Start MP4")) act.toggle_video = true;
    rect("button.video");
    if (s.live()) {
      ImGui::SameLine();
      if (ImGui::Button("Save recording")) act.save_recording = true;
      rect("button.save_recording");
    }
    if (st.recording) {
      ImGui::SameLine();
      ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "REC");
    }
    if (!st.status.empty()) {
      ImGui::PushTextWrapPos(st.panel_now - 10);
      if (st.status_error)
        ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "%s", st.status.c_str());
      else
        ImGui::TextDisabled("%s", st.status.c_str());
      ImGui::PopTextWrapPos();
    }
    const ImGuiTreeNodeFlags sec_flags = compact ? 0 : ImGuiTreeNodeFlags_DefaultOpen;
    for (const auto& sec : panel.sections()) {
      if (!ImGui::CollapsingHeader(sec.c_str(), sec_flags)) continue;
      for (const auto& c : panel.controls())
        if (c.section == sec) control(s, c, st);
    }
    camera_section(st, act, sec_flags);
    ImGui::Separator();
    ImGui::PushTextWrapPos(st.panel_now - 10);
    ImGui::TextDisabled(
        "live: applies at the shown time, drops what was computed after it; resets: the run "
        "starts again at t = 0");
    ImGui::TextDisabled(
        "keys: space play/pause, n or right step, left back, r reset, 1-4 cameras, f follow, h "
        "hide panel, Esc quit");
    ImGui::PopTextWrapPos();
    for (const auto& [k, h] : st.script_keys) ImGui::TextDisabled("  %s: %s", k.c_str(), h.c_str());
  }
  ImGui::End();

  // Right-hand window: live plots and summary numbers (collapsed at first in a compact window).
  ImGui::SetNextWindowPos(ImVec2(W - plots_w, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(plots_w, std::min(st.plots_height, H)), ImGuiCond_Always);
  ImGui::SetNextWindowCollapsed(compact, ImGuiCond_Once);
  ImGui::SetNextWindowBgAlpha(0.82f);
  const bool plots_open = ImGui::Begin("plots and summary", nullptr, fixed);
  window_rect(st.plots_rect);
  if (!plots_open) {
    ImGui::End();
    return act;
  }
  {
    const auto& v = s.samples();
    const double t0 = s.time() - st.history_s;
    std::vector<float> pitch, heave, rate, power;
    auto it =
        std::lower_bound(v.begin(), v.end(), t0, [](const Sample& a, double t) { return a.t < t; });
    for (; it != v.end(); ++it) {
      pitch.push_back(static_cast<float>(it->euler.y() * 180.0 / kPi));
      heave.push_back(static_cast<float>(it->position.z() * 100.0));
      rate.push_back(static_cast<float>(it->eta7_dot));
      power.push_back(static_cast<float>(it->pto_power));
    }
    ImGui::Text("live plots, last %.0f s", st.history_s);
    plot("pitch", "deg", pitch, plots_w - 18, 42);
    plot("heave", "cm", heave, plots_w - 18, 42);
    plot("pendulum rate", "rad/s", rate, plots_w - 18, 42);
    plot("PTO power", "W", power, plots_w - 18, 42);
  }

  {
    ImGui::Separator();
    const LiveSummary l = s.live_summary(5);
    if (l.periods > 0) {
      ImGui::Text("last %d wave periods (%.1f - %.1f s)", l.periods, l.t0, l.t1);
      ImGui::Text("mean power          %9.4f W", l.mean_power);
      ImGui::Text("drift speed         %9.2f mm/s", 1000 * l.drift_speed);
      ImGui::Text("capture-width ratio %9.4f", l.capture_width_ratio);
      ImGui::Text("pitch / heave ampl. %6.2f deg / %.2f cm", l.pitch_amplitude * 180 / kPi,
                  100 * l.heave_amplitude);
    } else {
      ImGui::TextDisabled("waiting for a full wave period after the ramp");
    }
    ImGui::Text("energy absorbed     %9.3f J", s.sample_now().energy_absorbed);
  }

  ImGui::End();
  return act;
}

}  // namespace bs::ui
