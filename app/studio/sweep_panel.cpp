// The Sweep panel (a tab of the bottom-right window): one key and its values, or a table
// file, run through the evaluation farm in the background (SweepSession); each row's curve
// arrives as an overlay on the plots (a kept run named "sweep N row K"), a table of the
// rows with their macro results, replay / keep per row, and E, nu, phi, psi, q_peak against
// the swept key. All ImGui calls here are on the GUI thread; the farm runs on its own.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "app/formats/config_file.hpp"
#include "app/studio/plot.hpp"
#include "app/studio/studio_app.hpp"
#include "app/studio/sweep_session.hpp"

namespace triax::studio {

struct SweepPanelState {
  int key_index = -1;  // into keys
  std::vector<std::string> keys = config_keys();
  std::string values = "0, 0.06, 0.12";
  std::string table_path;
  int jobs = 2;
  int plotted = 0;  // 0 all (relative to the first row), then E, nu, phi, psi, q_peak
  int serial = 0;   // sweeps started (overlay names)
  std::unique_ptr<SweepSession> session;
  std::vector<SweepRowView> rows;
  std::vector<std::string> overlays;  // kept-run names of this sweep's rows (by row)
  std::vector<bool> kept;             // kept by the user: survive the next sweep
  bool finished_seen = false;
};

namespace {

using studies::JobStatus;

SweepPanelState& state(StudioApp& app) {
  if (!app.sweep) {
    app.sweep = std::make_shared<SweepPanelState>();
    const auto& k = app.sweep->keys;
    const auto it = std::find(k.begin(), k.end(), "material.beta");
    app.sweep->key_index = it == k.end() ? 0 : static_cast<int>(it - k.begin());
  }
  return *app.sweep;
}

KeptRun* find_kept(StudioApp& app, const std::string& name) {
  for (auto& k : app.kept)
    if (k.name == name) return &k;
  return nullptr;
}

std::string new_out_dir(const StudioApp& app, int serial) {
  char stamp[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
  return (std::filesystem::path(app.results_dir) /
          ("sweep-" + std::string(stamp) + "-" + std::to_string(serial)))
      .string();
}

bool start(StudioApp& app, const studies::SweepTable& table, int jobs) {
  SweepPanelState& s = state(app);
  std::vector<studies::SweepRow> rows;
  try {
    rows = studies::build_sweep_rows(app.edit, table);
  } catch (const std::exception& e) {
    app.say(e.what(), true);
    return false;
  }
  // The previous sweep's overlays go, but the rows the user kept.
  for (size_t r = 0; r < s.overlays.size(); ++r)
    if (!s.kept[r])
      std::erase_if(app.kept, [&](const KeptRun& k) { return k.name == s.overlays[r]; });
  s.session.reset();  // stops a sweep still running
  ++s.serial;
  s.rows.clear();
  s.overlays.clear();
  s.kept.clear();
  s.finished_seen = false;
  const std::string dir = new_out_dir(app, s.serial);
  try {
    s.session = std::make_unique<SweepSession>(table, std::move(rows), dir, jobs);
  } catch (const std::exception& e) {
    app.say(std::string("cannot start the sweep: ") + e.what(), true);
    return false;
  }
  app.say("sweep of " + std::to_string(table.values.size()) + " rows started, " +
          std::to_string(jobs) + " at once, in " + dir);
  return true;
}

double quantity(const SweepRowView& r, int q) {
  const MacroParameters& m = r.summary.macro;
  switch (q) {
    case 1:
      return m.young_modulus / 1e6;
    case 2:
      return m.poisson_ratio;
    case 3:
      return m.peak_friction_deg;
    case 4:
      return m.dilatancy_deg;
    case 5:
      return m.peak_deviator / 1e3;
  }
  return NAN;
}

constexpr const char* kQuantities[] = {"all, relative to the first row",
                                       "E (MPa)",
                                       "nu",
                                       "phi peak (deg)",
                                       "psi (deg)",
                                       "q peak (kPa)"};
constexpr const char* kShort[] = {"", "E", "nu", "phi", "psi", "q_peak"};

void draw_macro_plot(SweepPanelState& s, const std::string& x_label, ImVec2 size) {
  ImGui::SetNextItemWidth(std::min(260.0f, size.x));
  ImGui::Combo("##quantity", &s.plotted, kQuantities, IM_ARRAYSIZE(kQuantities));
  std::vector<std::vector<double>> xs(6), ys(6);
  for (int q = 1; q <= 5; ++q) {
    double ref = NAN;
    for (const SweepRowView& r : s.rows) {
      if (r.status != JobStatus::Done) continue;
      const double v = quantity(r, q);
      if (!std::isfinite(v)) continue;
      if (!std::isfinite(ref)) ref = v;
      xs[q].push_back(r.x);
      ys[q].push_back(s.plotted == 0 ? (ref != 0 ? v / ref : NAN) : v);
    }
    // by x, so that the line joins neighbours
    std::vector<size_t> o(xs[q].size());
    for (size_t k = 0; k < o.size(); ++k) o[k] = k;
    std::sort(o.begin(), o.end(), [&](size_t a, size_t b) { return xs[q][a] < xs[q][b]; });
    std::vector<double> x2, y2;
    for (size_t k : o) x2.push_back(xs[q][k]), y2.push_back(ys[q][k]);
    xs[q] = std::move(x2);
    ys[q] = std::move(y2);
  }
  std::vector<PlotSeries> series;
  for (int q = 1; q <= 5; ++q) {
    if (s.plotted != 0 && s.plotted != q) continue;
    PlotSeries p;
    p.label = kShort[q];
    p.xs = xs[q];
    p.ys = ys[q];
    p.color = palette_color(q + 5);
    p.style = SeriesStyle::LineMarkers;
    series.push_back(p);
  }
  PlotOptions o;
  o.x_label = x_label;
  o.y_label = s.plotted == 0 ? "value / first row's" : kQuantities[s.plotted];
  o.x_include_zero = false;
  o.y_include_zero = false;
  o.legend = s.plotted == 0;
  draw_plot("sweep-macro", o, series, ImVec2(size.x, ImGui::GetContentRegionAvail().y));
}

void cell(const char* fmt, double v) {
  ImGui::TableNextColumn();
  if (std::isfinite(v))
    ImGui::Text(fmt, v);
  else
    ImGui::TextDisabled("-");
}

}  // namespace

bool start_sweep(StudioApp& app, const std::string& spec, int jobs) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos) {
    app.say("--sweep " + spec + ": expected KEY=v1,v2,v3", true);
    return false;
  }
  try {
    const auto table = one_key_table(spec.substr(0, eq), spec.substr(eq + 1));
    app.select_sweep_tab = true;
    return start(app, table, jobs);
  } catch (const std::exception& e) {
    app.say(e.what(), true);
    return false;
  }
}

bool sweep_running(const StudioApp& app) {
  return app.sweep && app.sweep->session && !app.sweep->finished_seen;
}
bool sweep_finished(const StudioApp& app) {
  return app.sweep && app.sweep->session && app.sweep->finished_seen;
}

std::string sweep_summary(const StudioApp& app) {
  if (!app.sweep || !app.sweep->session) return "sweep none";
  const SweepPanelState& s = *app.sweep;
  int done = 0, failed = 0, points = 0, overlays = 0;
  for (const auto& r : s.rows) {
    done += r.status == JobStatus::Done;
    failed += r.status == JobStatus::Failed;
    points += static_cast<int>(r.curve.size());
  }
  for (const auto& name : s.overlays)
    for (const auto& k : app.kept) overlays += k.name == name && !k.curve.empty();
  return "sweep rows=" + std::to_string(s.rows.size()) + " done=" + std::to_string(done) +
         " failed=" + std::to_string(failed) + " curve_points=" + std::to_string(points) +
         " overlays=" + std::to_string(overlays) + " finished=" + (s.finished_seen ? "1" : "0") +
         " dir=" + s.session->out_dir();
}

void poll_sweep(StudioApp& app) {
  if (!app.sweep || !app.sweep->session) return;
  SweepPanelState& s = *app.sweep;
  const bool finished = s.session->finished();  // read first: the poll then sees the end
  if (s.session->poll(s.rows)) {
    s.overlays.resize(s.rows.size());
    s.kept.resize(s.rows.size(), false);
    for (size_t r = 0; r < s.rows.size(); ++r) {
      const SweepRowView& v = s.rows[r];
      if (v.curve.empty()) continue;
      if (s.overlays[r].empty()) {
        KeptRun k;
        k.name = "sweep " + std::to_string(s.serial) + " row " + std::to_string(v.index) + ": " +
                 v.label;
        k.config = v.config;
        k.color = 1 + static_cast<int>(r);
        s.overlays[r] = k.name;
        app.kept.push_back(std::move(k));
      }
      KeptRun* k = find_kept(app, s.overlays[r]);
      if (!k || k->curve.size() == v.curve.size()) continue;  // removed by the user, or as is
      k->curve = v.curve;
      k->macro = extract_macro(k->curve, modulus_window(v.config.test));
    }
  }
  if (finished && !s.finished_seen) {
    s.finished_seen = true;
    const std::string m = s.session->message();
    app.say(m, m.rfind("sweep failed", 0) == 0);
  }
}

void draw_sweep_panel(StudioApp& app) {
  SweepPanelState& s = state(app);
  const bool busy = s.session && !s.finished_seen;
  // -- what to sweep
  ImGui::SetNextItemWidth(190);
  const char* key = s.keys[static_cast<size_t>(s.key_index)].c_str();
  if (ImGui::BeginCombo("##key", key)) {
    for (size_t k = 0; k < s.keys.size(); ++k)
      if (ImGui::Selectable(s.keys[k].c_str(), static_cast<int>(k) == s.key_index))
        s.key_index = static_cast<int>(k);
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(std::max(80.0f, ImGui::GetContentRegionAvail().x - 250));
  ImGui::InputTextWithHint("##values", "values: 0, 0.06, 0.12", &s.values);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70);
  ImGui::InputInt("jobs", &s.jobs);
  s.jobs = std::clamp(s.jobs, 1, 64);
  ImGui::SameLine();
  if (busy) {
    if (ImGui::Button("Stop sweep")) s.session->stop();
  } else if (ImGui::Button("Sweep")) {
    try {
      app.select_sweep_tab = false;
      start(app, one_key_table(s.keys[static_cast<size_t>(s.key_index)], s.values), s.jobs);
    } catch (const std::exception& e) {
      app.say(e.what(), true);
    }
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Runs the edited parameters once per value, %d at once, in the background",
                      s.jobs);
  ImGui::SetNextItemWidth(std::max(80.0f, ImGui::GetContentRegionAvail().x - 130));
  ImGui::InputTextWithHint("##table", "or a table: study.csv / grid.toml", &s.table_path);
  ImGui::SameLine();
  ImGui::BeginDisabled(busy || s.table_path.empty());
  if (ImGui::Button("Sweep table")) {
    try {
      start(app, studies::load_sweep_table(s.table_path), s.jobs);
    } catch (const std::exception& e) {
      app.say(e.what(), true);
    }
  }
  ImGui::EndDisabled();

  // -- progress
  int done = 0, failed = 0, running = 0;
  for (const auto& r : s.rows) {
    done += r.status == JobStatus::Done;
    failed += r.status == JobStatus::Failed;
    running += r.running;
  }
  if (s.session)
    ImGui::Text("%d/%zu done, %d running, %d failed%s", done, s.rows.size(), running, failed,
                s.finished_seen ? "  (finished)" : "");
  else
    ImGui::TextDisabled("No sweep yet: pick a key and its values, or a table.");

  // -- rows (left) and the macro results against the key (right)
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float table_w = std::floor(avail.x * 0.6f);
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable("sweep-rows", 9, flags, ImVec2(table_w, avail.y))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn(s.session ? s.session->x_label().c_str() : "row",
                            ImGuiTableColumnFlags_WidthStretch);
    for (const char* h : {"status", "E MPa", "nu", "phi", "psi", "q pk", "", ""})
      ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (size_t r = 0; r < s.rows.size(); ++r) {
      const SweepRowView& v = s.rows[r];
      ImGui::PushID(static_cast<int>(r));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(palette_color(1 + static_cast<int>(r))),
                         "%s", v.cells.c_str());
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("row %d: %s\n%s", v.index, v.label.c_str(), v.dir.c_str());
      ImGui::TableNextColumn();
      if (v.running)
        ImGui::TextColored({0.5f, 0.8f, 1, 1}, "running");
      else if (v.status == JobStatus::Failed) {
        ImGui::TextColored({1, 0.4f, 0.4f, 1}, "failed");
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", v.error.c_str());
      } else
        ImGui::TextUnformatted(studies::job_status_name(v.status));
      const bool ok = v.status == JobStatus::Done;
      cell("%.1f", ok ? quantity(v, 1) : NAN);
      cell("%.3f", ok ? quantity(v, 2) : NAN);
      cell("%.2f", ok ? quantity(v, 3) : NAN);
      cell("%.2f", ok ? quantity(v, 4) : NAN);
      cell("%.0f", ok ? quantity(v, 5) : NAN);
      ImGui::TableNextColumn();
      const bool ended = !v.running && v.status != JobStatus::Pending;
      ImGui::BeginDisabled(!ended);
      if (ImGui::SmallButton("open")) app.open_replay(v.dir + "/results.h5");
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Replay this row (plots, 3D view, fabric)");
      ImGui::EndDisabled();
      ImGui::TableNextColumn();
      const bool kept = r < s.kept.size() && s.kept[r];
      ImGui::BeginDisabled(!ended || kept || r >= s.kept.size());
      if (ImGui::SmallButton(kept ? "kept" : "keep")) {  // stays after the next sweep
        s.kept[r] = true;
        app.say("kept " + s.overlays[r] + " (stays after the next sweep)");
      }
      ImGui::EndDisabled();
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  ImGui::SameLine();
  ImGui::BeginGroup();
  draw_macro_plot(s, s.session ? s.session->x_label() : "key",
                  ImVec2(avail.x - table_w - 8, avail.y));
  ImGui::EndGroup();
}

}  // namespace triax::studio
