// Reading back the default framebuffer after ImGui has rendered (before the swap), and
// writing it as PNG (stb_image_write, rows flipped: GL is bottom-up).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace triax::studio {

// RGBA rows, bottom-up, of the framebuffer rectangle (x, y from the bottom-left).
std::vector<uint8_t> read_framebuffer(int x, int y, int width, int height);
// The whole back buffer to `path`. Returns false with `error` set on failure.
bool save_framebuffer_png(const std::string& path, int width, int height, std::string* error);

}  // namespace triax::studio
