#include "render/backend_null.hpp"

#include "render/backend_glfw.hpp"
#include "render/backend_osmesa.hpp"

namespace triax::render {

void NullBackend::draw(const Scene& scene, const OrbitCamera& camera) {
  scene_ = scene;
  camera_ = camera;
  stats_ = count_scene(scene, width_, height_);
  ++frames_;
}

Image NullBackend::read_pixels() {
  Image img;
  img.width = width_;
  img.height = height_;
  img.bottom_up = true;
  img.rgba.resize(static_cast<size_t>(width_) * height_ * 4);
  const Color& c = scene_.background;
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    img.rgba[i] = to_byte(c.r), img.rgba[i + 1] = to_byte(c.g);
    img.rgba[i + 2] = to_byte(c.b), img.rgba[i + 3] = to_byte(c.a);
  }
  return img;
}

std::optional<BackendKind> parse_backend(std::string_view s) {
  if (s == "osmesa") return BackendKind::OsMesa;
  if (s == "glfw") return BackendKind::Glfw;
  if (s == "null") return BackendKind::Null;
  return std::nullopt;
}

std::unique_ptr<Backend> make_backend(BackendKind kind, int width, int height) {
  if (width <= 0 || height <= 0) throw RenderError("frame size must be positive");
  switch (kind) {
    case BackendKind::OsMesa:
      return std::make_unique<OsMesaBackend>(width, height);
    case BackendKind::Glfw:
      return GlfwBackend::create(width, height, false, "triax");
    case BackendKind::Null:
      break;
  }
  return std::make_unique<NullBackend>(width, height);
}

}  // namespace triax::render
