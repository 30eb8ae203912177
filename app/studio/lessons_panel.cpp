// The Lessons layout: the lesson panel (pick a lesson, its caption, its sliders, its
// checks), the 3D view coloured by the lesson's quantity and a live plot of that quantity
// with the closed form drawn over it. The lesson runs in its own thread (lesson_thread.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/lesson_ui.hpp"
#include "app/studio/plot.hpp"
#include "app/studio/studio_app.hpp"

namespace triax::studio {

namespace {

struct Slider {
  const char* key;
  float lo, hi;
  const char* format;
};

// The sliders a teacher gets, per lesson (narrower than the parameters' valid ranges).
std::vector<Slider> sliders_for(const std::string& name) {
  if (name == "one-contact")
    return {
        {"beta", 0.01f, 1.0f, "%.3f"}, {"eta", 0.05f, 2.0f, "%.2f"}, {"fn_n", 10, 5000, "%.0f N"}};
  if (name == "rolling-ball")
    return {
        {"beta", 0, 0.5f, "%.3f"}, {"eta", 0, 0.3f, "%.3f"}, {"v0_m_per_s", 0.2f, 3, "%.2f m/s"}};
  if (name == "incline")
    return {{"tilt_deg", 0, 45, "%.1f deg"},
            {"eta", 0.05f, 1.0f, "%.2f"},
            {"beta", 0.01f, 0.5f, "%.3f"}};
  if (name == "sandpile")
    return {{"eta", 0, 1.5f, "%.2f"}, {"beta", 0, 0.5f, "%.3f"}, {"mu_deg", 5, 45, "%.0f deg"}};
  if (name == "triaxial-rolling")
    return {{"beta", 0.01f, 0.5f, "%.3f"},
            {"eta", 0.1f, 2.0f, "%.2f"},
            {"sigma3_kpa", 50, 300, "%.0f kPa"}};
  return {};
}

// Simulated seconds shown per wall second (0: as fast as the engine goes).
double pace_for(const std::string& name) {
  if (name == "one-contact") return 0.012;  // the loop takes ~5 s to draw
  if (name == "rolling-ball") return 1.0;   // real time
  if (name == "incline") return 0.5;        // slow motion: the three balls take 1.3 s
  return 0;
}

ColorMode color_for(const std::string& mode) {
  if (mode == "rolling") return ColorMode::RollingMobilisation;
  if (mode == "rotation") return ColorMode::Rotation;
  if (mode == "displacement") return ColorMode::Displacement;
  return ColorMode::Radius;
}

void load_selected(StudioApp& app) {
  LessonUi& u = app.lesson_ui;
  const LessonInfo& info = u.catalog[u.selected];
  try {
    u.preset = load_lesson_preset(
        find_lessons_dir(app.assets_dir.empty() ? "" : app.assets_dir + "/lessons"), info.name);
    u.edit = lesson_parameters(info, u.preset, {});
    // In the studio the teacher tilts the board: the threshold phase follows the slider.
    if (u.edit.find("auto_sweep")) u.edit.set("auto_sweep", 0);
    u.message.clear();
  } catch (const std::exception& e) {
    u.preset = {};
    u.edit = info.defaults;
    u.message = e.what();
  }
  app.view3d.color = color_for(info.color_mode);
}

void start_selected(StudioApp& app) {
  LessonUi& u = app.lesson_ui;
  const LessonInfo& info = u.catalog[u.selected];
  app.lessons.start(info, u.edit, pace_for(info.name));
  app.view3d.set_reference(nullptr);
  app.view3d.reset_lesson_view();
}

void draw_panel(StudioApp& app, ImVec2 pos, ImVec2 size) {
  LessonUi& u = app.lesson_ui;
  place_window(pos, size);
  if (!ImGui::Begin("Lessons", nullptr, kTiledWindow)) {
    ImGui::End();
    return;
  }
  const LessonInfo& info = u.catalog[u.selected];
  ImGui::SetNextItemWidth(-1);
  if (ImGui::BeginCombo("##lesson", info.name.c_str())) {
    for (int k = 0; k < static_cast<int>(u.catalog.size()); ++k)
      if (ImGui::Selectable(u.catalog[k].name.c_str(), k == u.selected) && k != u.selected) {
        u.selected = k;
        load_selected(app);
        start_selected(app);
      }
    ImGui::EndCombo();
  }
  ImGui::TextWrapped("%s", (u.preset.title.empty() ? info.title : u.preset.title).c_str());
  ImGui::Separator();
  ImGui::BeginChild("caption", ImVec2(0, std::min(170.0f, size.y * 0.28f)), false);
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.85f, 0.88f, 0.80f, 1));
  ImGui::TextWrapped("%s", (u.preset.caption.empty() ? info.summary : u.preset.caption).c_str());
  ImGui::PopStyleColor();
  ImGui::EndChild();
  ImGui::Separator();

  // Sliders: a live one (the tilt) applies at once; the others restart the lesson.
  for (const Slider& s : sliders_for(info.name)) {
    const LessonParameter* p = u.edit.find(s.key);
    if (!p) continue;
    float v = static_cast<float>(p->value);
    ImGui::SetNextItemWidth(size.x * 0.55f);
    const bool changed = ImGui::SliderFloat(s.key, &v, s.lo, s.hi, s.format);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s%s", p->help.c_str(), p->live ? " (live)" : " (restarts the lesson)");
    if (changed) {
      try {
        u.edit.set(s.key, std::clamp<double>(v, p->min, p->max));
      } catch (const std::exception& e) {
        u.message = e.what();
      }
      if (p->live) app.lessons.set_live(s.key, v);
    }
    if (!p->live && ImGui::IsItemDeactivatedAfterEdit()) start_selected(app);
  }
  const auto& view = u.view;
  const LessonState st = view ? view->state : LessonState::Idle;
  if (ImGui::Button(st == LessonState::Idle ? "Start" : "Restart")) start_selected(app);
  ImGui::SameLine();
  if (st == LessonState::Running && ImGui::Button("Pause")) app.lessons.pause();
  if (st == LessonState::Paused && ImGui::Button("Resume")) app.lessons.resume();
  ImGui::SameLine();
  if (ImGui::Button("Defaults")) {
    load_selected(app);
    start_selected(app);
  }
  ImGui::SameLine();
  if (ImGui::Button("Back to the triaxial test")) {
    close_lessons(app);
    ImGui::End();
    return;
  }
  if (view) {
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "%s %.0f %%", lesson_state_name(view->state),
                  100 * view->fraction);
    ImGui::ProgressBar(static_cast<float>(view->fraction), ImVec2(-1, 0), overlay);
    for (const std::string& line : view->status) ImGui::TextWrapped("%s", line.c_str());
    if (!view->error.empty()) ImGui::TextColored({1, 0.45f, 0.4f, 1}, "%s", view->error.c_str());
  }
  if (!u.message.empty()) ImGui::TextColored({1, 0.45f, 0.4f, 1}, "%s", u.message.c_str());

  // The checks against the closed form, once the lesson is done.
  if (view && !view->checks.empty()) {
    ImGui::Separator();
    ImGui::TextUnformatted("Checks against the closed form");
    if (ImGui::BeginTable("checks", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
      ImGui::TableSetupColumn("check", ImGuiTableColumnFlags_WidthStretch, 3.0f);
      ImGui::TableSetupColumn("measured / expected", ImGuiTableColumnFlags_WidthStretch, 2.0f);
      ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, 34);
      for (const LessonCheck& c : view->checks) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextWrapped("%s", c.name.c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%.6g / %s%.6g %s", c.measured,
                    c.relation == LessonCheck::Relation::AtLeast ? ">= " : "", c.expected,
                    c.unit.c_str());
        ImGui::TableNextColumn();
        if (c.pass())
          ImGui::TextColored({0.4f, 0.9f, 0.5f, 1}, "ok");
        else
          ImGui::TextColored({1, 0.4f, 0.4f, 1}, "FAIL");
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

void draw_plot_window(StudioApp& app, ImVec2 pos, ImVec2 size) {
  place_window(pos, size);
  if (!ImGui::Begin("Lesson plot", nullptr, kTiledWindow)) {
    ImGui::End();
    return;
  }
  const auto& view = app.lesson_ui.view;
  if (view && view->plot) {
    std::vector<const LessonPlot*> plots{view->plot.get()};
    for (const LessonPlot& p : view->extra_plots) plots.push_back(&p);
    const float gap = ImGui::GetStyle().ItemSpacing.y;
    const float each = (ImGui::GetContentRegionAvail().y - gap * (plots.size() - 1)) / plots.size();
    for (size_t k = 0; k < plots.size(); ++k) {
      const LessonPlot& lp = *plots[k];
      PlotOptions o;
      o.title = lp.title;
      o.x_label = lp.x_label;
      o.y_label = lp.y_label;
      std::vector<PlotSeries> series;
      int measured = 0;
      for (const LessonLine& l : lp.lines) {
        PlotSeries s;
        s.label = l.label;
        s.xs = l.x;
        s.ys = l.y;
        if (l.analytic) {
          s.style = SeriesStyle::DashedLine;
          s.color = IM_COL32(255, 225, 120, 235);
          s.thickness = 1.6f;
          s.hoverable = false;
        } else {
          s.style = SeriesStyle::Line;
          s.color = palette_color(measured++);
          s.thickness = 2.2f;
        }
        series.push_back(s);
      }
      // The closed form over the engine's lines: drawn last.
      std::stable_partition(series.begin(), series.end(),
                            [](const PlotSeries& s) { return s.style != SeriesStyle::DashedLine; });
      const std::string id = "lesson-plot-" + std::to_string(k);
      draw_plot(id.c_str(), o, series, ImVec2(0, each));
    }
  } else {
    ImGui::TextDisabled("the plot appears when the lesson runs");
  }
  ImGui::End();
}

}  // namespace

bool open_lesson(StudioApp& app, const std::string& name, bool start,
                 const std::vector<std::string>& sets) {
  LessonUi& u = app.lesson_ui;
  if (u.catalog.empty()) u.catalog = lesson_catalog();
  int found = -1;
  for (int k = 0; k < static_cast<int>(u.catalog.size()); ++k)
    if (u.catalog[k].name == name) found = k;
  if (found < 0) {
    std::string names;
    for (const LessonInfo& l : u.catalog) names += " " + l.name;
    app.say("unknown lesson '" + name + "'; the lessons are:" + names, true);
    return false;
  }
  if (!u.active) {
    u.saved_color = static_cast<int>(app.view3d.color);
    u.saved_hud = app.view3d.show_hud;
    u.saved_zoom = app.view3d.zoom;
  }
  u.active = true;
  u.selected = found;
  load_selected(app);
  app.view3d.show_hud = false;  // the standard HUD is the triaxial test's
  app.view3d.zoom = 1.0f;       // the lesson's scene frames its moving bodies
  for (const std::string& kv : sets) {
    const size_t eq = kv.find('=');
    try {
      if (eq == std::string::npos) throw LessonError("--lesson-set " + kv + ": expected key=value");
      u.edit.set(kv.substr(0, eq), std::stod(kv.substr(eq + 1)));
    } catch (const std::exception& e) {
      app.say(e.what(), true);
      return false;
    }
  }
  if (start) start_selected(app);
  return true;
}

void close_lessons(StudioApp& app) {
  LessonUi& u = app.lesson_ui;
  app.lessons.stop();
  u.active = false;
  u.view.reset();
  app.view3d.color = static_cast<ColorMode>(u.saved_color);
  app.view3d.show_hud = u.saved_hud;
  app.view3d.zoom = u.saved_zoom;
  app.view3d.set_reference(nullptr);
}

void draw_lessons_layout(StudioApp& app, ImVec2 d) {
  LessonUi& u = app.lesson_ui;
  u.view = app.lessons.view();
  // Displacement and rotation colours are relative to the lesson's first state.
  const Snapshot* ref = app.view3d.reference();
  if (u.view && u.view->snapshot &&
      (u.view->run_id != u.reference_run ||
       (ref && ref->positions.size() != u.view->snapshot->positions.size()))) {
    app.view3d.set_reference(u.view->snapshot);
    u.reference_run = u.view->run_id;
  }
  const float status_h = ImGui::GetFrameHeight() + 6;
  const float h = d.y - status_h;
  const float left_w = std::clamp(d.x * 0.28f, 320.0f, 430.0f);
  const float rest = d.x - left_w;
  const float mid_w = std::floor(rest * 0.5f);
  draw_panel(app, {0, 0}, {left_w, h});
  if (!u.active) return;  // left for the triaxial layout this frame
  place_window({left_w, 0}, {mid_w, h});
  if (ImGui::Begin("Lesson 3D view", nullptr, kTiledWindow)) {
    app.view3d.draw_lesson_controls();
    // The board, gravity, the forces and moments with their values, the bodies' labels and
    // paths, as the lesson movies show them (render/lesson_scene_renderer.hpp).
    app.view3d_rect = app.view3d.draw_lesson(u.view ? u.view->snapshot.get() : nullptr,
                                             u.view ? u.view->scene.get() : nullptr,
                                             ImGui::GetContentRegionAvail());
  }
  ImGui::End();
  draw_plot_window(app, {left_w + mid_w, 0}, {rest - mid_w, h});
  place_window({0, h}, {d.x, status_h});
  if (ImGui::Begin("lesson-status", nullptr, kTiledWindow | ImGuiWindowFlags_NoTitleBar)) {
    if (u.view)
      ImGui::Text(
          "lesson %s: %s   t = %.3f s simulated, %.1f s run, %lld steps (%.0f steps/s)   "
          "GUI %.1f fps, %.1f ms/frame",
          u.view->name.c_str(), lesson_state_name(u.view->state), u.view->simulated_seconds,
          u.view->wall_seconds, static_cast<long long>(u.view->steps), u.view->steps_per_second,
          app.stats.fps, app.stats.frame_ms);
  }
  ImGui::End();
}

void draw_lessons_tab(StudioApp& app) {
  LessonUi& u = app.lesson_ui;
  if (u.catalog.empty()) u.catalog = lesson_catalog();
  ImGui::TextWrapped(
      "Five small scenes of rolling resistance, each checked against its closed form.");
  for (const LessonInfo& l : u.catalog) {
    ImGui::PushID(l.name.c_str());
    if (ImGui::Button("Open")) open_lesson(app, l.name, true);
    ImGui::SameLine();
    ImGui::TextWrapped("%s", l.title.c_str());
    ImGui::PopID();
  }
}

}  // namespace triax::studio
