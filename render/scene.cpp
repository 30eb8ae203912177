#include "render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace triax::render {

std::string_view to_string(View v) {
  switch (v) {
    case View::Forces:
      return "forces";
    case View::Both:
      return "both";
    case View::Spheres:
      break;
  }
  return "spheres";
}

std::optional<View> parse_view(std::string_view s) {
  for (View v : {View::Spheres, View::Forces, View::Both}) {
    if (s == to_string(v)) return v;
  }
  return std::nullopt;
}

void snapshot_box(const Snapshot& s, Vec3f& mn, Vec3f& mx) {
  bool walls_set = true;
  for (int axis = 0; axis < 3; ++axis) {
    const double lo = s.walls[2 * axis].position, hi = s.walls[2 * axis + 1].position;
    mn[axis] = static_cast<float>(lo);
    mx[axis] = static_cast<float>(hi);
    if (!(hi > lo)) walls_set = false;
  }
  if (walls_set) return;
  mn.setConstant(std::numeric_limits<float>::max());
  mx.setConstant(std::numeric_limits<float>::lowest());
  for (size_t i = 0; i < s.positions.size(); ++i) {
    const float r = i < s.radii.size() ? static_cast<float>(s.radii[i]) : 0.0f;
    const Vec3f p = s.positions[i].cast<float>();
    mn = mn.cwiseMin(p - Vec3f::Constant(r));
    mx = mx.cwiseMax(p + Vec3f::Constant(r));
  }
  if (s.positions.empty()) {
    mn.setConstant(-1);
    mx.setConstant(1);
  }
}

std::vector<std::string> hud_lines(const Snapshot& s) {
  char buf[160];
  std::vector<std::string> out;
  std::snprintf(buf, sizeof buf, "step %lld   t = %.4g s%s%s", static_cast<long long>(s.step),
                s.time, s.test.stage.empty() ? "" : "   stage: ", s.test.stage.c_str());
  out.emplace_back(buf);
  std::snprintf(buf, sizeof buf, "axial strain %.3f %%   volumetric %.3f %%",
                s.test.axial_strain * 100, s.test.volumetric_strain * 100);
  out.emplace_back(buf);
  std::snprintf(buf, sizeof buf, "q = %.1f kPa   sigma3 = %.1f kPa", s.test.deviator / 1e3,
                s.test.sigma3 / 1e3);
  out.emplace_back(buf);
  std::snprintf(buf, sizeof buf, "%zu spheres   %zu contacts", s.positions.size(),
                s.contacts.size());
  out.emplace_back(buf);
  return out;
}

ColorScale sphere_color_scale(ColorMode mode, const std::vector<double>& values,
                              const SceneOptions& opt) {
  ColorScale sc;
  switch (mode) {
    case ColorMode::Radius:
      sc.map = ColorMapKind::Viridis;
      sc.title = "radius (mm)";
      break;
    case ColorMode::Displacement:
      sc.map = ColorMapKind::Plasma;
      sc.title = "displacement (mm)";
      break;
    case ColorMode::Rotation:
      sc.map = ColorMapKind::Plasma;
      sc.title = "rotation (deg)";
      break;
    case ColorMode::Rolling:
      sc.map = ColorMapKind::CoolWarm;
      sc.title = "rolling |M|/(eta r Fn)";
      break;
  }
  double lo = 0, hi = 1;
  if (mode == ColorMode::Rolling) {
    lo = 0, hi = 1;  // a ratio with a meaning at 1 (plastic): never auto-scaled
  } else if (!values.empty()) {
    const auto [a, b] = std::minmax_element(values.begin(), values.end());
    // Displacement and rotation start at zero so colours compare across frames.
    lo = mode == ColorMode::Radius ? *a : 0.0;
    hi = *b;
  }
  if (opt.color_min) lo = *opt.color_min;
  if (opt.color_max) hi = *opt.color_max;
  sc.min = lo;
  sc.max = hi;
  return sc;
}

namespace {

bool clipped(const ClipPlane& c, const Vec3f& p) {
  return c.enabled && c.normal.dot(p) > c.offset;
}

void add_chains(const Snapshot& s, const SceneOptions& opt, double mean_radius, Scene& scene) {
  const size_t n = s.positions.size();
  double sum = 0, fmax = 0;
  for (const SnapshotContact& c : s.contacts) {
    sum += c.fn;
    fmax = std::max(fmax, c.fn);
  }
  if (s.contacts.empty() || !(fmax > 0)) return;
  const double mean = sum / s.contacts.size();
  const double threshold = opt.chain_threshold * mean;
  const double ref = opt.chain_force_ref > 0 ? opt.chain_force_ref : fmax;

  ColorScale sc;
  sc.map = ColorMapKind::Inferno;
  // The part of the map that shows on the theme's background (theme.hpp).
  sc.map_from = opt.theme->chain_map_from;
  sc.map_to = opt.theme->chain_map_to;
  const bool kilo = ref >= 1e3;
  const double unit = kilo ? 1e-3 : 1.0;
  sc.title = kilo ? "|Fn| (kN)" : "|Fn| (N)";
  sc.min = std::min(threshold, ref) * unit;
  sc.max = ref * unit;

  for (const SnapshotContact& c : s.contacts) {
    if (c.a >= n || c.b >= n || c.fn < threshold || !(c.fn > 0)) continue;
    const Vec3f a = s.positions[c.a].cast<float>(), b = s.positions[c.b].cast<float>();
    if (clipped(opt.clip, a) || clipped(opt.clip, b)) continue;
    Segment seg;
    seg.a = a;
    seg.b = b;
    const double w = opt.chain_width * mean_radius * (c.fn / ref);
    seg.width = static_cast<float>(std::max(w, opt.chain_min_width * mean_radius));
    if (opt.chain_coloring == ChainColoring::State) {
      seg.color = c.sliding                  ? kSlidingColor
                  : c.rolling_ratio >= 0.999 ? kRollingPlasticColor
                                             : kElasticColor;
    } else {
      seg.color = sc.color(c.fn * unit);
    }
    scene.segments.push_back(seg);
  }
  if (opt.chain_coloring == ChainColoring::State) {
    scene.legend = {{kSlidingColor, "sliding"},
                    {kRollingPlasticColor, "rolling-plastic"},
                    {kElasticColor, "elastic"}};
  } else if (opt.color_bar) {
    scene.color_bars.push_back(sc);
  }
}

}  // namespace

Scene build_scene(const Snapshot& s, const Snapshot* reference, const SceneOptions& opt) {
  Scene scene;
  scene.theme = opt.theme;
  scene.background = opt.theme->clear;
  scene.box.face = opt.theme->wall_face;
  scene.box.edge = opt.theme->wall_edge;
  const size_t n = s.positions.size();
  double mean_radius = 0;
  for (size_t i = 0; i < n && i < s.radii.size(); ++i) mean_radius += s.radii[i];
  mean_radius = n ? mean_radius / n : 0;

  if (opt.view != View::Forces) {
    const std::vector<double> values = sphere_scalars(s, reference, opt.color);
    const ColorScale sc = sphere_color_scale(opt.color, values, opt);
    const float scale = opt.view == View::Both ? opt.both_sphere_scale : 1.0f;
    scene.spheres.reserve(n);
    for (size_t i = 0; i < n; ++i) {
      const Vec3f c = s.positions[i].cast<float>();
      if (clipped(opt.clip, c)) continue;
      SphereInstance inst;
      inst.centre = c;
      inst.radius = scale * (i < s.radii.size() ? static_cast<float>(s.radii[i]) : 0.0f);
      inst.color = opt.sphere_tint ? *opt.sphere_tint : sc.color(values[i]);
      inst.id = static_cast<uint32_t>(i);
      scene.spheres.push_back(inst);
    }
    if (opt.color_bar && !opt.sphere_tint) scene.color_bars.push_back(sc);
  }
  if (opt.view != View::Spheres) add_chains(s, opt, mean_radius, scene);

  snapshot_box(s, scene.box.min, scene.box.max);
  scene.box.style = opt.walls;
  scene.box.visible = opt.walls != WallStyle::None;
  scene.bounds_min = scene.box.min;
  scene.bounds_max = scene.box.max;
  for (const SphereInstance& sp : scene.spheres) {
    scene.bounds_min = scene.bounds_min.cwiseMin(sp.centre - Vec3f::Constant(sp.radius));
    scene.bounds_max = scene.bounds_max.cwiseMax(sp.centre + Vec3f::Constant(sp.radius));
  }

  if (opt.hud) {
    scene.hud = hud_lines(s);
    scene.hud.insert(scene.hud.end(), opt.extra_hud.begin(), opt.extra_hud.end());
  }
  return scene;
}

}  // namespace triax::render
