// The 3D view window: the adapter's controls on top, the view below; remembers where the
// image is so movie frames can be read back after rendering.
#include "app/studio/studio_app.hpp"

namespace triax::studio {

void draw_view3d_window(StudioApp& app, ImVec2 pos, ImVec2 size) {
  place_window(pos, size);
  if (!ImGui::Begin("3D view", nullptr, kTiledWindow)) {
    ImGui::End();
    return;
  }
  app.view3d.draw_controls();
  app.view3d_rect = app.view3d.draw(app.view_snapshot(), ImGui::GetContentRegionAvail());
  ImGui::End();
}

}  // namespace triax::studio
