// A framebuffer object with an RGBA8 colour texture and a depth buffer: the studio renders
// the 3-D view into it and shows color_texture() in an ImGui window (flip v: the texture's
// first row is the bottom of the picture).
#pragma once
#include "render/image.hpp"

namespace triax::render {

class OffscreenTarget {
 public:
  OffscreenTarget(int width, int height);  // needs a current context and load_gl()
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  void resize(int width, int height);  // no-op when unchanged
  void bind() const;                   // draw into it (also sets the viewport)
  static void unbind();                // back to the default framebuffer (0)
  unsigned color_texture() const { return color_; }
  int width() const { return width_; }
  int height() const { return height_; }
  Image read_pixels() const;  // binds, reads, rebinds the previous framebuffer

 private:
  void create();
  void destroy();
  int width_, height_;
  unsigned fbo_ = 0, color_ = 0, depth_ = 0;
};

}  // namespace triax::render
