// A linear RGBA colour in [0, 1] per channel, the unit every part of the renderer uses.
#pragma once
#include <cstdint>

namespace triax::render {

struct Color {
  float r = 0, g = 0, b = 0, a = 1;
};

inline bool operator==(const Color& x, const Color& y) {
  return x.r == y.r && x.g == y.g && x.b == y.b && x.a == y.a;
}

// 8-bit value a colour channel becomes in an RGBA8 framebuffer (round to nearest).
inline uint8_t to_byte(float c) {
  c = c < 0 ? 0 : (c > 1 ? 1 : c);
  return static_cast<uint8_t>(c * 255.0f + 0.5f);
}

}  // namespace triax::render
