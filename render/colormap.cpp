#include "render/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace triax::render {
namespace {

using Table = std::array<std::array<float, 3>, 9>;

// Nine evenly spaced samples of each matplotlib map (enough for smooth gradients).
constexpr Table kViridis = {{{0.267f, 0.005f, 0.329f},
                             {0.282f, 0.156f, 0.470f},
                             {0.244f, 0.289f, 0.538f},
                             {0.190f, 0.407f, 0.556f},
                             {0.149f, 0.511f, 0.557f},
                             {0.122f, 0.616f, 0.537f},
                             {0.208f, 0.718f, 0.473f},
                             {0.478f, 0.821f, 0.318f},
                             {0.993f, 0.906f, 0.144f}}};
constexpr Table kPlasma = {{{0.050f, 0.030f, 0.528f},
                            {0.294f, 0.012f, 0.631f},
                            {0.492f, 0.012f, 0.658f},
                            {0.665f, 0.139f, 0.585f},
                            {0.798f, 0.280f, 0.470f},
                            {0.902f, 0.425f, 0.360f},
                            {0.973f, 0.586f, 0.252f},
                            {0.993f, 0.772f, 0.155f},
                            {0.940f, 0.975f, 0.131f}}};
constexpr Table kInferno = {{{0.001f, 0.000f, 0.014f},
                             {0.122f, 0.047f, 0.283f},
                             {0.320f, 0.060f, 0.430f},
                             {0.512f, 0.125f, 0.423f},
                             {0.706f, 0.212f, 0.348f},
                             {0.866f, 0.318f, 0.227f},
                             {0.966f, 0.494f, 0.078f},
                             {0.982f, 0.709f, 0.162f},
                             {0.988f, 0.998f, 0.645f}}};
// Moreland's diverging cool-warm map.
constexpr Table kCoolWarm = {{{0.230f, 0.299f, 0.754f},
                              {0.353f, 0.472f, 0.887f},
                              {0.486f, 0.631f, 0.976f},
                              {0.625f, 0.759f, 0.999f},
                              {0.865f, 0.865f, 0.865f},
                              {0.958f, 0.722f, 0.620f},
                              {0.958f, 0.604f, 0.483f},
                              {0.885f, 0.406f, 0.318f},
                              {0.706f, 0.016f, 0.150f}}};

const Table& table(ColorMapKind map) {
  switch (map) {
    case ColorMapKind::Plasma:
      return kPlasma;
    case ColorMapKind::Inferno:
      return kInferno;
    case ColorMapKind::CoolWarm:
      return kCoolWarm;
    case ColorMapKind::Viridis:
      break;
  }
  return kViridis;
}

}  // namespace

Color sample_colormap(ColorMapKind map, double t) {
  const Table& tab = table(map);
  if (!std::isfinite(t)) t = 0;
  t = std::clamp(t, 0.0, 1.0);
  const double x = t * (tab.size() - 1);
  const size_t i = std::min(static_cast<size_t>(x), tab.size() - 2);
  const float f = static_cast<float>(x - i);
  Color c;
  c.r = tab[i][0] + f * (tab[i + 1][0] - tab[i][0]);
  c.g = tab[i][1] + f * (tab[i + 1][1] - tab[i][1]);
  c.b = tab[i][2] + f * (tab[i + 1][2] - tab[i][2]);
  return c;
}

std::string_view colormap_name(ColorMapKind map) {
  switch (map) {
    case ColorMapKind::Plasma:
      return "plasma";
    case ColorMapKind::Inferno:
      return "inferno";
    case ColorMapKind::CoolWarm:
      return "coolwarm";
    case ColorMapKind::Viridis:
      break;
  }
  return "viridis";
}

double ColorScale::normalized(double value) const {
  const double span = max - min;
  if (!(span > 0) || !std::isfinite(value)) return 0.5;
  return std::clamp((value - min) / span, 0.0, 1.0);
}

}  // namespace triax::render
