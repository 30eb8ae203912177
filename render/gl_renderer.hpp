// The OpenGL 3.3 core drawing of a Scene: instanced sphere impostors (one quad per sphere,
// ray-sphere intersection and gl_FragDepth in the fragment shader), force chains as
// camera-facing quads shaded like tubes, the wall box (translucent faces and/or edges) and
// the 2-D overlay (HUD, colour bars, legend).
//
// It draws into whatever framebuffer is bound (a window's, an OSMesa buffer, an
// OffscreenTarget), so the studio and the headless paths share every line of it. All calls
// must come from the thread whose GL context is current, after load_gl().
#pragma once
#include <memory>

#include "render/camera.hpp"
#include "render/frame_stats.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"

namespace triax::render {

using GlProc = void (*)();
using GlProcLoader = GlProc (*)(const char*);

// Loads the GL entry points (glad2) for the current context: pass glfwGetProcAddress or
// OSMesaGetProcAddress. Throws RenderError when the context lacks GL 3.3 core.
void load_gl(GlProcLoader loader);

// Pixel rectangle to draw into, origin bottom left (GL convention).
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;
};

class Renderer {
 public:
  Renderer();  // compiles the shaders; needs a current context and load_gl()
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Clears the viewport to the scene background and draws the scene.
  void draw(const Scene& scene, const OrbitCamera& camera, const Viewport& viewport);
  void draw(const Scene& scene, const OrbitCamera& camera, int width, int height) {
    draw(scene, camera, Viewport{0, 0, width, height});
  }
  const FrameStats& last_stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// glReadPixels of the bound framebuffer (RGBA8, bottom-up rows).
Image read_framebuffer(int width, int height);

}  // namespace triax::render
