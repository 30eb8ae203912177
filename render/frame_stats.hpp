// What a back end drew for one frame; the null back end reports the same numbers without
// GL, which is how scene logic is tested on machines with no GL at all.
#pragma once
#include <cstddef>

namespace triax::render {

struct Scene;

struct FrameStats {
  size_t spheres = 0;
  size_t segments = 0;           // force-chain segments
  size_t box_edges = 0;          // 12 when the wall box is drawn
  size_t box_faces = 0;          // 6 when translucent
  size_t overlay_triangles = 0;  // HUD text, colour bars, legend
  size_t color_bars = 0;
  size_t hud_lines = 0;
  int width = 0, height = 0;
};

FrameStats count_scene(const Scene& scene, int width, int height);

}  // namespace triax::render
