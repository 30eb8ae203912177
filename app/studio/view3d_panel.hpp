// The 3D view panel: the studio's one adapter to a renderer. Everything the rest of the
// studio knows about 3D drawing is this class (settings + draw into the current window),
// so moving to another renderer changes only view3d_panel.cpp.
//
// With the renderer (triax_render) it draws the GL 3.3 instanced impostors, force chains,
// wall box, colour bar and HUD into an off-screen target shown as an ImGui image, and
// re-renders only when the snapshot, the options, the camera or the size change. Without
// it (a build with no render/), a fallback draws depth-sorted discs with ImDrawList.
#pragma once
#include <imgui.h>

#include <memory>
#include <vector>

#include "engine/lessons/lesson_scene.hpp"
#include "engine/snapshot.hpp"

namespace triax::studio {

enum class ColorMode { Radius, Displacement, Rotation, RollingMobilisation };
const char* color_mode_name(ColorMode m);

class View3DPanel {
 public:
  // Settings the controls edit.
  ColorMode color = ColorMode::Radius;
  bool show_spheres = true;
  bool show_forces = false;
  float force_threshold = 1.0f;  // chains above this multiple of the mean normal force
  bool cutaway = false;
  float cut = 0.0f;  // clip-plane offset towards the camera (-1..1 of half size)
  float azimuth = 0.6f, elevation = 0.3f, zoom = 1.0f;  // orbit camera (rad, rad, x)
  bool show_hud = true;

  // The reference state for displacement/rotation colours (start of shear).
  void set_reference(std::shared_ptr<const Snapshot> ref) { reference_ = std::move(ref); }
  const Snapshot* reference() const { return reference_.get(); }

  // The settings widgets (one compact row or two).
  void draw_controls();
  // Draws `snap` (may be null) into a region of `size` at the cursor; mouse: left drag
  // orbits, wheel zooms. Returns the region's screen-space rectangle (x0, y0, x1, y1).
  ImVec4 draw(const Snapshot* snap, ImVec2 size);
  // A lesson's view: the snapshot and what the lesson's scene adds (its board, arrows, labels,
  // paths), the camera framing the scene's box about its up (render/lesson_scene_renderer).
  // Mouse: left drag turns the view from the lesson's suggestion, wheel zooms. Without the
  // renderer, the plain view of the snapshot.
  ImVec4 draw_lesson(const Snapshot* snap, const LessonScene* scene, ImVec2 size);
  // The lesson view's widgets: the colour, back to the lesson's view.
  void draw_lesson_controls();
  // Back to the lesson's own view direction (a new lesson).
  void reset_lesson_view() { lesson_az_deg_ = lesson_el_deg_ = 0, lesson_jump_ = true; }
  // GL resources go with the context: call before it is destroyed (main thread).
  void release_gl();
  ~View3DPanel();
  View3DPanel();
  View3DPanel(const View3DPanel&) = delete;
  View3DPanel& operator=(const View3DPanel&) = delete;
  // Milliseconds of the last scene build + GL draw (0 when the cached image was shown).
  double last_render_ms() const { return last_render_ms_; }

 private:
  ImVec4 draw_fallback(const Snapshot* snap, ImVec2 size);
  float lesson_az_deg_ = 0, lesson_el_deg_ = 0;  // the teacher's turn of the lesson's view
  bool lesson_jump_ = true;                      // frame at once (no easing) next time
  struct Gl;  // renderer state (off-screen target, camera, cached scene)
  std::unique_ptr<Gl> gl_;
  double last_render_ms_ = 0;
  std::shared_ptr<const Snapshot> reference_;
  // Per-frame scratch (kept to avoid reallocating 10k entries every frame).
  struct Disc {
    float x, y, r, depth;
    float value;
  };
  std::vector<Disc> discs_;
  std::vector<float> values_;
};

// Maps t in [0, 1] to a perceptual colour scale (viridis-like).
ImU32 colormap(float t, int alpha = 255);

}  // namespace triax::studio
