// Off-screen back end: a Mesa OSMesa context (GL core profile >= 3.3, software llvmpipe)
// rendering into memory. Needs no X server and no DISPLAY; LP_NUM_THREADS sets the
// rasteriser threads.
#pragma once
#include <memory>
#include <vector>

#include "render/backend.hpp"
#include "render/gl_renderer.hpp"

namespace triax::render {

class OsMesaBackend : public Backend {
 public:
  OsMesaBackend(int width, int height);  // throws RenderError when no context can be made
  ~OsMesaBackend() override;
  OsMesaBackend(const OsMesaBackend&) = delete;
  OsMesaBackend& operator=(const OsMesaBackend&) = delete;

  std::string_view name() const override { return "osmesa"; }
  int width() const override { return width_; }
  int height() const override { return height_; }
  void resize(int width, int height) override;
  void draw(const Scene& scene, const OrbitCamera& camera) override;
  Image read_pixels() override;
  const FrameStats& last_stats() const override { return renderer_->last_stats(); }

  // Makes this context current on the calling thread (done by draw/read_pixels too); for
  // callers that issue their own GL (e.g. an OffscreenTarget in tests).
  void make_current();
  Renderer& renderer() { return *renderer_; }

 private:
  int width_, height_;
  void* context_ = nullptr;  // OSMesaContext
  std::vector<uint8_t> buffer_;
  std::unique_ptr<Renderer> renderer_;
};

}  // namespace triax::render
