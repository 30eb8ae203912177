#include "render/camera.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace triax::render {
namespace {
constexpr float kDeg = static_cast<float>(M_PI / 180.0);

// The shortest rotation taking +y to `up` (exactly the identity for +y).
Eigen::Matrix3f up_turn(const Vec3f& up) {
  const float n = up.norm();
  if (!(n > 0) || up == Vec3f(0, 1, 0)) return Eigen::Matrix3f::Identity();
  return Eigen::Quaternionf::FromTwoVectors(Vec3f(0, 1, 0), up / n).toRotationMatrix();
}
}  // namespace

Mat4f look_at(const Vec3f& eye, const Vec3f& target, const Vec3f& up) {
  const Vec3f f = (target - eye).normalized();
  Vec3f s = f.cross(up);
  if (s.squaredNorm() < 1e-12f) s = f.cross(Vec3f(0, 0, 1));  // looking along up
  s.normalize();
  const Vec3f u = s.cross(f);
  Mat4f m = Mat4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Mat4f perspective(float fov_y, float aspect, float n, float f) {
  const float t = 1.0f / std::tan(fov_y / 2);
  Mat4f m = Mat4f::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2 * f * n / (n - f);
  m(3, 2) = -1;
  return m;
}

Vec3f OrbitCamera::eye() const {
  const float az = azimuth_deg * kDeg;
  const float el = std::clamp(elevation_deg, -89.0f, 89.0f) * kDeg;
  const Vec3f dir(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  return target + distance * (up_turn(up) * dir);
}

Mat4f OrbitCamera::view() const {
  return look_at(eye(), target, up_turn(up) * Vec3f(0, 1, 0));
}

Mat4f OrbitCamera::projection(float aspect, float scene_radius) const {
  const float r = std::max(scene_radius, 1e-6f);
  const float far_z = distance + 2 * r;
  const float near_z = std::max(distance - 2 * r, far_z * 1e-3f);
  return perspective(fov_y_deg * kDeg, aspect, near_z, far_z);
}

void OrbitCamera::fit(const Vec3f& box_min, const Vec3f& box_max, float aspect) {
  target = 0.5f * (box_min + box_max);
  const float radius = 0.5f * (box_max - box_min).norm();
  // The bounding sphere must fit the narrower of the two fields of view.
  const float half_y = 0.5f * fov_y_deg * kDeg;
  const float half_x = std::atan(std::tan(half_y) * aspect);
  const float half = std::min(half_y, half_x);
  distance = 1.02f * radius / std::sin(half);
}

void OrbitCamera::frame(const Vec3f& box_min, const Vec3f& box_max, float aspect, float margin) {
  target = 0.5f * (box_min + box_max);
  distance = 1;
  const Mat4f v = view();  // the direction only; the distance is what is solved for
  const Vec3f right = v.block<1, 3>(0, 0).transpose();
  const Vec3f upv = v.block<1, 3>(1, 0).transpose();
  const Vec3f fwd = -v.block<1, 3>(2, 0).transpose();
  const float ty = std::tan(0.5f * fov_y_deg * kDeg), tx = ty * aspect;
  float need = 0;
  for (int k = 0; k < 8; ++k) {
    const Vec3f c(k & 1 ? box_max.x() : box_min.x(), k & 2 ? box_max.y() : box_min.y(),
                  k & 4 ? box_max.z() : box_min.z());
    const Vec3f d = c - target;
    // In view at depth D + d.fwd: |d.right| <= tx (D + d.fwd), the same for up.
    need = std::max(
        {need, std::abs(d.dot(right)) / tx - d.dot(fwd), std::abs(d.dot(upv)) / ty - d.dot(fwd)});
  }
  const float size = std::max((box_max - box_min).norm(), 1e-6f);
  distance = std::max(need * (1 + margin), 0.05f * size);
}

void OrbitCamera::orbit(float d_az, float d_el) {
  azimuth_deg = std::fmod(azimuth_deg + d_az, 360.0f);
  elevation_deg = std::clamp(elevation_deg + d_el, -89.0f, 89.0f);
}

void OrbitCamera::zoom(float factor) {
  if (factor > 0) distance = std::max(distance / factor, 1e-4f);
}

void OrbitCamera::pan(float dx, float dy) {
  const Mat4f v = view();
  const Vec3f right = v.block<1, 3>(0, 0).transpose();
  const Vec3f up = v.block<1, 3>(1, 0).transpose();
  const float h = 2 * distance * std::tan(0.5f * fov_y_deg * kDeg);
  target += (-dx * right + dy * up) * h;
}

}  // namespace triax::render
