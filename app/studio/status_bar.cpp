// The status bar: run state and stage, simulation steps/s, GUI fps and frame time.
#include <cstdio>

#include "app/studio/studio_app.hpp"

namespace triax::studio {

void draw_status_bar(StudioApp& app, ImVec2 pos, ImVec2 size) {
  place_window(pos, size);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 3));
  if (ImGui::Begin("##status", nullptr,
                   kTiledWindow | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar)) {
    const auto& st = app.live.status;
    const char* stage = st.state == RunState::Idle ? "-" : stage_name(st.progress.stage);
    if (app.replay)
      ImGui::Text("replay %s", app.replay->path.c_str());
    else
      ImGui::Text("%s | stage %s | step %lld", run_state_name(st.state), stage,
                  static_cast<long long>(st.progress.step));
    ImGui::SameLine(0, 24);
    ImGui::Text("%.0f steps/s", st.steps_per_second);
    ImGui::SameLine(0, 24);
    ImGui::Text("%.1f fps (%.1f ms GUI)", app.stats.fps, app.stats.frame_ms);
    if (app.movie.recording()) {
      ImGui::SameLine(0, 24);
      ImGui::TextColored({1, 0.3f, 0.3f, 1}, "REC");
    }
    if (!app.message.empty()) {
      ImGui::SameLine(0, 24);
      if (app.message_is_error)
        ImGui::TextColored({1, 0.45f, 0.45f, 1}, "%s", app.message.c_str());
      else
        ImGui::TextDisabled("%s", app.message.c_str());
    }
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace triax::studio
