// Run controls: start / pause / resume / stop / reset, progress of the stage, keep a run,
// save the state / continue from a checkpoint.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdio>

#include "app/studio/studio_app.hpp"

namespace triax::studio {

namespace {
bool button(const char* label, bool enabled, const char* tip) {
  ImGui::BeginDisabled(!enabled);
  const bool pressed = ImGui::Button(label);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", tip);
  return pressed && enabled;
}
}  // namespace

void draw_run_panel(StudioApp& app, ImVec2 pos, ImVec2 size) {
  place_window(pos, size);
  if (!ImGui::Begin("Run", nullptr, kTiledWindow)) {
    ImGui::End();
    return;
  }
  const SimulationStatus& st = app.live.status;
  const RunState s = st.state;
  const bool active = s == RunState::Running || s == RunState::Paused || s == RunState::Preparing;

  if (button(active ? "Restart" : "Start", true,
             "Build a new sample from the parameters below and run the whole test\n"
             "(generation, isotropic compression to sigma3, drained shear)"))
    app.start_run();
  ImGui::SameLine();
  if (s == RunState::Paused) {
    if (button("Resume", true, "Continue stepping")) app.sim.resume();
  } else {
    if (button("Pause", s == RunState::Running, "Hold the engine at the next step boundary"))
      app.sim.pause();
  }
  ImGui::SameLine();
  if (button("Stop", s == RunState::Running || s == RunState::Paused,
             "End the run now; its curve and macro parameters are kept"))
    app.sim.stop();
  ImGui::SameLine();
  if (button("Reset", s != RunState::Idle, "Drop the run and its sample")) app.sim.reset();

  // Stage and progress.
  const Progress& p = st.progress;
  const char* stage = s == RunState::Idle ? "-" : stage_name(p.stage);
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "%s  %.0f %%", stage, p.stage_fraction * 100);
  ImGui::Text("State: %s", run_state_name(s));
  ImGui::ProgressBar(static_cast<float>(p.stage_fraction), ImVec2(-1, 0), overlay);
  ImGui::Text("step %lld   eps1 %.3f %%", static_cast<long long>(p.step), p.axial_strain * 100);
  ImGui::Text("%.0f steps/s   chunk %lld steps / %.1f ms", st.steps_per_second,
              static_cast<long long>(st.chunk_steps), st.chunk_ms);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "The engine steps in chunks sized to ~25 ms; commands and live\n"
        "parameters are applied between chunks.");
  if (!p.message.empty()) {
    if (s == RunState::Failed)
      ImGui::TextColored({1, 0.4f, 0.4f, 1}, "%s", p.message.c_str());
    else
      ImGui::TextWrapped("%s", p.message.c_str());
  }

  // Keep the run as an overlay (compare runs).
  ImGui::Separator();
  const bool can_keep = !app.live.curve.empty() && !app.replay;
  ImGui::BeginDisabled(!can_keep);
  if (ImGui::Button("Keep run as overlay")) app.keep_current_run("");
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "Keep this run's curves on the plots and its macro parameters in the\n"
        "table (e.g. beta = 0 against beta = 0.12 on the same sample)");
  ImGui::SameLine();
  ImGui::TextDisabled("%zu kept", app.kept.size());

  // Save the running test's state / continue a saved one (saved_state.hpp).
  SavedStateUi& ss = app.saved_states;
  const bool busy = app.saving.valid() || ss.waiting;
  const float field_w = -1;
  if (button(busy ? "Saving..." : "Save state",
             !busy && (s == RunState::Running || s == RunState::Paused),
             "Write DIR/checkpoint.h5 (the whole state, at the next step boundary) and the\n"
             "results so far (results.h5, curve.csv, summary.json) into the folder on the\n"
             "right (empty: runs/<date>-<time>). `triax resume DIR` or Continue\n"
             "goes on from there, bitwise as if the run had never stopped."))
    request_save_state(app);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(field_w);
  ImGui::InputTextWithHint("##statedir", "runs/<date>-<time>", &ss.dir);
  if (button("Continue", !app.saving.valid(),
             "Load DIR/checkpoint.h5 (or the .h5 file named on the right), written by\n"
             "Save state or `triax run --checkpoint-every`: its config goes into the\n"
             "parameters panel and the run goes on from there, with its curve so far.\n"
             "A damaged or foreign checkpoint is refused (the current run stays)."))
    continue_from_checkpoint(app, ss.continue_path);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(field_w);
  ImGui::InputTextWithHint("##continue", "checkpoint: runs/NAME or .../checkpoint.h5",
                           &ss.continue_path);
  ImGui::End();
}

}  // namespace triax::studio
