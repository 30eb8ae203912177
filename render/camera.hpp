// An orbit camera around a target, y up (the sample's axial direction), and the
// look-at / perspective matrices it produces (OpenGL conventions, column vectors).
#pragma once
#include <Eigen/Core>

namespace triax::render {

using Vec3f = Eigen::Vector3f;
using Mat4f = Eigen::Matrix4f;

Mat4f look_at(const Vec3f& eye, const Vec3f& target, const Vec3f& up);
// fov_y in radians; maps view-space z in [-near, -far] to NDC [-1, 1].
Mat4f perspective(float fov_y, float aspect, float near_z, float far_z);

struct OrbitCamera {
  float azimuth_deg = 30;    // around up, 0 looks along -z (eye on +z)
  float elevation_deg = 20;  // above the plane across up, clamped to (-89, 89)
  float distance = 5;        // eye to target (m)
  Vec3f target = Vec3f::Zero();
  float fov_y_deg = 35;
  // The picture's up (unit): +y, or against a lesson's tilted gravity so that its board
  // shows tilted. Azimuth and elevation are about it (the shortest turn from +y).
  Vec3f up = Vec3f(0, 1, 0);

  Vec3f eye() const;
  Mat4f view() const;
  // Near/far planes are set from the distance and `scene_radius` so depth stays precise.
  Mat4f projection(float aspect, float scene_radius) const;

  // Frame an axis-aligned box: target at its centre, distance so it fits the view.
  void fit(const Vec3f& box_min, const Vec3f& box_max, float aspect);
  // Frame a box tightly from the current direction: target at its centre, the nearest
  // distance at which its eight corners are inside the view, times (1 + margin).
  void frame(const Vec3f& box_min, const Vec3f& box_max, float aspect, float margin = 0.08f);
  // Mouse helpers for the studio: degrees, a zoom factor (>1 moves closer), pan in
  // fractions of the view height.
  void orbit(float d_azimuth_deg, float d_elevation_deg);
  void zoom(float factor);
  void pan(float dx, float dy);
};

}  // namespace triax::render
