#include "app/studio/screenshot.hpp"

#include <glad/gl.h>
#include <stb_image_write.h>

namespace triax::studio {

std::vector<uint8_t> read_framebuffer(int x, int y, int width, int height) {
  std::vector<uint8_t> px(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  return px;
}

bool save_framebuffer_png(const std::string& path, int width, int height, std::string* error) {
  std::vector<uint8_t> px = read_framebuffer(0, 0, width, height);
  for (size_t i = 3; i < px.size(); i += 4) px[i] = 255;  // opaque, whatever GL left in alpha
  stbi_flip_vertically_on_write(1);
  const int ok = stbi_write_png(path.c_str(), width, height, 4, px.data(), width * 4);
  stbi_flip_vertically_on_write(0);
  if (!ok && error) *error = "cannot write " + path;
  return ok != 0;
}

}  // namespace triax::studio
