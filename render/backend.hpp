// The small interface every back end offers: draw a Scene with a camera into its own
// framebuffer of a given size, read the pixels back. OSMesa (off-screen, no X or DISPLAY),
// GLFW (a window, on screen) and a null back end that only records what it would draw.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "render/camera.hpp"
#include "render/frame_stats.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"

namespace triax::render {

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string_view name() const = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual void resize(int width, int height) = 0;
  virtual void draw(const Scene& scene, const OrbitCamera& camera) = 0;
  virtual Image read_pixels() = 0;  // the last drawn frame, RGBA8
  virtual const FrameStats& last_stats() const = 0;
};

enum class BackendKind { OsMesa, Glfw, Null };
std::optional<BackendKind> parse_backend(std::string_view s);  // "osmesa", "glfw", "null"

// Throws RenderError when the back end cannot start (e.g. GLFW without a display).
std::unique_ptr<Backend> make_backend(BackendKind kind, int width, int height);

}  // namespace triax::render
