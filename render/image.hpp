// An RGBA8 image as read back from a framebuffer, and PNG output through stb.
#pragma once
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace triax::render {

// Errors of the render layer (GL context, files, ffmpeg) with a readable message.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4
  bool bottom_up = true;      // GL order: first row is the bottom of the picture

  // Pixel at column x, row y counted from the TOP of the picture, whatever the storage.
  std::array<uint8_t, 4> pixel(int x, int y) const;
  // The same picture with rows stored the other way round.
  Image flipped() const;
};

// Writes a PNG (top row first in the file, as viewers expect); throws RenderError.
void write_png(const std::string& path, const Image& img);

}  // namespace triax::render
