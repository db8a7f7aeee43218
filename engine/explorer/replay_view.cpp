// ImGui layout of the recorded-run panel; see replay_view.hpp.
#include "explorer/replay_view.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bs::ui {

namespace {

ImU32 colour_u32(const std::array<float, 3>& c, float alpha = 1) {
  return ImGui::GetColorU32(ImVec4(c[0], c[1], c[2], alpha));
}

void push_rect(UiState& st, const char* name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  st.layout.push_back({name, a.x, a.y, b.x, b.y});
}

void window_rect(UiState::Rect& r) {
  const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
  r = {r.param, p.x, p.y, p.x + sz.x, p.y + sz.y};
}

using Series = std::vector<float> RunTrace::*;

// One plot of every run's series over the whole span [0, t_end], the time cursor at tl.time();
// pressing or dragging in it seeks.
void trace_plot(Timeline& tl, const std::vector<const RunTrace*>& runs, Series series,
                const char* name, const char* unit, float width, float height, UiState& st) {
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(name, ImVec2(width, height));
  std::string id = std::string("plot.") + name;
  std::replace(id.begin(), id.end(), ' ', '_');
  push_rect(st, id.c_str());
  const double t_end = std::max(tl.end(), 1e-9);
  if (ImGui::IsItemActive()) {
    const double f = (ImGui::GetIO().MousePos.x - p0.x) / width;
    tl.seek(std::clamp(f, 0.0, 1.0) * t_end);
  }
  float lo = 1e30f, hi = -1e30f;
  for (const RunTrace* r : runs)
    for (float v : r->*series) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (lo > hi) lo = hi = 0;
  if (hi - lo < 1e-6f) {
    lo -= 1e-3f;
    hi += 1e-3f;
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p1(p0.x + width, p0.y + height);
  dl->AddRectFilled(p0, p1, ImGui::GetColorU32(ImGuiCol_FrameBg));
  auto X = [&](double t) { return p0.x + static_cast<float>(t / t_end) * width; };
  auto Y = [&](float v) { return p1.y - 2 - (v - lo) / (hi - lo) * (height - 4); };
  for (const RunTrace* r : runs) {
    const std::vector<float>& v = r->*series;
    const size_t n = std::min(v.size(), r->t.size());
    const size_t stride = std::max<size_t>(1, n / static_cast<size_t>(2 * width));
    std::vector<ImVec2> pts;
    for (size_t i = 0; i < n; i += stride) pts.emplace_back(X(r->t[i]), Y(v[i]));
    if (n > 0 && (n - 1) % stride) pts.emplace_back(X(r->t[n - 1]), Y(v[n - 1]));
    if (pts.size() > 1)
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), colour_u32(r->colour), 0, 1.5f);
  }
  const float xc = X(tl.time());
  dl->AddLine(ImVec2(xc, p0.y), ImVec2(xc, p1.y), IM_COL32(255, 255, 255, 200), 1.0f);
  char text[96];
  std::snprintf(text, sizeof text, "%s (%s)", name, unit);
  dl->AddText(ImVec2(p0.x + 4, p0.y + 2), ImGui::GetColorU32(ImGuiCol_Text), text);
  float y = p0.y + 2;
  for (const RunTrace* r : runs) {
    const std::vector<float>& v = r->*series;
    if (v.empty()) continue;
    const long k = std::clamp(tl.frame(), 0L, static_cast<long>(v.size()) - 1);
    std::snprintf(text, sizeof text, "%.3g", v[static_cast<size_t>(k)]);
    const float w = ImGui::CalcTextSize(text).x;
    dl->AddText(ImVec2(p1.x - w - 4, y), colour_u32(r->colour), text);
    y += ImGui::GetTextLineHeight();
  }
}

// Play/pause, step, ends, speed and the scrub slider.
void timeline_controls(Timeline& tl, UiState& st) {
  ImGui::Text("t = %.3f s of %.3f s   frame %ld / %ld   %s", tl.frame_time(), tl.end(), tl.frame(),
              tl.frames() - 1, tl.playing() ? "playing" : "paused");
  if (ImGui::Button("|<")) tl.seek(0);
  ImGui::SameLine();
  if (ImGui::Button("<")) tl.step(-1);
  push_rect(st, "button.step_back");
  ImGui::SameLine();
  if (ImGui::Button(tl.playing() ? "Pause" : "Play ")) tl.toggle();
  push_rect(st, "button.play");
  ImGui::SameLine();
  if (ImGui::Button(">")) tl.step(1);
  push_rect(st, "button.step");
  ImGui::SameLine();
  if (ImGui::Button(">|")) tl.seek(tl.end());
  ImGui::SameLine();
  float speed = static_cast<float>(tl.speed());
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderFloat("##speed", &speed, static_cast<float>(Timeline::kMinSpeed),
                         static_cast<float>(Timeline::kMaxSpeed), "speed x %.2f",
                         ImGuiSliderFlags_Logarithmic))
    tl.set_speed(speed);
  push_rect(st, "speed");
  double t = tl.time();
  const double zero = 0, end = tl.end();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderScalar("##timeline", ImGuiDataType_Double, &t, &zero, &end, "%.2f s"))
    tl.seek(t);
  push_rect(st, "timeline");
}

// In / out marks and Save MP4 (videos made by `buoyscope render`, identical to it).
void range_controls(Timeline& tl, RangeExport& r, UiActions& act, UiState& st) {
  const double out = r.t_out < 0 ? tl.end() : r.t_out;
  if (ImGui::Button("Set in")) r.t_in = tl.frame_time();
  ImGui::SameLine();
  if (ImGui::Button("Set out")) r.t_out = tl.frame_time();
  ImGui::SameLine();
  if (r.running) {
    ImGui::ProgressBar(static_cast<float>(r.progress), ImVec2(-1, 0));
  } else {
    if (ImGui::Button("Save MP4")) act.toggle_video = true;
    push_rect(st, "button.video");
  }
  ImGui::TextDisabled("MP4 of %.2f - %.2f s (buoyscope render)", std::min(r.t_in, out),
                      std::max(r.t_in, out));
}

void legend(const std::vector<const RunTrace*>& runs, float wrap) {
  for (const RunTrace* r : runs) {
    ImGui::ColorButton(("##c" + r->name).c_str(),
                       ImVec4(r->colour[0], r->colour[1], r->colour[2], 1),
                       ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(r->colour[0], r->colour[1], r->colour[2], 1), "%s%s", r->name.c_str(),
                       r->partial ? " (partial: stopped early)" : "");
    ImGui::PushTextWrapPos(wrap);
    for (const auto& l : r->legend) ImGui::TextDisabled("   %s", l.c_str());
    ImGui::PopTextWrapPos();
  }
  if (runs.size() > 1 && runs[0]->legend.empty())
    ImGui::TextDisabled("the runs have the same parameters");
}

}  // namespace

UiActions draw_replay_panel(Timeline& tl, const std::vector<const RunTrace*>& runs, UiState& st,
                            const std::vector<float>& split, RangeExport& range) {
  UiActions act;
  st.layout.clear();
  const ImGuiIO& io = ImGui::GetIO();
  const float W = io.DisplaySize.x, H = io.DisplaySize.y;
  const bool compact = W < 1000 || H < 600;
  st.panel_now = compact ? std::clamp(0.36f * W, 200.0f, st.panel_width) : st.panel_width;
  const float plots_w = compact ? std::clamp(0.34f * W, 180.0f, st.plots_width) : st.plots_width;
  const ImGuiWindowFlags fixed =
      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings;
  if (split.size() == runs.size() && runs.size() > 1) {
    ImDrawList* bg = ImGui::GetBackgroundDrawList();
    const float line = ImGui::GetTextLineHeight();
    for (size_t i = 0; i < runs.size(); ++i) {  // overlay: the labels stacked in one corner
      const float rows = st.overlay ? static_cast<float>(runs.size() - i) : 1.0f;
      bg->AddText(ImVec2(split[i] + 8, H - 8 - rows * line), colour_u32(runs[i]->colour),
                  runs[i]->name.c_str());
    }
  }
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(st.panel_now, H), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.82f);
  if (ImGui::Begin("buoyscope explorer: recorded runs", nullptr, fixed)) {
    timeline_controls(tl, st);
    if (ImGui::Button("Save PNG")) act.save_png = true;
    push_rect(st, "button.save_png");
    ImGui::SameLine();
    ImGui::TextDisabled("|");
    ImGui::SameLine();
    range_controls(tl, range, act, st);
    if (!st.status.empty()) {
      ImGui::PushTextWrapPos(st.panel_now - 10);
      if (st.status_error)
        ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "%s", st.status.c_str());
      else
        ImGui::TextDisabled("%s", st.status.c_str());
      ImGui::PopTextWrapPos();
    }
    const ImGuiTreeNodeFlags sec = compact ? 0 : ImGuiTreeNodeFlags_DefaultOpen;
    const char* runs_title = runs.size() < 2 ? "Run"
                             : st.overlay    ? "Runs (overlaid)"
                                             : "Runs (left to right)";
    if (ImGui::CollapsingHeader(runs_title, sec)) {
      if (runs.size() > 1) {  // side by side, or one scene with each body in its run's colour
        if (ImGui::RadioButton("side by side", !st.overlay)) st.overlay = false;
        push_rect(st, "layout.side_by_side");
        ImGui::SameLine();
        if (ImGui::RadioButton("overlay", st.overlay)) st.overlay = true;
        push_rect(st, "layout.overlay");
      }
      legend(runs, st.panel_now - 10);
    }
    camera_section(st, act, sec);
    ImGui::Separator();
    ImGui::PushTextWrapPos(st.panel_now - 10);
    ImGui::TextDisabled(
        "keys: space play/pause, left/right step a frame, r to the start, i / o set in / out, m "
        "Save MP4, 1-4 cameras, f follow, h hide panel, Esc quit. Recorded runs: nothing is "
        "simulated; each frame is the "
        "recording's, as `buoyscope render RUN_DIR` draws it.");
    ImGui::PopTextWrapPos();
  }
  window_rect(st.panel_rect);
  ImGui::End();

  ImGui::SetNextWindowPos(ImVec2(W - plots_w, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(plots_w, std::min(st.plots_height, H)), ImGuiCond_Always);
  ImGui::SetNextWindowCollapsed(compact, ImGuiCond_Once);
  ImGui::SetNextWindowBgAlpha(0.82f);
  if (ImGui::Begin("plots (whole run)", nullptr, fixed)) {
    const float w = plots_w - 18, h = 70;
    trace_plot(tl, runs, &RunTrace::pitch_deg, "pitch", "deg", w, h, st);
    trace_plot(tl, runs, &RunTrace::heave_cm, "heave", "cm", w, h, st);
    trace_plot(tl, runs, &RunTrace::rate, "pendulum rate", "rad/s", w, h, st);
    trace_plot(tl, runs, &RunTrace::power, "PTO power", "W", w, h, st);
    ImGui::TextDisabled("click or drag in a plot to seek");
  }
  window_rect(st.plots_rect);
  ImGui::End();
  return act;
}

}  // namespace bs::ui
