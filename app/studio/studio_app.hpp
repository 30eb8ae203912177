// The studio's GUI-thread state and frame: what the panels share (the edited config, the
// GUI's copy of the live run, kept runs, replay) and the fixed tiled layout at any size.
#pragma once
#include <imgui.h>

#include <future>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/studio/lesson_thread.hpp"
#include "app/studio/lesson_ui.hpp"
#include "app/studio/movie_recorder.hpp"
#include "app/studio/reference_data.hpp"
#include "app/studio/replay_source.hpp"
#include "app/studio/saved_state.hpp"
#include "app/studio/simulation_thread.hpp"
#include "app/studio/view3d_panel.hpp"
#include "engine/macro.hpp"

namespace triax {
class ResultsReader;
}

namespace triax::studio {

struct SweepPanelState;  // sweep_panel.cpp
// calibrate_panel.cpp
struct CalibratePanelState;

// The GUI's copy of the running test, refreshed every frame from SimulationThread::poll.
struct LiveRun {
  uint64_t run_id = ~uint64_t{0};
  SimulationStatus status;
  std::vector<CurvePoint> curve;
  std::shared_ptr<const Snapshot> snapshot;
  uint64_t snapshot_serial = 0;
  std::shared_ptr<const Fabric> fabric;
  MacroParameters macro;    // re-extracted as the curve grows
  size_t macro_points = 0;  // curve size the macro was extracted at
  TriaxConfig config;       // what this run was started with
};

// A finished run kept as a named overlay on the plots.
struct KeptRun {
  std::string name;
  TriaxConfig config;
  std::vector<CurvePoint> curve;
  MacroParameters macro;
  bool visible = true;
  int color = 0;
};

// A results.h5 opened for replay: its curve, and snapshots read on demand, all through a
// helper process (replay_source.hpp): no libhdf5 call on the file in the studio.
struct Replay {
  std::string path;
  std::shared_ptr<ReplaySource> source;
  std::vector<CurvePoint> curve;
  MacroParameters macro;
  size_t snapshots = 0;
  int cursor = 0;  // snapshot index
  int loaded = -1;
  std::shared_ptr<const Snapshot> snapshot;
  std::shared_ptr<const Fabric> fabric;
  std::string config_toml;
  double sigma3 = 0;  // Pa, from the curve
};

struct FrameStats {
  double fps = 0;       // smoothed
  double frame_ms = 0;  // last CPU frame time (our code + ImGui), smoothed
  int64_t frames = 0;
};

class StudioApp {
 public:
  StudioApp(std::string assets_dir, TriaxConfig initial, std::string config_path);
  ~StudioApp();

  // Builds one frame's windows (call between ImGui::NewFrame and ImGui::Render).
  void frame(ImVec2 display_size);
  // After ImGui has drawn into the default framebuffer: movie frames are read back here.
  void after_render(int fb_width, int fb_height, float fb_scale);

  void start_run();
  bool running() const;

  // --- shared by the panels ---------------------------------------------------------
  std::string assets_dir;
  TriaxConfig edit;         // what the parameters panel edits; Start uses it
  std::string config_path;  // load/save path text
  std::string message;      // last user-facing message (errors in red)
  bool message_is_error = false;
  void say(std::string text, bool error = false);

  SimulationThread sim;
  LiveRun live;
  std::vector<KeptRun> kept;
  std::optional<Replay> replay;  // set: plots/3D/fabric show the replayed file
  ReferenceSet lab, paper;
  View3DPanel view3d;
  MovieRecorder movie;
  FrameStats stats;
  LessonThread lessons;  // the teaching scenes (lessons_panel.cpp), in their own thread
  LessonUi lesson_ui;

  // Save results in the background (HDF5 can take a moment); polled by the files panel.
  std::future<std::string> saving;  // returns the message
  std::string results_dir = "studio-out";
  std::string screenshot_path = "studio-screenshot.png";
  std::string movie_path = "studio-movie.mp4";
  std::string replay_path;
  bool screenshot_requested = false;  // taken in after_render
  bool show_reference = true;         // lab/paper lines on the plots
  ImVec4 view3d_rect = {};            // screen rect of the 3D image (movie frames)
  float fb_scale = 1;                 // framebuffer pixels per screen unit

  // The Sweep panel's sweep (created on first use); bring its tab to the front (once).
  std::shared_ptr<SweepPanelState> sweep;
  bool select_sweep_tab = false;
  // Save state / Continue from checkpoint (saved_state.hpp; buttons in the Run panel).
  SavedStateUi saved_states;
  // The Calibrate panel's state (calibrate_panel.hpp); bring its tab to the front (once).
  std::shared_ptr<CalibratePanelState> calibrate;
  bool select_calibrate_tab = false;

  // What the plots and views show: the replay if one is open, else the live run.
  std::span<const CurvePoint> view_curve() const;
  const MacroParameters& view_macro() const;
  const Snapshot* view_snapshot() const;
  const Fabric* view_fabric() const;
  std::optional<double> view_cursor() const;  // replay: eps1 of the shown snapshot
  double view_sigma3() const;                 // Pa

  void keep_current_run(const std::string& name);
  // A results.h5 (e.g. from `triax run`) as a kept overlay, named after its folder.
  void keep_results_file(const std::string& path);
  void open_replay(const std::string& path);
  void close_replay();
  void load_replay_snapshot(int k);
  // Replays and kept files being opened by their helpers; the last replay failure (shown in
  // the status bar, and in --report).
  std::shared_ptr<ReplaySource> replay_opening;
  std::vector<std::shared_ptr<ReplaySource>> kept_loading;
  std::string replay_error;
  // One-shot UI requests of the scripted mode (script_runner.hpp), honoured by the panels as
  // a click would be: bring a bottom-right tab forward, open/close a kept run's menu.
  std::string select_tab;  // "runs", "files", "sweep", "lessons"
  bool open_kept_menu = false;
  bool close_menus = false;

 private:
  void poll_simulation();
  void poll_replay();
};

// Panels (one file each). `pos`/`size` place the window in the tiled layout.
void draw_run_panel(StudioApp& app, ImVec2 pos, ImVec2 size);
void draw_parameters_panel(StudioApp& app, ImVec2 pos, ImVec2 size);
void draw_view3d_window(StudioApp& app, ImVec2 pos, ImVec2 size);
void draw_fabric_panel(StudioApp& app, ImVec2 pos, ImVec2 size);
void draw_plots_panel(StudioApp& app, ImVec2 pos, ImVec2 size);
void draw_runs_panel(StudioApp& app);   // a tab inside the bottom-right window
void draw_files_panel(StudioApp& app);  // a tab inside the bottom-right window
void draw_status_bar(StudioApp& app, ImVec2 pos, ImVec2 size);
void draw_sweep_panel(StudioApp& app);  // a tab inside the bottom-right window
// The Parameters panel's preset buttons by name ("labenne", "quick", "no-rolling").
bool apply_preset(StudioApp& app, const std::string& name);
// Sweeps (sweep_panel.cpp): every frame, the rows' new curve points into their overlays;
// "KEY=v1,v2,v3" over the edited config (scripted mode); whether one runs / has ended.
void poll_sweep(StudioApp& app);
bool start_sweep(StudioApp& app, const std::string& spec, int jobs);
bool sweep_running(const StudioApp& app);
bool sweep_finished(const StudioApp& app);
std::string sweep_summary(const StudioApp& app);  // "sweep rows=3 done=3 failed=0 ..."

// Window flags shared by the tiled panels.
inline constexpr ImGuiWindowFlags kTiledWindow =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse;
void place_window(ImVec2 pos, ImVec2 size);

// Defaults for a kept run's name: "b=0.12 mu=30 s3=100 kPa".
std::string describe_config(const TriaxConfig& c);

}  // namespace triax::studio
