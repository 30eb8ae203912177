// Save results (the run folder, saved_state.hpp), screenshots,
// movies of the 3D view, and replay of a results.h5 (scrub through its snapshots; the
// plots follow the cursor).
#include <imgui.h>
#include <imgui_stdlib.h>

#include <filesystem>

#include "app/studio/saved_state.hpp"
#include "app/studio/studio_app.hpp"

namespace triax::studio {

void draw_files_panel(StudioApp& app) {
  const bool busy = app.saving.valid();
  const float path_w = -160;

  ImGui::SetNextItemWidth(path_w);
  ImGui::InputText("##resdir", &app.results_dir);
  ImGui::SameLine();
  ImGui::BeginDisabled(busy || app.live.curve.empty() || app.replay.has_value());
  if (ImGui::Button(busy ? "Saving..." : "Save results")) {
    request_save_results(app);
  }
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "Write DIR/results.h5 (config, curve, snapshots, fabric, summary),\n"
        "DIR/results.xdmf (ParaView), DIR/curve.csv and DIR/summary.json\n"
        "for the current run");

  ImGui::SetNextItemWidth(path_w);
  ImGui::InputText("##shot", &app.screenshot_path);
  ImGui::SameLine();
  if (ImGui::Button("Screenshot")) app.screenshot_requested = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Save the whole window as PNG");

  ImGui::SetNextItemWidth(path_w);
  ImGui::InputText("##movie", &app.movie_path);
  ImGui::SameLine();
  if (!app.movie.recording()) {
    if (ImGui::Button("Record 3D view")) {
      const int w = static_cast<int>((app.view3d_rect.z - app.view3d_rect.x) * app.fb_scale);
      const int h = static_cast<int>((app.view3d_rect.w - app.view3d_rect.y) * app.fb_scale);
      std::string err;
      if (app.movie.open(app.movie_path, w, h, 30, &err))
        app.say("recording " + app.movie_path);
      else
        app.say(err, true);
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Record every frame of the 3D view to an H.264 mp4 (ffmpeg)");
  } else {
    if (ImGui::Button("Stop recording")) {
      const auto frames = app.movie.frames();
      const bool ok = app.movie.close();
      app.say(ok ? "wrote " + app.movie_path + " (" + std::to_string(frames) + " frames)"
                 : "ffmpeg failed writing " + app.movie_path,
              !ok);
    }
    ImGui::SameLine();
    ImGui::TextColored({1, 0.3f, 0.3f, 1}, "REC %lld", static_cast<long long>(app.movie.frames()));
  }

  ImGui::Separator();
  ImGui::SetNextItemWidth(path_w);
  ImGui::InputTextWithHint("##replay", "out/results.h5", &app.replay_path);
  ImGui::SameLine();
  ImGui::BeginDisabled(busy);
  if (ImGui::Button("Open replay")) app.open_replay(app.replay_path);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Open a results.h5 written by `triax run` (or Save results) and\n"
        "scrub through its snapshots; plots, 3D view and fabric follow");
  ImGui::SameLine();
  ImGui::BeginDisabled(busy);
  if (ImGui::Button("Overlay")) app.keep_results_file(app.replay_path);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Add the file's curves to the plots as a kept run (compare runs)");
  // Replays are read by a helper process (replay_source.hpp): its progress, or why it failed.
  if (app.replay_opening) {
    ImGui::TextDisabled("opening %s (checked in a helper process) ...",
                        app.replay_opening->path().c_str());
  } else if (!app.replay && !app.replay_error.empty()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored({1, 0.45f, 0.45f, 1}, "replay failed: %s", app.replay_error.c_str());
    ImGui::PopTextWrapPos();
  }
  if (app.replay) {
    Replay& r = *app.replay;
    ImGui::BeginDisabled(busy || r.snapshots == 0);
    int k = r.cursor;
    ImGui::SetNextItemWidth(path_w);
    if (ImGui::SliderInt("##scrub", &k, 0, std::max<int>(0, static_cast<int>(r.snapshots) - 1),
                         "snapshot %d"))
      app.load_replay_snapshot(k);
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Back to live")) app.close_replay();
    if (r.snapshot)
      ImGui::Text("eps1 %.2f %%  q %.1f kPa  step %lld", r.snapshot->test.axial_strain * 100,
                  r.snapshot->test.deviator / 1e3, static_cast<long long>(r.snapshot->step));
  }
}

}  // namespace triax::studio
