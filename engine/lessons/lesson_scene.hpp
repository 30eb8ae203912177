// What a lesson's picture shows besides its spheres: the board or floor, the gravity
// direction, forces and moments as arrows with their values, a label on each body, the path
// a ball has travelled, fitted lines, and the box a camera should frame. Plain data built by
// each lesson from its state at the current step (Lesson::scene()); the renderer
// (render/lesson_scene_renderer.hpp) draws it over the snapshot's spheres, in the studio and
// in the headless movies alike. World coordinates (m), as the snapshot's.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "engine/vec.hpp"

namespace triax {

// A colour as the picture wants it (linear RGBA in [0, 1]); the renderer may restyle by role.
struct SceneRgba {
  float r = 1, g = 1, b = 1, a = 1;
};

// What an element stands for: the renderer's theme picks the colour of a role when it has
// one (the element's own colour otherwise).
enum class SceneRole { Board, Gravity, Force, Moment, Velocity, Path, Fit, Body, Other };

// A flat rectangle: centre + u + v spans it (u, v half-edges, perpendicular), shaded by
// its normal u x v (towards the viewer's side is lit).
struct LessonSurface {
  Vec3 centre = Vec3::Zero();
  Vec3 u = Vec3::UnitX(), v = Vec3::UnitZ();  // half-edges
  SceneRgba color{0.62f, 0.52f, 0.40f, 1};
  SceneRole role = SceneRole::Board;
  std::string label;  // e.g. "board, tilt 20.0 deg"
  Vec3 normal() const { return u.cross(v).normalized(); }
};

// A straight arrow from origin to origin + vector, or with `curl` a moment: an arc of
// `curl_radius` around the axis `vector` (its length unused for the drawing) whose sweep is
// `curl_fraction` of a full turn, head at its end, turning right-handed about the axis.
struct LessonArrow {
  Vec3 origin = Vec3::Zero();
  Vec3 vector = Vec3::UnitY();  // drawn length (m): value times the lesson's scale
  double value = 0;             // in `unit`
  std::string unit;
  std::string label;  // "Fn = 1000 N": what is written at the tip
  SceneRgba color{1, 1, 1, 1};
  SceneRole role = SceneRole::Other;
  bool curl = false;
  double curl_radius = 0, curl_fraction = 0.75;
  double width = 0;  // shaft width (m); 0: the renderer's choice from the scene's scale
};

// Text anchored to a point of a body (drawn above its projection on the screen).
struct LessonLabel {
  Vec3 anchor = Vec3::Zero();
  std::string text;
  SceneRgba color{1, 1, 1, 1};
  SceneRole role = SceneRole::Body;
};

// A polyline: the path a body has travelled.
struct LessonPath {
  std::vector<Vec3> points;
  SceneRgba color{1, 1, 1, 1};
  SceneRole role = SceneRole::Path;
  std::string label;
  double length() const {
    double s = 0;
    for (size_t k = 1; k < points.size(); ++k) s += (points[k] - points[k - 1]).norm();
    return s;
  }
};

// A segment with its label (a fitted line: the sandpile's flank, with its angle).
struct LessonSceneLine {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  std::string label;
  SceneRgba color{1, 1, 1, 1};
  SceneRole role = SceneRole::Fit;
  bool on_top = false;  // drawn over the spheres (a fit inside a pile of grains)
};

// A small sphere painted on a body (its rotation shows: a sliding ball's spot keeps its
// place, a rolling ball's turns with it).
struct LessonMarker {
  Vec3 centre = Vec3::Zero();
  double radius = 0;
  SceneRgba color{1, 1, 1, 1};
};

struct LessonScene {
  std::vector<LessonSurface> surfaces;
  std::vector<LessonArrow> arrows;
  std::vector<LessonLabel> labels;
  std::vector<LessonPath> paths;
  std::vector<LessonSceneLine> lines;
  std::vector<LessonMarker> markers;
  // The moving bodies' bounds (with a margin): what the camera frames.
  Vec3 frame_min = Vec3::Zero(), frame_max = Vec3::Zero();
  // The picture's up (unit, against gravity where there is one: a tilted board shows
  // tilted) and the suggested view about it (degrees, as render::OrbitCamera's).
  Vec3 up = Vec3::UnitY();
  double azimuth_deg = 0, elevation_deg = 20;
  // A length of the picture (m): arrows and lines are drawn this much wide / 20.
  double scale = 0;
  bool wall_box = false;  // draw the snapshot's wall box too (a triaxial sample's walls)
  bool empty() const {
    return surfaces.empty() && arrows.empty() && labels.empty() && paths.empty() && lines.empty() &&
           markers.empty();
  }
};

// Helpers for the lessons.
inline void frame_points(LessonScene& s, const std::vector<Vec3>& pts, double margin) {
  if (pts.empty()) return;
  Vec3 lo = pts.front(), hi = pts.front();
  for (const Vec3& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  s.frame_min = lo - Vec3::Constant(margin);
  s.frame_max = hi + Vec3::Constant(margin);
}

// Colours shared by the lessons (so that a body's label, path and plot line agree).
inline constexpr SceneRgba kSceneGravity{0.55f, 0.80f, 1.00f, 1};
inline constexpr SceneRgba kSceneForce{1.00f, 0.45f, 0.25f, 1};
inline constexpr SceneRgba kSceneMoment{1.00f, 0.80f, 0.15f, 1};
inline constexpr SceneRgba kSceneVelocity{0.45f, 0.95f, 0.55f, 1};
inline constexpr SceneRgba kSceneFit{1.00f, 0.88f, 0.45f, 1};
inline constexpr SceneRgba kSceneBoard{0.62f, 0.52f, 0.40f, 1};
inline constexpr SceneRgba kSceneMarker{0.97f, 0.97f, 0.97f, 1};
// Bodies in the plots' palette order (app/studio/plot.cpp's first three).
inline constexpr SceneRgba kSceneBody[3] = {
    {0.35f, 0.70f, 1.00f, 1}, {1.00f, 0.60f, 0.25f, 1}, {0.55f, 0.90f, 0.45f, 1}};

}  // namespace triax
