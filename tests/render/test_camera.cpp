// Orbit camera and matrix conventions.
#include <gtest/gtest.h>

#include <cmath>

#include "render/camera.hpp"

using namespace triax::render;

namespace {
Eigen::Vector3f project(const Mat4f& m, const Vec3f& p) {
  const Eigen::Vector4f c = m * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
  return c.head<3>() / c.w();
}
}  // namespace

TEST(Camera, LookAtPutsEyeAtOriginLookingDownMinusZ) {
  const Vec3f eye(1, 2, 3), target(4, 2, -1);
  const Mat4f v = look_at(eye, target, Vec3f(0, 1, 0));
  EXPECT_TRUE((v * Eigen::Vector4f(1, 2, 3, 1)).isApprox(Eigen::Vector4f(0, 0, 0, 1)));
  const Eigen::Vector4f t = v * Eigen::Vector4f(4, 2, -1, 1);
  EXPECT_NEAR(t.x(), 0, 1e-5);
  EXPECT_NEAR(t.y(), 0, 1e-5);
  EXPECT_NEAR(t.z(), -5, 1e-5);  // |target - eye| = 5
  // Rigid: the rotation block is orthonormal.
  const Eigen::Matrix3f r = v.block<3, 3>(0, 0);
  EXPECT_TRUE((r * r.transpose()).isApprox(Eigen::Matrix3f::Identity(), 1e-5f));
}

TEST(Camera, PerspectiveMapsNearAndFarToTheNdcEnds) {
  const Mat4f p = perspective(static_cast<float>(M_PI / 2), 2.0f, 1.0f, 10.0f);
  EXPECT_NEAR(project(p, Vec3f(0, 0, -1)).z(), -1, 1e-5);
  EXPECT_NEAR(project(p, Vec3f(0, 0, -10)).z(), 1, 1e-5);
  // 90 degree vertical field: y = -z is the top edge; aspect 2 halves x.
  EXPECT_NEAR(project(p, Vec3f(0, 3, -3)).y(), 1, 1e-5);
  EXPECT_NEAR(project(p, Vec3f(3, 0, -3)).x(), 0.5, 1e-5);
}

TEST(Camera, OrbitAnglesPlaceTheEye) {
  OrbitCamera c;
  c.target = Vec3f(1, 1, 1);
  c.distance = 4;
  c.azimuth_deg = 0;
  c.elevation_deg = 0;
  EXPECT_TRUE(c.eye().isApprox(Vec3f(1, 1, 5)));
  c.azimuth_deg = 90;
  EXPECT_TRUE(c.eye().isApprox(Vec3f(5, 1, 1), 1e-5f));
  c.elevation_deg = 90;  // clamped below the pole so look_at stays defined
  EXPECT_LT(c.eye().y(), 5.0f);
  EXPECT_GT(c.eye().y(), 4.9f);
  c.orbit(0, 30);
  EXPECT_FLOAT_EQ(c.elevation_deg, 89.0f);
  c.zoom(2);
  EXPECT_FLOAT_EQ(c.distance, 2.0f);
}

TEST(Camera, FitKeepsTheWholeBoxInView) {
  const Vec3f lo(0, 0, 0), hi(2, 4, 2);
  for (float aspect : {16.0f / 9, 0.5f}) {
    for (float az : {0.0f, 35.0f, 120.0f}) {
      OrbitCamera c;
      c.azimuth_deg = az;
      c.elevation_deg = 20;
      c.fit(lo, hi, aspect);
      const Mat4f m = c.projection(aspect, 0.5f * (hi - lo).norm()) * c.view();
      for (int k = 0; k < 8; ++k) {
        const Vec3f p(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
        const Vec3f n = project(m, p);
        EXPECT_LE(std::abs(n.x()), 1.0f) << "aspect " << aspect << " az " << az;
        EXPECT_LE(std::abs(n.y()), 1.0f);
        EXPECT_GT(n.z(), -1.0f);
        EXPECT_LT(n.z(), 1.0f);
      }
    }
  }
}

TEST(Camera, PanMovesTheTargetInTheViewPlane) {
  OrbitCamera c;
  c.azimuth_deg = 0;
  c.elevation_deg = 0;
  c.distance = 10;
  c.pan(0.1f, 0);
  EXPECT_LT(c.target.x(), 0);  // dragging right moves the scene right: target goes left
  EXPECT_NEAR(c.target.y(), 0, 1e-6);
  EXPECT_NEAR(c.target.z(), 0, 1e-6);
}
