#include "render/backend_glfw.hpp"

#include <glad/gl.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

namespace triax::render {

GlfwBackend::GlfwBackend(GLFWwindow* window) : window_(window) {
  if (!window_) throw RenderError("GLFW back end: no window");
  glfwMakeContextCurrent(window_);
  load_gl(reinterpret_cast<GlProcLoader>(glfwGetProcAddress));
  renderer_ = std::make_unique<Renderer>();
}

std::unique_ptr<GlfwBackend> GlfwBackend::create(int width, int height, bool visible,
                                                 const char* title) {
  if (!glfwInit()) {
    const char* msg = nullptr;
    glfwGetError(&msg);
    throw RenderError(std::string("GLFW cannot start (no display? use the osmesa back end): ") +
                      (msg ? msg : "unknown error"));
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  GLFWwindow* w = glfwCreateWindow(width, height, title, nullptr, nullptr);
  if (!w) {
    const char* msg = nullptr;
    glfwGetError(&msg);
    glfwTerminate();
    throw RenderError(std::string("GLFW cannot open a GL 3.3 core window: ") +
                      (msg ? msg : "unknown error"));
  }
  std::unique_ptr<GlfwBackend> b;
  try {
    b = std::make_unique<GlfwBackend>(w);
  } catch (...) {
    glfwDestroyWindow(w);
    glfwTerminate();
    throw;
  }
  b->owns_window_ = true;
  return b;
}

GlfwBackend::~GlfwBackend() {
  glfwMakeContextCurrent(window_);
  renderer_.reset();
  if (owns_window_) {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
}

int GlfwBackend::width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}

int GlfwBackend::height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return h;
}

void GlfwBackend::resize(int width, int height) {
  glfwSetWindowSize(window_, width, height);
}

void GlfwBackend::draw(const Scene& scene, const OrbitCamera& camera) {
  glfwMakeContextCurrent(window_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  renderer_->draw(scene, camera, width(), height());
}

Image GlfwBackend::read_pixels() {
  glfwMakeContextCurrent(window_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);  // the frame just drawn, before swap_buffers
  return read_framebuffer(width(), height());
}

void GlfwBackend::swap_buffers() {
  glfwSwapBuffers(window_);
}

}  // namespace triax::render
