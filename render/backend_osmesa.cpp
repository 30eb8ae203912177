#include "render/backend_osmesa.hpp"

// glad first: GL/osmesa.h includes GL/gl.h.
#include <glad/gl.h>

#include <GL/osmesa.h>

namespace triax::render {

OsMesaBackend::OsMesaBackend(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw RenderError("OSMesa: frame size must be positive");
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) throw RenderError("OSMesa: cannot create a GL 3.3 core context");
  context_ = ctx;
  try {
    make_current();
    load_gl(reinterpret_cast<GlProcLoader>(OSMesaGetProcAddress));
    renderer_ = std::make_unique<Renderer>();
  } catch (...) {
    OSMesaDestroyContext(ctx);
    throw;
  }
}

OsMesaBackend::~OsMesaBackend() {
  make_current();
  renderer_.reset();  // GL objects go while their context is current
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsMesaBackend::make_current() {
  buffer_.resize(static_cast<size_t>(width_) * height_ * 4);
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width_, height_)) {
    throw RenderError("OSMesa: cannot make the context current");
  }
}

void OsMesaBackend::resize(int width, int height) {
  if (width <= 0 || height <= 0) throw RenderError("OSMesa: frame size must be positive");
  width_ = width;
  height_ = height;
  make_current();
}

void OsMesaBackend::draw(const Scene& scene, const OrbitCamera& camera) {
  make_current();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  renderer_->draw(scene, camera, width_, height_);
}

Image OsMesaBackend::read_pixels() {
  make_current();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return read_framebuffer(width_, height_);
}

}  // namespace triax::render
