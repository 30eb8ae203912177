// On-screen back end: draws into a GLFW window's default framebuffer. The studio makes
// its own window (with ImGui); it can either wrap it here, or use Renderer directly with
// an OffscreenTarget to show the view inside an ImGui window.
#pragma once
#include <memory>

#include "render/backend.hpp"
#include "render/gl_renderer.hpp"

struct GLFWwindow;

namespace triax::render {

class GlfwBackend : public Backend {
 public:
  // Wraps a window the caller owns; its context is made current and GL is loaded.
  explicit GlfwBackend(GLFWwindow* window);
  // Opens its own window (GL 3.3 core; hidden unless `visible`). Needs a display; throws
  // RenderError otherwise.
  static std::unique_ptr<GlfwBackend> create(int width, int height, bool visible,
                                             const char* title);
  ~GlfwBackend() override;
  GlfwBackend(const GlfwBackend&) = delete;
  GlfwBackend& operator=(const GlfwBackend&) = delete;

  std::string_view name() const override { return "glfw"; }
  int width() const override;  // framebuffer pixels
  int height() const override;
  void resize(int width, int height) override;  // resizes the window
  void draw(const Scene& scene, const OrbitCamera& camera) override;
  Image read_pixels() override;
  const FrameStats& last_stats() const override { return renderer_->last_stats(); }

  void swap_buffers();
  GLFWwindow* window() const { return window_; }
  Renderer& renderer() { return *renderer_; }

 private:
  GLFWwindow* window_ = nullptr;
  bool owns_window_ = false;
  std::unique_ptr<Renderer> renderer_;
};

}  // namespace triax::render
