// A back end without GL: records the scene and the counts a GL back end would draw, and
// "reads back" a frame filled with the background colour. For tests of scene logic.
#pragma once
#include "render/backend.hpp"

namespace triax::render {

class NullBackend : public Backend {
 public:
  NullBackend(int width, int height) : width_(width), height_(height) {}
  std::string_view name() const override { return "null"; }
  int width() const override { return width_; }
  int height() const override { return height_; }
  void resize(int width, int height) override { width_ = width, height_ = height; }
  void draw(const Scene& scene, const OrbitCamera& camera) override;
  Image read_pixels() override;
  const FrameStats& last_stats() const override { return stats_; }

  const Scene& last_scene() const { return scene_; }
  const OrbitCamera& last_camera() const { return camera_; }
  size_t frames_drawn() const { return frames_; }

 private:
  int width_, height_;
  Scene scene_;
  OrbitCamera camera_;
  FrameStats stats_;
  size_t frames_ = 0;
};

}  // namespace triax::render
