// triax-studio: the desktop studio (GLFW window, Dear ImGui, OpenGL 3.3 core).
//
// Scripted mode for tests and demos:
//   triax-studio --config FILE --autorun --screenshot out.png --after-seconds S --quit
// runs the test, saves the whole window to PNG after S seconds and exits 0; a line
// "triax-studio: ..." on stdout (and --report FILE as JSON) says how far the run got.
//   triax-studio --script FILE [--report R]
// applies the user actions listed in FILE between frames (script_runner.hpp) and exits when
// the script ends (exit 1 if one of its expectations failed).
#include <glad/gl.h>
// glad first: it provides the GL declarations GLFW would otherwise pull from GL/gl.h.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/formats/config_file.hpp"
#include "app/studio/asset_paths.hpp"
#include "app/studio/calibrate_panel.hpp"
#include "app/studio/calibrate_report.hpp"
#include "app/studio/probe_process.hpp"
#include "app/studio/replay_source.hpp"
#include "app/studio/screenshot.hpp"
#include "app/studio/script_runner.hpp"
#include "app/studio/studio_app.hpp"
#include "engine/state_hash.hpp"

namespace {

struct Options {
  std::string config;
  std::vector<std::string> sets;
  bool autorun = false;
  std::string screenshot;
  double after_seconds = -1;
  bool quit = false;
  bool quit_when_done = false;
  int width = 1280, height = 800;
  std::string report;
  std::string replay;
  std::vector<std::string> keep;
  std::string sweep;  // "KEY=v1,v2,v3"
  int sweep_jobs = 2;
  std::string lesson;  // open this lesson and start it
  std::vector<std::string> lesson_sets;
  double max_fps = 25;  // the GUI shares the cores with the engine: 25 fps leaves it ~75 %
  std::string script;   // --script FILE: scripted user actions
  double save_state_at_strain = -1;  // Save state once, when the shear reaches this eps1
  std::string save_dir;              // Save state's DIR
  std::string continue_from;         // Continue from this checkpoint (DIR or .h5) at start
};

void glfw_error(int code, const char* what) {
  std::fprintf(stderr, "triax-studio: GLFW error %d: %s\n", code, what);
}

void apply_style() {
  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowRounding = 0;
  s.FrameRounding = 2;
  s.WindowBorderSize = 1;
  s.ItemSpacing = ImVec2(6, 4);
  s.WindowPadding = ImVec2(6, 6);
  s.Colors[ImGuiCol_WindowBg] = ImVec4(0.09f, 0.10f, 0.12f, 1.0f);
  s.Colors[ImGuiCol_TitleBg] = ImVec4(0.13f, 0.16f, 0.22f, 1.0f);
  s.Colors[ImGuiCol_TitleBgActive] = ImVec4(0.16f, 0.22f, 0.32f, 1.0f);
}

std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) o += c;
  }
  return o;
}

// The replay's part of --report: whether it opened (what it holds) or why it failed.
std::string replay_report_json(const triax::studio::StudioApp& app) {
  std::string state = app.replay                  ? "open"
                      : app.replay_opening        ? "opening"
                      : !app.replay_error.empty() ? "failed"
                                                  : "none";
  std::string j = ", \"replay\": {\"state\": \"" + state + "\"";
  if (app.replay)
    j += ", \"path\": \"" + json_escape(app.replay->path) +
         "\", \"curve_points\": " + std::to_string(app.replay->curve.size()) +
         ", \"snapshots\": " + std::to_string(app.replay->snapshots);
  j += ", \"error\": \"" + json_escape(app.replay_error) + "\"}";
  j += ", \"kept_runs\": " + std::to_string(app.kept.size());
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace triax::studio;
  // Hidden: the studio started by itself to read a replayed file (replay_source.hpp).
  if (argc >= 2 && std::string(argv[1]) == kReplayHelperFlag) return replay_helper_main(argc, argv);
  // Hidden: the studio started by itself to read a checkpoint first (probe_process.hpp).
  if (argc >= 2 && std::string(argv[1]) == kProbeCheckpointFlag)
    return probe_checkpoint_main(argc, argv);
  Options o;
  CLI::App cli{"Triax Studio: DEM drained triaxial tests with live plots and 3D views"};
  cli.add_option("--config", o.config, "TOML config to start from")->check(CLI::ExistingFile);
  cli.add_option("--set", o.sets, "Override a config key: section.key=value (repeatable)");
  cli.add_flag("--autorun", o.autorun, "Start the run at once");
  cli.add_option("--screenshot", o.screenshot, "Save the window as PNG (with --after-seconds)");
  cli.add_option("--after-seconds", o.after_seconds,
                 "Seconds after start for --screenshot / --quit");
  cli.add_flag("--quit", o.quit, "Exit after --after-seconds (after the screenshot)");
  cli.add_flag("--quit-when-done", o.quit_when_done,
               "Exit when the run has finished or failed (screenshot first, if asked)");
  cli.add_option("--width", o.width, "Window width")->check(CLI::Range(320, 8192));
  cli.add_option("--height", o.height, "Window height")->check(CLI::Range(240, 8192));
  cli.add_option("--report", o.report, "Write a JSON report of the run state on exit");
  cli.add_option("--replay", o.replay, "Open a results.h5 for replay");
  cli.add_option("--overlay", o.keep, "Show a results.h5 as a kept run (repeatable)");
  cli.add_option("--sweep", o.sweep,
                 "Start a sweep of the config over KEY=v1,v2,v3 (Sweep panel; with "
                 "--quit-when-done: until every row has ended)");
  cli.add_option("--sweep-jobs", o.sweep_jobs, "Rows at once for --sweep")
      ->check(CLI::Range(1, 64));
  cli.add_option("--lesson", o.lesson,
                 "Open a lesson and start it: one-contact, rolling-ball, incline, sandpile, "
                 "triaxial-rolling");
  cli.add_option("--lesson-set", o.lesson_sets,
                 "Override a lesson parameter: key=value (repeatable; `triax lesson --list`)");
  cli.add_option("--max-fps", o.max_fps, "Frame-rate cap (leaves CPU to the engine)")
      ->check(CLI::Range(1.0, 1000.0));
  cli.add_option("--script", o.script,
                 "Apply the user actions in FILE between frames, then exit (start, pause, "
                 "resume, stop, reset, preset NAME, replay PATH, close-replay, open-dialog NAME, "
                 "close-dialog, wait-frames N, rss, repeat N ... end; see "
                 "app/studio/script_runner.hpp)")
      ->check(CLI::ExistingFile);
  cli.add_option("--save-state-at-strain", o.save_state_at_strain,
                 "Save state (Run panel) once, when the shear reaches this axial strain "
                 "(0.01 = 1 %), into --save-dir")
      ->check(CLI::PositiveNumber);
  cli.add_option("--save-dir", o.save_dir,
                 "Save state's directory (checkpoint.h5, results.h5, curve.csv, summary.json; "
                 "default runs/<date>-<time>)");
  cli.add_option("--continue-from", o.continue_from,
                 "Continue the run saved in DIR (its checkpoint.h5, or a checkpoint file) at "
                 "start; a damaged or foreign one is refused in the window");
  CalibrateRequest calibrate;
  add_calibrate_options(cli, calibrate);
  CLI11_PARSE(cli, argc, argv);
  std::unique_ptr<ScriptRunner> runner;
  if (!o.script.empty()) {
    try {
      runner = std::make_unique<ScriptRunner>(ScriptRunner::load(o.script));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "triax-studio: --script: %s\n", e.what());
      return 2;
    }
  }
  if ((o.quit || !o.screenshot.empty()) && o.after_seconds < 0 && !o.quit_when_done)
    o.after_seconds = 5;

  triax::TriaxConfig cfg;
  try {
    cfg = o.config.empty() ? triax::parse_config("", "defaults", o.sets)
                           : triax::load_config_file(o.config, o.sets);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "triax-studio: %s\n", e.what());
    return 2;
  }
  const std::string assets = find_assets_dir();
  if (assets.empty()) std::fprintf(stderr, "triax-studio: warning: assets/ not found\n");

  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) {
    std::fprintf(stderr, "triax-studio: cannot initialise GLFW (no display?)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(o.width, o.height, "Triax Studio", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "triax-studio: cannot create an OpenGL 3.3 core window\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  if (!gladLoadGL(glfwGetProcAddress)) {
    std::fprintf(stderr, "triax-studio: cannot load OpenGL functions\n");
    glfwDestroyWindow(window);
    glfwTerminate();
    return 1;
  }

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is tiled and fixed: nothing to keep
  apply_style();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330");

  int rc = 0;
  {
    auto app = std::make_unique<StudioApp>(assets, cfg, o.config);
    for (const auto& k : o.keep) app->keep_results_file(k);
    if (!o.replay.empty()) app->open_replay(o.replay);
    if (o.autorun) app->start_run();
    app->saved_states.dir = o.save_dir;
    if (!o.continue_from.empty()) continue_from_checkpoint(*app, o.continue_from);
    if (o.save_state_at_strain > 0) request_save_state(*app, o.save_state_at_strain);
    if (!o.sweep.empty() && !start_sweep(*app, o.sweep, o.sweep_jobs)) {
      std::fprintf(stderr, "triax-studio: --sweep: %s\n", app->message.c_str());
      rc = 2;
      glfwSetWindowShouldClose(window, GLFW_TRUE);
    }
    if (calibrate.requested() && !start_calibration(*app, calibrate)) {
      std::fprintf(stderr, "triax-studio: --calibrate: %s\n", app->message.c_str());
      rc = 2;
      glfwSetWindowShouldClose(window, GLFW_TRUE);
    }
    if (!o.lesson.empty() && !open_lesson(*app, o.lesson, true, o.lesson_sets)) {
      std::fprintf(stderr, "triax-studio: %s\n", app->message.c_str());
      rc = 2;
    }

    using clock = std::chrono::steady_clock;
    const auto t_start = clock::now();
    auto t_last = t_start;
    bool shot_done = o.screenshot.empty();
    while (!glfwWindowShouldClose(window)) {
      // Idle: sleep in the event wait; running: poll and redraw at the frame cap.
      if (app->running() || app->movie.recording() || o.after_seconds >= 0 || sweep_running(*app) ||
          runner)
        glfwPollEvents();
      else
        glfwWaitEventsTimeout(0.1);
      const auto t_frame = clock::now();
      const bool script_over = runner && !runner->step(*app);
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      app->frame(ImGui::GetIO().DisplaySize);
      ImGui::Render();
      int fb_w = 0, fb_h = 0;
      glfwGetFramebufferSize(window, &fb_w, &fb_h);
      glViewport(0, 0, fb_w, fb_h);
      glClearColor(0.05f, 0.05f, 0.07f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      const float scale = ImGui::GetIO().DisplayFramebufferScale.x;
      app->after_render(fb_w, fb_h, scale > 0 ? scale : 1.0f);
      if (runner && !runner->screenshot.empty()) {
        std::string err;
        if (!save_framebuffer_png(runner->screenshot, fb_w, fb_h, &err))
          std::fprintf(stderr, "triax-studio: %s\n", err.c_str());
        runner->screenshot.clear();
      }

      const double elapsed = std::chrono::duration<double>(clock::now() - t_start).count();
      const RunState rs = app->live.status.state;
      const bool ended = o.quit_when_done &&
                         (o.sweep.empty() ? (rs == RunState::Finished || rs == RunState::Failed)
                                          : sweep_finished(*app));
      // With --calibrate, --quit-when-done waits for the calibration's end instead.
      const bool over =
          calibrate.requested() ? o.quit_when_done && calibration_finished(*app) : ended;
      const bool due = (o.after_seconds >= 0 && elapsed >= o.after_seconds) || over;
      if (due && !shot_done) {
        std::string err;
        if (!save_framebuffer_png(o.screenshot, fb_w, fb_h, &err)) {
          std::fprintf(stderr, "triax-studio: %s\n", err.c_str());
          rc = 1;
        }
        shot_done = true;
      }
      glfwSwapBuffers(window);

      // Frame statistics, then the cap (sleeping leaves the CPU to the engine).
      const auto t_end = clock::now();
      const double cpu_ms = std::chrono::duration<double, std::milli>(t_end - t_frame).count();
      const double dt = std::chrono::duration<double>(t_end - t_last).count();
      t_last = t_end;
      auto& st = app->stats;
      ++st.frames;
      if (dt > 0) st.fps = st.fps == 0 ? 1.0 / dt : 0.95 * st.fps + 0.05 / dt;
      st.frame_ms = st.frame_ms == 0 ? cpu_ms : 0.95 * st.frame_ms + 0.05 * cpu_ms;
      const double budget = 1.0 / o.max_fps;
      const double spent = std::chrono::duration<double>(clock::now() - t_frame).count();
      if (spent < budget)
        std::this_thread::sleep_for(std::chrono::duration<double>(budget - spent));
      if (due && (o.quit || over)) break;
      if (script_over) {
        if (runner->failed()) rc = 1;
        break;
      }
    }

    // How far the run got (the scripted-mode test reads this).
    const double elapsed = std::chrono::duration<double>(clock::now() - t_start).count();
    const auto st = app->sim.status();
    const auto& p = st.progress;
    const double mean_fps = elapsed > 0 ? static_cast<double>(app->stats.frames) / elapsed : 0;
    std::printf(
        "triax-studio: state=%s stage=%s steps=%lld eps1=%.6f curve_points=%zu "
        "steps_per_s=%.1f frames=%lld mean_fps=%.2f gui_ms=%.2f seconds=%.2f\n",
        run_state_name(st.state), triax::stage_name(p.stage), static_cast<long long>(p.step),
        p.axial_strain, st.curve_size, st.steps_per_second,
        static_cast<long long>(app->stats.frames), mean_fps, app->stats.frame_ms, elapsed);
    if (!o.sweep.empty()) std::printf("triax-studio: %s\n", sweep_summary(*app).c_str());
    std::printf("triax-studio: state_hash=%016llx continued=%d saves=%d\n",
                static_cast<unsigned long long>(st.state_hash), st.continued ? 1 : 0,
                app->saved_states.saves);
    if (calibrate.requested()) std::printf("triax-studio: %s\n", calibration_summary(*app).c_str());
    if (app->lesson_ui.active) {
      const auto lv = app->lessons.view();
      std::printf(
          "triax-studio: lesson=%s state=%s fraction=%.3f simulated_s=%.3f lesson_run_s=%.2f "
          "steps=%lld\n",
          lv->name.c_str(), lesson_state_name(lv->state), lv->fraction, lv->simulated_seconds,
          lv->wall_seconds, static_cast<long long>(lv->steps));
    }
    std::fflush(stdout);
    if (!o.report.empty()) {
      std::ofstream f(o.report);
      f << "{\"state\": \"" << run_state_name(st.state) << "\", \"stage\": \""
        << triax::stage_name(p.stage) << "\", \"steps\": " << p.step
        << ", \"axial_strain\": " << p.axial_strain << ", \"curve_points\": " << st.curve_size
        << ", \"steps_per_second\": " << st.steps_per_second
        << ", \"frames\": " << app->stats.frames << ", \"mean_fps\": " << mean_fps
        << ", \"gui_frame_ms\": " << app->stats.frame_ms << ", \"seconds\": " << elapsed
        << ", \"state_hash\": \"" << triax::hex_digest(st.state_hash) << "\""
        << ", \"continued\": " << (st.continued ? "true" : "false") << ", \"saved_state_dir\": \""
        << json_escape(app->saved_states.last_dir) << "\""
        << ", \"message\": \"" << json_escape(app->message) << "\""
        << ", \"error\": \"" << json_escape(st.error) << "\"" << replay_report_json(*app)
        << calibration_report_json(*app)
        << (runner ? ", \"script\": \"" +
                         json_escape(runner->failed() ? runner->failure() : "done") + "\""
                   : "")
        << "}\n";
    }
    // app (and its simulation thread, joined) goes before the GL context.
  }

  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return rc;
}
