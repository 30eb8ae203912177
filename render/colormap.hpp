// Colour maps (perceptually ordered tables, linearly interpolated) and the scale a colour
// bar shows. Values outside [min, max] clamp to the ends.
#pragma once
#include <string>
#include <string_view>

#include "render/color.hpp"

namespace triax::render {

enum class ColorMapKind { Viridis, Plasma, Inferno, CoolWarm };

// t in [0, 1] (clamped) to a colour of the map.
Color sample_colormap(ColorMapKind map, double t);
std::string_view colormap_name(ColorMapKind map);

// What a colour bar displays: the map, the value range and a title with units.
struct ColorScale {
  ColorMapKind map = ColorMapKind::Viridis;
  double min = 0, max = 1;
  std::string title;  // e.g. "radius (mm)"
  // The part of the map the range spans (e.g. skip a map's near-black start).
  float map_from = 0, map_to = 1;

  // Position of `value` in [0, 1] within the range (0.5 when the range is empty).
  double normalized(double value) const;
  Color color(double value) const {
    return sample_colormap(map, map_from + normalized(value) * (map_to - map_from));
  }
};

}  // namespace triax::render
