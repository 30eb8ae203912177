#include "app/studio/view3d_panel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#ifdef TRIAX_STUDIO_HAVE_RENDER
#include <GLFW/glfw3.h>

#include "render/camera.hpp"
#include "render/gl_renderer.hpp"
#include "render/lesson_scene_renderer.hpp"
#include "render/offscreen_target.hpp"
#include "render/scene.hpp"
#endif

namespace triax::studio {

#ifdef TRIAX_STUDIO_HAVE_RENDER
struct View3DPanel::Gl {
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<render::OffscreenTarget> target;
  render::OrbitCamera camera;
  bool fitted = false;
  // What the cached image shows; any change re-renders.
  const Snapshot* snap = nullptr;
  const Snapshot* ref = nullptr;
  int width = 0, height = 0;
  int key_color = -1, key_view = -1;
  bool key_cut = false;
  float key_cut_offset = 0, key_threshold = 0, key_az = 0, key_el = 0, key_dist = 0;
  bool key_hud = true;
  std::string error;
  // The lesson view: its renderer and camera (eased towards each scene's framing).
  std::unique_ptr<render::LessonSceneRenderer> lesson;
  render::OrbitCamera lesson_camera;
  const LessonScene* key_scene = nullptr;
  float key_lesson_az = 0, key_lesson_el = 0;
};

namespace {
render::ColorMode to_render(ColorMode c) {
  switch (c) {
    case ColorMode::Radius:
      return render::ColorMode::Radius;
    case ColorMode::Displacement:
      return render::ColorMode::Displacement;
    case ColorMode::Rotation:
      return render::ColorMode::Rotation;
    case ColorMode::RollingMobilisation:
      return render::ColorMode::Rolling;
  }
  return render::ColorMode::Radius;
}
}  // namespace
#else
struct View3DPanel::Gl {};
#endif

View3DPanel::View3DPanel() = default;
View3DPanel::~View3DPanel() = default;
void View3DPanel::release_gl() {
  gl_.reset();
}

const char* color_mode_name(ColorMode m) {
  switch (m) {
    case ColorMode::Radius:
      return "radius";
    case ColorMode::Displacement:
      return "displacement";
    case ColorMode::Rotation:
      return "rotation";
    case ColorMode::RollingMobilisation:
      return "rolling mobilisation";
  }
  return "?";
}

ImU32 colormap(float t, int alpha) {
  // Five viridis stops, linearly interpolated.
  static constexpr float c[5][3] = {{0.267f, 0.005f, 0.329f},
                                    {0.230f, 0.322f, 0.546f},
                                    {0.128f, 0.567f, 0.551f},
                                    {0.369f, 0.789f, 0.383f},
                                    {0.993f, 0.906f, 0.144f}};
  t = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f) * 4.0f;
  const int i = std::min(static_cast<int>(t), 3);
  const float f = t - static_cast<float>(i);
  auto ch = [&](int k) {
    return static_cast<int>(255.0f * (c[i][k] + f * (c[i + 1][k] - c[i][k])));
  };
  return IM_COL32(ch(0), ch(1), ch(2), alpha);
}

void View3DPanel::draw_controls() {
  ImGui::SetNextItemWidth(150);
  int mode = static_cast<int>(color);
  if (ImGui::Combo("colour", &mode, "radius\0displacement\0rotation\0rolling mobilisation\0"))
    color = static_cast<ColorMode>(mode);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Sphere colour: radius; displacement or rotation since the start of shear;\n"
        "rolling mobilisation |M| / (eta r |Fn|) averaged over the sphere's contacts\n"
        "(1 = rolling-plastic)");
  ImGui::SameLine();
  ImGui::Checkbox("spheres", &show_spheres);
  ImGui::SameLine();
  ImGui::Checkbox("forces", &show_forces);
  ImGui::SameLine();
  ImGui::Checkbox("cut", &cutaway);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Cut-away: hide the spheres nearer the camera");
  if (show_forces) {
    ImGui::SetNextItemWidth(150);
    ImGui::SliderFloat("chain threshold", &force_threshold, 0.0f, 4.0f, "%.2f x mean");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Draw only contacts whose normal force exceeds this multiple of the mean");
    if (cutaway) ImGui::SameLine();
  }
  if (cutaway) {
    ImGui::SetNextItemWidth(120);
    ImGui::SliderFloat("cut plane", &cut, -1.0f, 1.0f, "%.2f");
  }
}

void View3DPanel::draw_lesson_controls() {
  ImGui::SetNextItemWidth(150);
  int mode = static_cast<int>(color);
  if (ImGui::Combo("colour", &mode, "radius\0displacement\0rotation\0rolling mobilisation\0"))
    color = static_cast<ColorMode>(mode);
  ImGui::SameLine();
  if (ImGui::Button("lesson's view")) {
    reset_lesson_view();
    zoom = 1;
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Back to the view the lesson frames (drag turns it, the wheel zooms)");
}

ImVec4 View3DPanel::draw_fallback(const Snapshot* snap, ImVec2 size) {
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  size.x = std::max(size.x, 50.0f);
  size.y = std::max(size.y, 50.0f);
  ImGui::InvisibleButton("view3d", size);
  const ImVec2 p1(p0.x + size.x, p0.y + size.y);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    azimuth -= io.MouseDelta.x * 0.01f;
    elevation = std::clamp(elevation + io.MouseDelta.y * 0.01f, -1.5f, 1.5f);
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0)
    zoom = std::clamp(zoom * std::pow(1.1f, io.MouseWheel), 0.2f, 8.0f);

  dl->AddRectFilled(p0, p1, IM_COL32(12, 14, 20, 255));
  const ImVec4 rect(p0.x, p0.y, p1.x, p1.y);
  if (!snap || snap->positions.empty()) {
    const char* t = "no sample yet: press Start (or open a results file)";
    const ImVec2 ts = ImGui::CalcTextSize(t);
    dl->AddText({(p0.x + p1.x - ts.x) * 0.5f, (p0.y + p1.y) * 0.5f}, IM_COL32(180, 180, 180, 255),
                t);
    return rect;
  }
  dl->PushClipRect(p0, p1, true);

  // Orbit camera around the box centre; y (axial) is up. Orthographic projection.
  Vec3 lo(snap->walls[0].position, snap->walls[2].position, snap->walls[4].position);
  Vec3 hi(snap->walls[1].position, snap->walls[3].position, snap->walls[5].position);
  if (!(hi.x() > lo.x() && hi.y() > lo.y() && hi.z() > lo.z())) {
    lo = Vec3::Constant(1e30);
    hi = Vec3::Constant(-1e30);
    for (const auto& p : snap->positions) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  const Vec3 centre = 0.5 * (lo + hi);
  const double ca = std::cos(azimuth), sa = std::sin(azimuth);
  const double ce = std::cos(elevation), se = std::sin(elevation);
  const Vec3 fwd(-ce * sa, -se, -ce * ca);  // camera looks along fwd
  const Vec3 right = Vec3(0, 1, 0).cross(-fwd).normalized();
  const Vec3 up = (-fwd).cross(right);
  const double extent = (hi - lo).norm();
  const float scale = static_cast<float>(std::min(size.x, size.y) / (1.1 * extent) * zoom);
  const ImVec2 mid((p0.x + p1.x) * 0.5f, (p0.y + p1.y) * 0.5f);
  auto project = [&](const Vec3& p, float* depth) {
    const Vec3 d = p - centre;
    if (depth) *depth = static_cast<float>(d.dot(fwd));
    return ImVec2(mid.x + scale * static_cast<float>(d.dot(right)),
                  mid.y - scale * static_cast<float>(d.dot(up)));
  };

  // Colour values per sphere.
  const size_t n = snap->positions.size();
  values_.assign(n, 0.0f);
  const Snapshot* ref = reference_.get();
  const bool ref_ok = ref && ref->positions.size() == n;
  std::vector<float> count;
  switch (color) {
    case ColorMode::Radius:
      for (size_t i = 0; i < n; ++i) values_[i] = static_cast<float>(snap->radii[i]);
      break;
    case ColorMode::Displacement:
      if (ref_ok)
        for (size_t i = 0; i < n; ++i)
          values_[i] = static_cast<float>((snap->positions[i] - ref->positions[i]).norm());
      break;
    case ColorMode::Rotation:
      if (ref_ok && snap->orientations.size() == n && ref->orientations.size() == n)
        for (size_t i = 0; i < n; ++i)
          values_[i] = static_cast<float>(
              snap->orientations[i].angularDistance(ref->orientations[i]) * 180.0 / M_PI);
      break;
    case ColorMode::RollingMobilisation:
      count.assign(n, 0.0f);
      for (const auto& c : snap->contacts) {
        if (c.a >= n || c.b >= n) continue;
        values_[c.a] += static_cast<float>(c.rolling_ratio);
        values_[c.b] += static_cast<float>(c.rolling_ratio);
        count[c.a] += 1;
        count[c.b] += 1;
      }
      for (size_t i = 0; i < n; ++i) values_[i] = count[i] > 0 ? values_[i] / count[i] : 0;
      break;
  }
  float vmin = 0, vmax = 1;
  if (color == ColorMode::Radius) {
    vmin = *std::min_element(values_.begin(), values_.end());
    vmax = *std::max_element(values_.begin(), values_.end());
  } else if (color != ColorMode::RollingMobilisation) {
    vmax = *std::max_element(values_.begin(), values_.end());
  }
  if (!(vmax > vmin)) vmax = vmin + 1e-9f;

  // Spheres, back to front (painter's algorithm).
  const float half_depth = static_cast<float>(0.5 * extent);
  discs_.clear();
  if (show_spheres) {
    for (size_t i = 0; i < n; ++i) {
      float depth;
      const ImVec2 s = project(snap->positions[i], &depth);
      if (cutaway && depth < -cut * half_depth) continue;  // nearer than the clip plane
      discs_.push_back({s.x, s.y, scale * static_cast<float>(snap->radii[i]), depth,
                        (values_[i] - vmin) / (vmax - vmin)});
    }
    std::sort(discs_.begin(), discs_.end(),
              [](const Disc& a, const Disc& b) { return a.depth > b.depth; });
    const int alpha = show_forces ? 90 : 255;
    const ImDrawListFlags saved = dl->Flags;
    dl->Flags &= ~ImDrawListFlags_AntiAliasedFill;
    for (const auto& d : discs_) {
      const ImU32 base = colormap(d.value, alpha);
      // Few segments and no anti-aliased fringe: the vertex count decides the cost here.
      const int seg = d.r < 4 ? 8 : 14;
      dl->AddCircleFilled({d.x, d.y}, d.r, IM_COL32(0, 0, 0, alpha), seg);
      dl->AddCircleFilled({d.x, d.y}, d.r * 0.85f, base, seg);
    }
    dl->Flags = saved;
  }

  // Force chains: one segment per strong contact, width and colour from |Fn| / mean.
  if (show_forces && !snap->contacts.empty()) {
    double mean = 0;
    for (const auto& c : snap->contacts) mean += c.fn;
    mean /= static_cast<double>(snap->contacts.size());
    if (mean > 0) {
      for (const auto& c : snap->contacts) {
        const double f = c.fn / mean;
        if (f < force_threshold || c.a >= n || c.b >= n) continue;
        float da, db;
        const ImVec2 a = project(snap->positions[c.a], &da);
        const ImVec2 b = project(snap->positions[c.b], &db);
        if (cutaway && (da < -cut * half_depth || db < -cut * half_depth)) continue;
        const float t = static_cast<float>(std::min(f / 4.0, 1.0));
        const ImU32 col = c.sliding ? IM_COL32(255, 90, 90, 230)
                                    : IM_COL32(255, static_cast<int>(230 - 150 * t), 60, 230);
        dl->AddLine(a, b, col, std::clamp(static_cast<float>(f), 0.5f, 5.0f));
      }
    }
  }

  // Walls as a wire box.
  const ImU32 wall_col = IM_COL32(200, 200, 220, 140);
  for (int e = 0; e < 12; ++e) {
    // Edge e: axis along e/4, the other two coordinates from the bits of e%4.
    const int ax = e / 4, b0 = e & 1, b1 = (e >> 1) & 1;
    Vec3 a, b;
    for (int k = 0, bit = 0; k < 3; ++k) {
      if (k == ax) {
        a[k] = lo[k];
        b[k] = hi[k];
      } else {
        const int v = bit++ == 0 ? b0 : b1;
        a[k] = b[k] = v ? hi[k] : lo[k];
      }
    }
    dl->AddLine(project(a, nullptr), project(b, nullptr), wall_col, 1.0f);
  }
  dl->PopClipRect();

  // Colour bar with its scale (right edge) and the HUD (top-left).
  const ImU32 text = IM_COL32(230, 230, 230, 255);
  char buf[160];
  const float bx = p1.x - 22, by0 = p0.y + 30, by1 = p1.y - 30;
  for (int k = 0; k < 32; ++k) {
    const float ya = by1 - (by1 - by0) * k / 32.0f, yb = by1 - (by1 - by0) * (k + 1) / 32.0f;
    dl->AddRectFilled({bx, yb}, {bx + 12, ya}, colormap(k / 31.0f));
  }
  const char* unit = color == ColorMode::Radius         ? "m"
                     : color == ColorMode::Displacement ? "m"
                     : color == ColorMode::Rotation     ? "deg"
                                                        : "";
  std::snprintf(buf, sizeof buf, "%.3g %s", vmax, unit);
  dl->AddText({bx + 12 - ImGui::CalcTextSize(buf).x, by0 - 16}, text, buf);
  std::snprintf(buf, sizeof buf, "%.3g", vmin);
  dl->AddText({bx + 12 - ImGui::CalcTextSize(buf).x, by1 + 2}, text, buf);
  if (show_hud) {
    std::snprintf(buf, sizeof buf,
                  "%s  step %lld\neps1 %.2f %%  q %.1f kPa\nsigma3 %.1f kPa  %zu spheres",
                  snap->test.stage.empty() ? "-" : snap->test.stage.c_str(),
                  static_cast<long long>(snap->step), snap->test.axial_strain * 100,
                  snap->test.deviator / 1e3, snap->test.sigma3 / 1e3, n);
    dl->AddText({p0.x + 6, p0.y + 4}, text, buf);
    if ((color == ColorMode::Displacement || color == ColorMode::Rotation) && !ref_ok)
      dl->AddText({p0.x + 6, p1.y - 18}, IM_COL32(255, 200, 120, 255),
                  "colours start with the shear stage");
  }
  return rect;
}

ImVec4 View3DPanel::draw(const Snapshot* snap, ImVec2 size) {
#ifndef TRIAX_STUDIO_HAVE_RENDER
  return draw_fallback(snap, size);
#else
  last_render_ms_ = 0;
  if (!gl_) gl_ = std::make_unique<Gl>();
  Gl& g = *gl_;
  if (!g.error.empty() || !snap || snap->positions.empty()) {
    if (!g.error.empty()) ImGui::TextColored({1, 0.5f, 0.4f, 1}, "renderer: %s", g.error.c_str());
    return draw_fallback(snap, size);
  }
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  size.x = std::max(size.x, 50.0f);
  size.y = std::max(size.y, 50.0f);
  const ImVec2 fb_scale = ImGui::GetIO().DisplayFramebufferScale;
  const int w = std::max(2, static_cast<int>(size.x * fb_scale.x));
  const int h = std::max(2, static_cast<int>(size.y * fb_scale.y));
  try {
    const auto t0 = std::chrono::steady_clock::now();
    if (!g.renderer) {
      render::load_gl(reinterpret_cast<render::GlProcLoader>(glfwGetProcAddress));
      g.renderer = std::make_unique<render::Renderer>();
      g.target = std::make_unique<render::OffscreenTarget>(w, h);
    }
    render::Vec3f lo, hi;
    render::snapshot_box(*snap, lo, hi);
    if (!g.fitted) {
      g.camera.fit(lo, hi, static_cast<float>(w) / static_cast<float>(h));
      g.fitted = true;
    }
    g.camera.azimuth_deg = azimuth * 57.29578f;
    g.camera.elevation_deg = std::clamp(elevation * 57.29578f, -89.0f, 89.0f);
    const float base_dist =
        0.5f * (hi - lo).norm() / std::tan(0.5f * g.camera.fov_y_deg * 0.01745329f);
    g.camera.distance = base_dist * 1.1f / zoom;
    g.camera.target = 0.5f * (lo + hi);
    const int view = show_spheres && show_forces ? 2 : show_forces ? 1 : 0;
    const bool changed = g.snap != snap || g.ref != reference_.get() || g.width != w ||
                         g.height != h || g.key_color != static_cast<int>(color) ||
                         g.key_view != view || g.key_cut != cutaway || g.key_cut_offset != cut ||
                         g.key_threshold != force_threshold || g.key_az != azimuth ||
                         g.key_el != elevation || g.key_dist != zoom || g.key_hud != show_hud;
    if (changed) {
      render::SceneOptions so;
      so.view = view == 2   ? render::View::Both
                : view == 1 ? render::View::Forces
                            : render::View::Spheres;
      so.color = to_render(color);
      so.chain_threshold = force_threshold;
      so.hud = show_hud;
      so.walls = render::WallStyle::Wire;
      if (cutaway) {
        // Leave out the spheres between the camera and a plane through the centre
        // (moved by the slider), facing the camera.
        const render::Vec3f n = (g.camera.eye() - g.camera.target).normalized();
        so.clip.enabled = true;
        so.clip.normal = n;
        so.clip.offset = n.dot(g.camera.target) + cut * 0.5f * (hi - lo).norm() * 0.5f;
      }
      const render::Scene scene = render::build_scene(*snap, reference_.get(), so);
      g.target->resize(w, h);
      g.target->bind();
      g.renderer->draw(scene, g.camera, w, h);
      render::OffscreenTarget::unbind();
      g.snap = snap;
      g.ref = reference_.get();
      g.width = w;
      g.height = h;
      g.key_color = static_cast<int>(color);
      g.key_view = view;
      g.key_cut = cutaway;
      g.key_cut_offset = cut;
      g.key_threshold = force_threshold;
      g.key_az = azimuth;
      g.key_el = elevation;
      g.key_dist = zoom;
      g.key_hud = show_hud;
      g.key_scene = nullptr;  // a lesson view re-renders when it is shown again
      last_render_ms_ =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
  } catch (const std::exception& e) {
    g.error = e.what();
    g.renderer.reset();
    g.target.reset();
    return draw_fallback(snap, size);
  }
  // The texture's first row is the bottom of the picture: flip v.
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(g.target->color_texture())),
               size, ImVec2(0, 1), ImVec2(1, 0));
  ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemHovered() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    azimuth -= io.MouseDelta.x * 0.01f;
    elevation = std::clamp(elevation + io.MouseDelta.y * 0.01f, -1.5f, 1.5f);
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0)
    zoom = std::clamp(zoom * std::pow(1.1f, io.MouseWheel), 0.2f, 8.0f);
  return ImVec4(p0.x, p0.y, p0.x + size.x, p0.y + size.y);
#endif
}

ImVec4 View3DPanel::draw_lesson(const Snapshot* snap, const LessonScene* scene, ImVec2 size) {
#ifndef TRIAX_STUDIO_HAVE_RENDER
  (void)scene;
  return draw_fallback(snap, size);
#else
  if (!scene) return draw(snap, size);
  last_render_ms_ = 0;
  if (!gl_) gl_ = std::make_unique<Gl>();
  Gl& g = *gl_;
  if (!g.error.empty() || !snap || snap->positions.empty()) {
    if (!g.error.empty()) ImGui::TextColored({1, 0.5f, 0.4f, 1}, "renderer: %s", g.error.c_str());
    return draw_fallback(snap, size);
  }
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  size.x = std::max(size.x, 50.0f);
  size.y = std::max(size.y, 50.0f);
  const ImVec2 fb_scale = ImGui::GetIO().DisplayFramebufferScale;
  const int w = std::max(2, static_cast<int>(size.x * fb_scale.x));
  const int h = std::max(2, static_cast<int>(size.y * fb_scale.y));
  try {
    const auto t0 = std::chrono::steady_clock::now();
    if (!g.renderer) {
      render::load_gl(reinterpret_cast<render::GlProcLoader>(glfwGetProcAddress));
      g.renderer = std::make_unique<render::Renderer>();
      g.target = std::make_unique<render::OffscreenTarget>(w, h);
    }
    if (!g.lesson) g.lesson = std::make_unique<render::LessonSceneRenderer>();
    const bool changed = g.snap != snap || g.key_scene != scene || g.ref != reference_.get() ||
                         g.width != w || g.height != h || g.key_color != static_cast<int>(color) ||
                         g.key_dist != zoom || g.key_lesson_az != lesson_az_deg_ ||
                         g.key_lesson_el != lesson_el_deg_;
    if (changed) {
      render::OrbitCamera goal =
          render::lesson_camera(*scene, static_cast<float>(w) / static_cast<float>(h));
      goal.azimuth_deg += lesson_az_deg_;
      goal.elevation_deg = std::clamp(goal.elevation_deg + lesson_el_deg_, -89.0f, 89.0f);
      goal.distance /= std::max(zoom, 1e-3f);
      // Follows the bodies between publications without jumps; the teacher's turn is at once.
      const bool turned = g.key_lesson_az != lesson_az_deg_ || g.key_lesson_el != lesson_el_deg_ ||
                          g.key_dist != zoom;
      if (lesson_jump_ || turned)
        g.lesson_camera = goal;
      else
        render::ease_camera(g.lesson_camera, goal, 0.3f);
      lesson_jump_ = false;
      render::LessonViewOptions o;
      o.spheres.color = to_render(color);
      g.target->resize(w, h);
      g.target->bind();
      g.lesson->draw(*snap, reference_.get(), *scene, g.lesson_camera, render::Viewport{0, 0, w, h},
                     o);
      render::OffscreenTarget::unbind();
      g.snap = snap;
      g.key_scene = scene;
      g.ref = reference_.get();
      g.width = w;
      g.height = h;
      g.key_color = static_cast<int>(color);
      g.key_dist = zoom;
      g.key_lesson_az = lesson_az_deg_;
      g.key_lesson_el = lesson_el_deg_;
      g.key_view = -1;  // the triaxial view re-renders when it is shown again
      last_render_ms_ =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
  } catch (const std::exception& e) {
    g.error = e.what();
    g.lesson.reset();
    g.renderer.reset();
    g.target.reset();
    return draw_fallback(snap, size);
  }
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(g.target->color_texture())),
               size, ImVec2(0, 1), ImVec2(1, 0));
  ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemHovered() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    lesson_az_deg_ -= io.MouseDelta.x * 0.5f;
    lesson_el_deg_ = std::clamp(lesson_el_deg_ + io.MouseDelta.y * 0.5f, -80.0f, 80.0f);
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0)
    zoom = std::clamp(zoom * std::pow(1.1f, io.MouseWheel), 0.2f, 8.0f);
  return ImVec4(p0.x, p0.y, p0.x + size.x, p0.y + size.y);
#endif
}

}  // namespace triax::studio
