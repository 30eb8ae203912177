#include "app/studio/studio_app.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/formats/config_file.hpp"
#include "app/formats/results_file.hpp"
#include "app/studio/calibrate_panel.hpp"
#include "app/studio/screenshot.hpp"

namespace triax::studio {

void place_window(ImVec2 pos, ImVec2 size) {
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always);
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
}

std::string describe_config(const TriaxConfig& c) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "b=%.3g mu=%.3g s3=%.0f kPa n=%lld", c.material.beta,
                c.material.mu_deg, c.test.sigma3 / 1e3, static_cast<long long>(c.sample.count));
  return buf;
}

StudioApp::StudioApp(std::string assets, TriaxConfig initial, std::string path)
    : assets_dir(std::move(assets)), edit(std::move(initial)), config_path(std::move(path)) {
  // The reference data is optional: the studio works without it, and says so.
  try {
    lab = load_reference_csv(assets_dir + "/reference/labenne_sand_experiment.csv", "Labenne lab");
  } catch (const std::exception& e) {
    say(std::string("reference data: ") + e.what(), true);
  }
  try {
    paper = load_reference_csv(assets_dir + "/reference/paper_dem_results.csv", "Paper DEM");
  } catch (const std::exception& e) {
    say(std::string("reference data: ") + e.what(), true);
  }
}

StudioApp::~StudioApp() {
  movie.close();
  if (saving.valid()) saving.wait();
}

void StudioApp::say(std::string text, bool error) {
  message = std::move(text);
  message_is_error = error;
}

void StudioApp::start_run() {
  close_replay();
  live.config = edit;
  view3d.set_reference(nullptr);
  sim.start(edit);
}

bool StudioApp::running() const {
  const auto s = live.status.state;
  return s == RunState::Running || s == RunState::Preparing;
}

void StudioApp::poll_simulation() {
  SimulationUpdate u = sim.poll(live.run_id, live.curve.size());
  if (u.status.run_id != live.run_id) {
    live.curve.clear();
    live.macro = MacroParameters{};
    live.macro_points = 0;
    live.snapshot.reset();
    live.fabric.reset();
    view3d.set_reference(nullptr);
    live.run_id = u.status.run_id;
  }
  live.status = u.status;
  live.curve.resize(u.first);
  live.curve.insert(live.curve.end(), u.new_points.begin(), u.new_points.end());
  if (u.snapshot_serial != live.snapshot_serial) {
    live.snapshot = u.snapshot;
    live.snapshot_serial = u.snapshot_serial;
    // Displacement/rotation colours are relative to the first state of the shear stage.
    if (live.snapshot && !view3d.reference() && live.snapshot->test.stage == "shear")
      view3d.set_reference(live.snapshot);
  }
  live.fabric = u.fabric;
  if (live.curve.size() != live.macro_points) {
    live.macro = extract_macro(live.curve, modulus_window(live.config.test));
    live.macro_points = live.curve.size();
  }
}

std::span<const CurvePoint> StudioApp::view_curve() const {
  return replay ? std::span<const CurvePoint>(replay->curve)
                : std::span<const CurvePoint>(live.curve);
}
const MacroParameters& StudioApp::view_macro() const {
  return replay ? replay->macro : live.macro;
}
const Snapshot* StudioApp::view_snapshot() const {
  return replay ? replay->snapshot.get() : live.snapshot.get();
}
const Fabric* StudioApp::view_fabric() const {
  return replay ? replay->fabric.get() : live.fabric.get();
}
std::optional<double> StudioApp::view_cursor() const {
  if (replay && replay->snapshot) return replay->snapshot->test.axial_strain;
  return std::nullopt;
}
double StudioApp::view_sigma3() const {
  if (replay) return replay->sigma3;
  return live.status.state == RunState::Idle ? edit.test.sigma3 : live.config.test.sigma3;
}

void StudioApp::keep_current_run(const std::string& name) {
  if (live.curve.empty()) {
    say("nothing to keep: the run has no curve yet", true);
    return;
  }
  KeptRun k;
  k.name = name.empty() ? describe_config(live.config) : name;
  k.config = live.config;
  k.curve = live.curve;
  k.macro = live.macro;
  k.color = static_cast<int>(kept.size()) + 1;
  kept.push_back(std::move(k));
  say("kept run '" + kept.back().name + "' as an overlay");
}

void StudioApp::keep_results_file(const std::string& path) {
  // Read by a helper process like a replay; poll_replay() adds the kept run when it is done.
  kept_loading.push_back(std::make_shared<ReplaySource>(path));
  say("reading " + path + " ...");
}

void StudioApp::open_replay(const std::string& path) {
  close_replay();
  replay_error.clear();
  replay_opening = std::make_shared<ReplaySource>(path);  // opens and verifies in a helper
  say("opening " + path + " (checked in a helper process) ...");
}

void StudioApp::close_replay() {
  replay_opening.reset();
  if (!replay) return;
  replay.reset();
  view3d.set_reference(nullptr);
}

void StudioApp::load_replay_snapshot(int k) {
  if (!replay || replay->snapshots == 0) return;
  k = std::clamp(k, 0, static_cast<int>(replay->snapshots) - 1);
  replay->cursor = k;
  if (replay->loaded == k) return;
  replay->source->request_snapshot(static_cast<size_t>(k));  // arrives in poll_replay()
}

// Every frame: what the helpers handed back. A failed helper (crash, kill, damaged file,
// garbage) closes its replay with a message; kept runs and the live run go on.
void StudioApp::poll_replay() {
  if (replay_opening) {
    const auto src = replay_opening;
    const auto state = src->state();
    if (state == ReplaySource::State::Failed) {
      replay_error = src->error();
      replay_opening.reset();
      say("cannot open results: " + replay_error, true);
    } else if (state == ReplaySource::State::Ready) {
      const auto info = src->info();
      Replay r;
      r.path = src->path();
      r.source = src;
      r.curve = info->curve;
      r.snapshots = info->snapshots;
      r.config_toml = info->config_toml;
      r.macro = extract_macro(r.curve);
      if (!r.curve.empty()) r.sigma3 = r.curve.front().sigma3;
      if (info->summary_sigma3) r.sigma3 = *info->summary_sigma3;
      if (info->first) {
        r.snapshot = info->first;
        r.fabric = info->first_fabric;
        r.loaded = 0;
      }
      replay_opening.reset();
      replay = std::move(r);
      view3d.set_reference(info->first);
      say("replaying " + replay->path + " (" + std::to_string(replay->snapshots) + " snapshots, " +
          std::to_string(replay->curve.size()) + " curve points)");
    }
  }
  if (replay) {
    if (replay->source->state() == ReplaySource::State::Failed) {
      replay_error = replay->source->error();
      const std::string path = replay->path;
      close_replay();
      say("replay of " + path + " closed: " + replay_error, true);
    } else if (auto f = replay->source->take_frame()) {
      replay->snapshot = f->snapshot;
      replay->fabric = f->fabric;
      replay->loaded = static_cast<int>(f->index);
    }
  }
  for (size_t i = 0; i < kept_loading.size();) {
    const auto src = kept_loading[i];
    const auto state = src->state();
    if (state == ReplaySource::State::Opening) {
      ++i;
      continue;
    }
    kept_loading.erase(kept_loading.begin() + static_cast<std::ptrdiff_t>(i));
    if (state == ReplaySource::State::Failed) {
      say("cannot keep results: " + src->error(), true);
      continue;
    }
    const auto info = src->info();
    KeptRun k;
    k.curve = info->curve;
    try {
      k.config = parse_config(info->config_toml, src->path());
    } catch (const std::exception&) {
      // An older or foreign config: the curve is still worth showing.
    }
    k.macro = extract_macro(k.curve, modulus_window(k.config.test));
    const auto dir = std::filesystem::path(src->path()).parent_path().filename().string();
    k.name = (dir.empty() ? std::string("file") : dir) + ": " + describe_config(k.config);
    k.color = static_cast<int>(kept.size()) + 1;
    kept.push_back(std::move(k));
    say("kept " + src->path() + " as an overlay");
  }
}

void StudioApp::frame(ImVec2 d) {
  poll_simulation();
  poll_sweep(*this);
  poll_replay();
  poll_saved_state(*this);
  poll_calibration(*this);
  sim.set_live_snapshots(!replay);
  if (saving.valid() && saving.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    const std::string m = saving.get();
    say(m, m.rfind("saved", 0) != 0);
  }

  if (lesson_ui.active) {  // a lesson open: the Lessons layout instead
    draw_lessons_layout(*this, d);
    if (lesson_ui.active) return;
  }

  // Tiled layout: left column (run + parameters), middle (3D + fabric), right (plots +
  // runs/files), status bar. Proportions hold from 1024x640 up.
  const float status_h = ImGui::GetFrameHeight() + 6;
  const float h = d.y - status_h;
  const float left_w = std::clamp(d.x * 0.27f, 300.0f, 380.0f);
  const float rest = d.x - left_w;
  const float mid_w = std::floor(rest * 0.46f);
  const float right_w = rest - mid_w;
  const float run_h = std::min(236.0f, h * 0.34f);
  const float view_h = std::floor(h * 0.58f);
  const float plots_h = std::floor(h * 0.64f);

  draw_run_panel(*this, {0, 0}, {left_w, run_h});
  draw_parameters_panel(*this, {0, run_h}, {left_w, h - run_h});
  draw_view3d_window(*this, {left_w, 0}, {mid_w, view_h});
  draw_fabric_panel(*this, {left_w, view_h}, {mid_w, h - view_h});
  draw_plots_panel(*this, {left_w + mid_w, 0}, {right_w, plots_h});

  place_window({left_w + mid_w, plots_h}, {right_w, h - plots_h});
  if (ImGui::Begin("Runs", nullptr, kTiledWindow | ImGuiWindowFlags_NoTitleBar)) {
    if (ImGui::BeginTabBar("bottom-right")) {
      auto tab = [&](const char* name) {  // a scripted "open-dialog NAME" selects the tab
        return select_tab == name ? ImGuiTabItemFlags_SetSelected : 0;
      };
      if (ImGui::BeginTabItem("Macro parameters & compare", nullptr, tab("runs"))) {
        draw_runs_panel(*this);
        ImGui::EndTabItem();
      }
      if (ImGui::BeginTabItem("Save / replay", nullptr, tab("files"))) {
        draw_files_panel(*this);
        ImGui::EndTabItem();
      }
      if (ImGui::BeginTabItem(
              "Sweep", nullptr,
              select_sweep_tab || select_tab == "sweep" ? ImGuiTabItemFlags_SetSelected : 0)) {
        draw_sweep_panel(*this);
        ImGui::EndTabItem();
      }
      select_sweep_tab = false;
      if (ImGui::BeginTabItem("Calibrate", nullptr,
                              select_calibrate_tab ? ImGuiTabItemFlags_SetSelected : 0)) {
        draw_calibrate_tab(*this);
        ImGui::EndTabItem();
      }
      select_calibrate_tab = false;
      if (ImGui::BeginTabItem("Lessons", nullptr, tab("lessons"))) {
        draw_lessons_tab(*this);
        ImGui::EndTabItem();
      }
      ImGui::EndTabBar();
    }
    select_tab.clear();
  }
  ImGui::End();
  draw_calibrate_window(*this, {left_w, 0}, {rest, h});  // over the middle and right columns
  draw_status_bar(*this, {0, h}, {d.x, status_h});
}

void StudioApp::after_render(int fb_w, int fb_h, float scale) {
  fb_scale = scale;
  if (screenshot_requested) {
    screenshot_requested = false;
    std::string err;
    if (save_framebuffer_png(screenshot_path, fb_w, fb_h, &err))
      say("saved screenshot " + screenshot_path);
    else
      say(err, true);
  }
  if (movie.recording()) {
    // The 3D view's rectangle, in framebuffer pixels from the bottom-left.
    const int x = static_cast<int>(view3d_rect.x * fb_scale);
    const int y = fb_h - static_cast<int>(view3d_rect.y * fb_scale) - movie.height();
    if (x >= 0 && y >= 0 && x + movie.width() <= fb_w && y + movie.height() <= fb_h) {
      if (!movie.write(read_framebuffer(x, y, movie.width(), movie.height())))
        say("movie: ffmpeg stopped taking frames", true);
    }
  }
}

}  // namespace triax::studio
