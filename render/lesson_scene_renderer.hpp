// The drawing of a lesson's picture: the snapshot's spheres (the Renderer's impostors, in the
// lesson's colour mode), then what the lesson's scene adds (engine/lessons/lesson_scene.hpp):
// shaded boards, arrows with their values written at the tip, curls for moments, paths,
// fitted lines, spots painted on the bodies, labels anchored to the bodies, and a legend of
// the boards and paths. The camera frames the scene's box about the scene's up.
//
// LessonSceneRenderer draws into whatever framebuffer is bound (the studio's OffscreenTarget,
// an OSMesa buffer); LessonFrameRenderer is the headless one (OSMesa) for the lesson movies.
// Colours of the text, label boxes and outlines come in LessonViewStyle (a theme's).
#pragma once
#include <memory>
#include <optional>

#include "engine/lessons/lesson_scene.hpp"
#include "engine/snapshot.hpp"
#include "render/camera.hpp"
#include "render/color.hpp"
#include "render/gl_renderer.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"

namespace triax::render {

struct LessonViewStyle {
  Color text{0.93f, 0.95f, 0.97f, 1};
  Color text_shadow{0, 0, 0, 0.85f};
  bool shadow = true;                           // a dark theme's drop shadow under the text
  Color label_box{0.05f, 0.06f, 0.08f, 0.62f};  // behind each label
  Color outline{0.02f, 0.02f, 0.03f, 0.9f};     // around arrows and lines
  bool colored_labels = true;                   // a body's label in its colour (else `text`)
  float text_scale = 0;                         // 0: from the view's height (as the overlay)
};

struct LessonViewOptions {
  // The spheres' look: colour mode, colour bar, background (its `walls` and `hud` are set by
  // the scene: the wall box only where the lesson asks, no triaxial HUD).
  SceneOptions spheres;
  LessonViewStyle style;
  LessonViewOptions() {
    spheres.hud = false;
    spheres.walls = WallStyle::None;
  }
};

// The camera a lesson scene asks for: its up and suggested direction, framing its box.
OrbitCamera lesson_camera(const LessonScene& scene, float aspect);
// Moves `cam` a fraction `rate` (0..1] of the way to `goal` (target, distance, angles, up):
// a movie's camera follows the bodies without jumps.
void ease_camera(OrbitCamera& cam, const OrbitCamera& goal, float rate);

// What a frame's overlay holds (for tests and layout): pixel positions of the labels drawn.
struct LessonOverlayItem {
  std::string text;
  float x = 0, y = 0;  // top-left, pixels from the viewport's top left
};

class LessonSceneRenderer {
 public:
  LessonSceneRenderer();  // needs a current GL 3.3 context and load_gl()
  ~LessonSceneRenderer();
  LessonSceneRenderer(const LessonSceneRenderer&) = delete;
  LessonSceneRenderer& operator=(const LessonSceneRenderer&) = delete;

  // Clears the viewport and draws the snapshot and the lesson scene with `camera`.
  // `reference`: the state displacement and rotation colours are measured from (may be null).
  void draw(const Snapshot& snapshot, const Snapshot* reference, const LessonScene& scene,
            const OrbitCamera& camera, const Viewport& viewport, const LessonViewOptions& options);
  const std::vector<LessonOverlayItem>& last_labels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Headless (OSMesa, no display): one lesson frame's 3-D view as an image, for the lesson
// movies. Keeps, from one frame to the next, the camera (it eases towards each scene's
// framing box, framed at once on the first frame), the reference for displacement and
// rotation colours (the first snapshot) and grow-only colour ranges.
class LessonFrameRenderer {
 public:
  LessonFrameRenderer(int width, int height, LessonViewOptions options = {});  // RenderError
  ~LessonFrameRenderer();
  LessonFrameRenderer(const LessonFrameRenderer&) = delete;
  LessonFrameRenderer& operator=(const LessonFrameRenderer&) = delete;

  // The 3-D view of one frame, width x height RGBA8 (Image::pixel reads it top down).
  Image render(const Snapshot& snapshot, const LessonScene& scene);
  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  LessonViewOptions& options() { return options_; }
  OrbitCamera& camera() { return camera_; }
  // 0..1 per frame: how far the camera moves towards the new framing (1: no easing).
  float camera_rate = 0.25f;
  const std::vector<LessonOverlayItem>& last_labels() const;

 private:
  struct Context;
  std::unique_ptr<Context> ctx_;
  int width_, height_;
  LessonViewOptions options_;
  OrbitCamera camera_;
  bool camera_set_ = false;
  std::optional<Snapshot> reference_;
  double sphere_max_ = 0;
};

}  // namespace triax::render
