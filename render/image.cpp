#include "render/image.hpp"

#include <cstring>

#include <stb_image_write.h>

namespace triax::render {

std::array<uint8_t, 4> Image::pixel(int x, int y) const {
  const int row = bottom_up ? height - 1 - y : y;
  const uint8_t* p = rgba.data() + (static_cast<size_t>(row) * width + x) * 4;
  return {p[0], p[1], p[2], p[3]};
}

Image Image::flipped() const {
  Image out;
  out.width = width;
  out.height = height;
  out.bottom_up = !bottom_up;
  out.rgba.resize(rgba.size());
  const size_t stride = static_cast<size_t>(width) * 4;
  for (int y = 0; y < height; ++y) {
    std::memcpy(out.rgba.data() + y * stride, rgba.data() + (height - 1 - y) * stride, stride);
  }
  return out;
}

void write_png(const std::string& path, const Image& img) {
  if (img.width <= 0 || img.height <= 0 ||
      img.rgba.size() != static_cast<size_t>(img.width) * img.height * 4) {
    throw RenderError("write_png: empty or inconsistent image for " + path);
  }
  // Flip a copy rather than stb's process-wide stbi_flip_vertically_on_write flag.
  const Image top = img.bottom_up ? img.flipped() : Image{};
  const Image& src = img.bottom_up ? top : img;
  if (!stbi_write_png(path.c_str(), src.width, src.height, 4, src.rgba.data(), src.width * 4)) {
    throw RenderError("cannot write PNG " + path + " (directory missing or not writable?)");
  }
}

}  // namespace triax::render
