#include "render/lesson_scene_renderer.hpp"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "render/backend_osmesa.hpp"
#include "render/gl_program.hpp"
#include "render/overlay.hpp"

namespace triax::render {

namespace {

constexpr float kPi = static_cast<float>(M_PI);

Color to_color(const SceneRgba& c) {
  return {c.r, c.g, c.b, c.a};
}
Vec3f to_f(const Vec3& v) {
  return v.cast<float>();
}

constexpr const char* kMeshVs = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec4 color;
uniform mat4 view;
uniform mat4 proj;
out vec4 v_color;
void main() {
  v_color = color;
  gl_Position = proj * view * vec4(pos, 1.0);
}
)";

struct MeshVertex {
  float x, y, z;
  Color color;
};

// Triangles in world space, built on the CPU for one camera: ribbons that face the eye and
// keep a width in pixels, arrow heads, shaded quads.
class MeshBuilder {
 public:
  MeshBuilder(const OrbitCamera& cam, int height)
      : eye_(cam.eye()),
        fwd_((cam.target - cam.eye()).normalized()),
        px_(2.0f * std::tan(0.5f * cam.fov_y_deg * kPi / 180) / static_cast<float>(height)) {}

  std::vector<MeshVertex> tri;

  // World size of `pixels` at the depth of p.
  float world(const Vec3f& p, float pixels) const {
    return pixels * px_ * std::max((p - eye_).dot(fwd_), 1e-6f);
  }
  void triangle(const Vec3f& a, const Vec3f& b, const Vec3f& c, const Color& col) {
    tri.push_back({a.x(), a.y(), a.z(), col});
    tri.push_back({b.x(), b.y(), b.z(), col});
    tri.push_back({c.x(), c.y(), c.z(), col});
  }
  void quad(const Vec3f& a, const Vec3f& b, const Vec3f& c, const Vec3f& d, const Color& col) {
    triangle(a, b, c, col);
    triangle(a, c, d, col);
  }
  // Across a segment, facing the eye (unit; zero when the segment points at the eye).
  Vec3f across(const Vec3f& a, const Vec3f& b) const {
    const Vec3f s = (b - a).cross(0.5f * (a + b) - eye_);
    const float n = s.norm();
    return n > 1e-12f ? Vec3f(s / n) : Vec3f(Vec3f::Zero());
  }
  void ribbon(const Vec3f& a, const Vec3f& b, float px, const Color& col) {
    const Vec3f s = across(a, b);
    const Vec3f sa = s * (0.5f * world(a, px)), sb = s * (0.5f * world(b, px));
    quad(a - sa, b - sb, b + sb, a + sa, col);
  }
  void polyline(const std::vector<Vec3f>& p, float px, const Color& col) {
    for (size_t k = 1; k < p.size(); ++k) ribbon(p[k - 1], p[k], px, col);
  }
  // An arrow head with its tip at `tip`, pointing along `dir` (unit).
  void head(const Vec3f& tip, const Vec3f& dir, float length, float width, const Color& col) {
    const Vec3f base = tip - dir * length;
    const Vec3f s = across(base, tip) * (0.5f * width);
    triangle(base - s, tip, base + s, col);
  }

 private:
  Vec3f eye_, fwd_;
  float px_;
};

// The arc of a curl arrow, right-handed about `axis`, centred on the picture's up.
std::vector<Vec3f> curl_points(const LessonArrow& a, const OrbitCamera& cam) {
  const Vec3f axis = to_f(a.vector).normalized();
  const Mat4f v = cam.view();
  Vec3f e1 = v.block<1, 3>(0, 0).transpose();  // the camera's right
  e1 -= e1.dot(axis) * axis;
  if (e1.squaredNorm() < 1e-6f) e1 = v.block<1, 3>(1, 0).transpose() - axis * axis.y();
  e1.normalize();
  const Vec3f e2 = axis.cross(e1);
  const float sweep = 2 * kPi * static_cast<float>(std::clamp(a.curl_fraction, 0.02, 0.95));
  // Centred on the direction of e2 (up on the screen when the axis faces the camera).
  const float t0 = 0.5f * kPi - 0.5f * sweep;
  const int n = std::max(8, static_cast<int>(48 * sweep / (2 * kPi)));
  std::vector<Vec3f> pts;
  const Vec3f o = to_f(a.origin);
  const float r = static_cast<float>(a.curl_radius);
  for (int k = 0; k <= n; ++k) {
    const float t = t0 + sweep * static_cast<float>(k) / n;
    pts.push_back(o + r * (std::cos(t) * e1 + std::sin(t) * e2));
  }
  return pts;
}

struct Projector {
  Mat4f m;
  int w, h;
  // Pixel position (top-left origin) and whether the point is in front of the camera.
  bool operator()(const Vec3f& p, float& x, float& y) const {
    const Eigen::Vector4f c = m * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
    if (c.w() <= 1e-9f) return false;
    x = (c.x() / c.w() * 0.5f + 0.5f) * w;
    y = (0.5f - 0.5f * c.y() / c.w()) * h;
    return true;
  }
};

}  // namespace

OrbitCamera lesson_camera(const LessonScene& scene, float aspect) {
  OrbitCamera cam;
  cam.up = to_f(scene.up).normalized();
  if (!cam.up.allFinite() || cam.up.squaredNorm() < 0.5f) cam.up = Vec3f(0, 1, 0);
  cam.azimuth_deg = static_cast<float>(scene.azimuth_deg);
  cam.elevation_deg = static_cast<float>(scene.elevation_deg);
  Vec3f lo = to_f(scene.frame_min), hi = to_f(scene.frame_max);
  if (!(hi.array() > lo.array()).all()) {
    const Vec3f c = 0.5f * (lo + hi);
    const float r = std::max(static_cast<float>(scene.scale), 1e-3f);
    lo = c - Vec3f::Constant(r);
    hi = c + Vec3f::Constant(r);
  }
  cam.frame(lo, hi, aspect);
  return cam;
}

void ease_camera(OrbitCamera& cam, const OrbitCamera& goal, float rate) {
  const float t = std::clamp(rate, 0.0f, 1.0f);
  cam.target += t * (goal.target - cam.target);
  cam.distance += t * (goal.distance - cam.distance);
  cam.azimuth_deg += t * (goal.azimuth_deg - cam.azimuth_deg);
  cam.elevation_deg += t * (goal.elevation_deg - cam.elevation_deg);
  cam.up = (cam.up + t * (goal.up - cam.up)).normalized();
  cam.fov_y_deg = goal.fov_y_deg;
}

struct LessonSceneRenderer::Impl {
  Renderer spheres;
  GLuint mesh_prog = 0, overlay_prog = 0, mesh_vao = 0, overlay_vao = 0, mesh_vbo = 0,
         overlay_vbo = 0;
  std::vector<LessonOverlayItem> labels;

  Impl() {
    mesh_prog = link_program(kMeshVs, kVertexColorFragmentShader, "lesson scene mesh");
    overlay_prog =
        link_program(kOverlayVertexShader, kVertexColorFragmentShader, "lesson scene overlay");
    GLuint vaos[2], bufs[2];
    glGenVertexArrays(2, vaos);
    glGenBuffers(2, bufs);
    mesh_vao = vaos[0], overlay_vao = vaos[1], mesh_vbo = bufs[0], overlay_vbo = bufs[1];
    glBindVertexArray(mesh_vao);
    glBindBuffer(GL_ARRAY_BUFFER, mesh_vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                          reinterpret_cast<void*>(offsetof(MeshVertex, color)));
    glBindVertexArray(overlay_vao);
    glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                          reinterpret_cast<void*>(offsetof(OverlayVertex, color)));
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
  }
  ~Impl() {
    const GLuint vaos[] = {mesh_vao, overlay_vao}, bufs[] = {mesh_vbo, overlay_vbo};
    glDeleteVertexArrays(2, vaos);
    glDeleteBuffers(2, bufs);
    glDeleteProgram(mesh_prog);
    glDeleteProgram(overlay_prog);
  }

  void draw_mesh(const std::vector<MeshVertex>& v, const Mat4f& view, const Mat4f& proj) {
    if (v.empty()) return;
    glUseProgram(mesh_prog);
    glUniformMatrix4fv(glGetUniformLocation(mesh_prog, "view"), 1, GL_FALSE, view.data());
    glUniformMatrix4fv(glGetUniformLocation(mesh_prog, "proj"), 1, GL_FALSE, proj.data());
    glBindVertexArray(mesh_vao);
    glBindBuffer(GL_ARRAY_BUFFER, mesh_vbo);
    glBufferData(GL_ARRAY_BUFFER, v.size() * sizeof(MeshVertex), v.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
  }

  void draw(const Snapshot& snap, const Snapshot* ref, const LessonScene& ls,
            const OrbitCamera& cam, const Viewport& vp, const LessonViewOptions& opt) {
    labels.clear();
    if (vp.width <= 0 || vp.height <= 0) return;
    SceneOptions so = opt.spheres;
    so.hud = false;
    so.walls = ls.wall_box ? WallStyle::Wire : WallStyle::None;
    const Snapshot* r = ref && ref->positions.size() == snap.positions.size() ? ref : nullptr;
    // At the start nothing has moved or turned yet: a scale from 0 to 1 (mm, degree), not an
    // empty one that paints everything in its middle colour.
    if (!so.color_max && (so.color == ColorMode::Displacement || so.color == ColorMode::Rotation)) {
      double largest = 0;
      for (double x : sphere_scalars(snap, r, so.color)) largest = std::max(largest, x);
      if (largest < 1) so.color_max = 1.0;
    }
    Scene scene = build_scene(snap, r, so);
    // The 2-D layer goes over the lesson's 3-D elements: drawn here, after them.
    Scene overlay_part;
    overlay_part.color_bars = std::move(scene.color_bars);
    overlay_part.legend = std::move(scene.legend);
    scene.color_bars.clear();
    scene.legend.clear();
    scene.hud.clear();
    // Painted spots are spheres too (impostors, depth-correct against their bodies).
    for (const LessonMarker& m : ls.markers)
      scene.spheres.push_back(
          {to_f(m.centre), static_cast<float>(m.radius), to_color(m.color), 0xffffffffu});
    // One depth range for both passes: the bounds hold the lesson's elements too.
    auto grow = [&](const Vec3& p) {
      scene.bounds_min = scene.bounds_min.cwiseMin(to_f(p));
      scene.bounds_max = scene.bounds_max.cwiseMax(to_f(p));
    };
    for (const LessonSurface& s : ls.surfaces)
      for (double a : {-1.0, 1.0})
        for (double b : {-1.0, 1.0}) grow(s.centre + a * s.u + b * s.v);
    for (const LessonArrow& a : ls.arrows) {
      grow(a.origin);
      grow(a.origin + a.vector);
      if (a.curl)
        grow(a.origin + Vec3::Constant(a.curl_radius)),
            grow(a.origin - Vec3::Constant(a.curl_radius));
    }
    for (const LessonPath& p : ls.paths)
      for (const Vec3& q : p.points) grow(q);
    for (const LessonSceneLine& l : ls.lines) grow(l.a), grow(l.b);
    grow(ls.frame_min);
    grow(ls.frame_max);
    spheres.draw(scene, cam, vp);

    const float aspect = static_cast<float>(vp.width) / vp.height;
    const float reach = scene.bounding_radius() + (scene.bounds_centre() - cam.target).norm();
    const Mat4f view = cam.view(), proj = cam.projection(aspect, reach);
    // Text as the overlay's in a wide view, smaller in a narrow one (the studio's column).
    const float s = opt.style.text_scale > 0
                        ? opt.style.text_scale
                        : std::clamp(std::min(vp.height / 360.0f, vp.width / 560.0f), 1.0f, 3.0f);
    const LessonViewStyle& st = opt.style;

    glViewport(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_CULL_FACE);

    // Depth-tested: opaque boards, the paths, then translucent boards (no depth writes).
    const Vec3f eye = cam.eye();
    const Vec3f light =
        (cam.up.normalized() * 0.8f + (eye - cam.target).normalized() * 0.6f).normalized();
    MeshBuilder opaque(cam, vp.height), translucent(cam, vp.height);
    for (const LessonSurface& sf : ls.surfaces) {
      const Vec3f c = to_f(sf.centre), u = to_f(sf.u), v = to_f(sf.v);
      const Vec3f n = u.cross(v).normalized();
      // Lit on the side facing the eye; a board seen from below is darker.
      const float facing = n.dot(eye - c) >= 0 ? 1.0f : -1.0f;
      const float shade = 0.45f + 0.55f * std::max(0.0f, facing * n.dot(light));
      Color col = to_color(sf.color);
      col.r *= shade, col.g *= shade, col.b *= shade;
      MeshBuilder& mb = col.a < 1 ? translucent : opaque;
      // Four strips, a little lighter towards the eye: the board reads as a surface.
      constexpr int kStrips = 8;
      for (int k = 0; k < kStrips; ++k) {
        const float a0 = -1 + 2.0f * k / kStrips, a1 = -1 + 2.0f * (k + 1) / kStrips;
        Color ck = col;
        const float tint = (k % 2 == 0) ? 1.0f : 0.93f;  // stripes show the slope's direction
        ck.r *= tint, ck.g *= tint, ck.b *= tint;
        mb.quad(c + a0 * v - u, c + a1 * v - u, c + a1 * v + u, c + a0 * v + u, ck);
      }
    }
    for (const LessonPath& p : ls.paths) {
      std::vector<Vec3f> pts;
      for (const Vec3& q : p.points) pts.push_back(to_f(q));
      opaque.polyline(pts, 3.0f * s, to_color(p.color));
    }
    for (const LessonSceneLine& l : ls.lines)
      if (!l.on_top) opaque.ribbon(to_f(l.a), to_f(l.b), 3.0f * s, to_color(l.color));
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
    draw_mesh(opaque.tri, view, proj);
    glDepthMask(GL_FALSE);
    draw_mesh(translucent.tri, view, proj);
    glDepthMask(GL_TRUE);

    // Over everything: arrows (an outline, then the colour) and lines on top.
    MeshBuilder top(cam, vp.height);
    const Projector project{proj * view, vp.width, vp.height};
    struct Tip {
      Vec3f at, dir;
      std::string text;
      Color color;
    };
    std::vector<Tip> tips;
    for (int pass = 0; pass < 2; ++pass) {
      const float grow_px = pass == 0 ? 2.5f * s : 0;
      for (const LessonArrow& a : ls.arrows) {
        const Color col = pass == 0 ? st.outline : to_color(a.color);
        std::vector<Vec3f> shaft;
        Vec3f tip, dir;
        if (a.curl) {
          shaft = curl_points(a, cam);
          if (shaft.size() < 2) continue;
          tip = shaft.back();
          dir = (shaft.back() - shaft[shaft.size() - 2]).normalized();
        } else {
          const Vec3f o = to_f(a.origin), v = to_f(a.vector);
          if (v.norm() <= 0) continue;
          tip = o + v;
          dir = v.normalized();
          shaft = {o, tip};
        }
        const float head_len =
            std::min(top.world(tip, 16.0f * s),
                     0.45f * (shaft.front() - tip).norm() + top.world(tip, 6 * s));
        const float head_w = top.world(tip, 13.0f * s);
        // The shaft stops under the head.
        std::vector<Vec3f> body = shaft;
        body.back() = tip - dir * (0.8f * head_len);
        top.polyline(body, 4.0f * s + grow_px, col);
        top.head(tip + dir * top.world(tip, 0.6f * grow_px), dir,
                 head_len + top.world(tip, grow_px), head_w + top.world(tip, 1.6f * grow_px), col);
        if (pass == 1 && !a.label.empty()) tips.push_back({tip, dir, a.label, to_color(a.color)});
      }
      for (const LessonSceneLine& l : ls.lines) {
        if (!l.on_top) continue;
        Color col = pass == 0 ? st.outline : to_color(l.color);
        if (pass == 0) col.a *= l.color.a;
        top.ribbon(to_f(l.a), to_f(l.b), 3.5f * s + grow_px, col);
        if (pass == 1 && !l.label.empty())
          tips.push_back({to_f(l.a + 0.35 * (l.b - l.a)), to_f(l.b - l.a).normalized(), l.label,
                          to_color(l.color)});
      }
    }
    glDisable(GL_DEPTH_TEST);
    draw_mesh(top.tri, view, proj);

    // The 2-D layer: the colour bar, body labels, arrow values, the legend of boards and paths.
    std::vector<OverlayVertex> ov = build_overlay(overlay_part, vp.width, vp.height);
    // Labels do not cover one another: one that would is moved up (then down) a line at a time.
    struct Box {
      float x0, y0, x1, y1;
    };
    std::vector<Box> placed;
    auto text_at = [&](float x, float y, const std::string& text, const Color& col) {
      const float tw = text_width(text, s), th = 9 * s, pad = 2 * s;
      x = std::clamp(x, 2.0f, std::max(2.0f, vp.width - tw - 4 * s));
      const auto fits = [&](float yy) {
        for (const Box& b : placed)
          if (x - pad < b.x1 && x + tw + pad > b.x0 && yy - pad < b.y1 && yy + th > b.y0)
            return false;
        return true;
      };
      const auto inside = [&](float yy) {
        return std::clamp(yy, 2.0f, std::max(2.0f, vp.height - th - 2 * s));
      };
      float best = inside(y);
      for (int k = 1; k <= 12 && !fits(best); ++k) {
        const float up = inside(y - k * (th + pad)), down = inside(y + k * (th + pad));
        if (fits(up))
          best = up;
        else if (fits(down))
          best = down;
      }
      y = best;
      placed.push_back({x - pad, y - pad, x + tw + pad, y + th});
      append_rect(ov, x - pad, y - pad, x + tw + pad, y + th, st.label_box);
      if (st.shadow) append_text(ov, x + 0.5f * s, y + 0.5f * s, text, s, st.text_shadow, false);
      append_text(ov, x, y, text, s, st.colored_labels ? col : st.text, false);
      labels.push_back({text, x, y});
    };
    for (const LessonLabel& l : ls.labels) {
      float x, y;
      if (!project(to_f(l.anchor), x, y)) continue;
      text_at(x - 0.5f * text_width(l.text, s), y - 14 * s, l.text, to_color(l.color));
    }
    for (const Tip& t : tips) {
      float x, y, x2, y2;
      if (!project(t.at, x, y) || !project(t.at + t.dir * top.world(t.at, 1), x2, y2)) continue;
      const float dx = x2 - x;
      // Beside the tip, on the side the arrow points to (to its right for a vertical one).
      const float tw = text_width(t.text, s);
      const float lx = dx < -0.3f ? x - tw - 8 * s : x + 8 * s;
      text_at(lx, y - 4.5f * s, t.text, t.color);
    }
    // Legend, bottom left: boards (a swatch) and paths (a line).
    std::vector<std::pair<Color, std::string>> legend;
    for (const LessonSurface& sf : ls.surfaces)
      if (!sf.label.empty()) legend.push_back({to_color(sf.color), sf.label});
    for (const LessonPath& p : ls.paths)
      if (!p.label.empty()) legend.push_back({to_color(p.color), "path: " + p.label});
    float ly = vp.height - 6 * s - 12 * s * legend.size();
    for (const auto& [col, text] : legend) {
      Color c = col;
      c.a = 1;
      append_rect(ov, 6 * s, ly, 16 * s, ly + 8 * s, c);
      if (st.shadow) append_text(ov, 20.5f * s, ly + 0.5f * s, text, s, st.text_shadow, false);
      append_text(ov, 20 * s, ly, text, s, st.text, false);
      labels.push_back({text, 20 * s, ly});
      ly += 12 * s;
    }
    if (!ov.empty()) {
      glUseProgram(overlay_prog);
      glUniform2f(glGetUniformLocation(overlay_prog, "size"), static_cast<float>(vp.width),
                  static_cast<float>(vp.height));
      glBindVertexArray(overlay_vao);
      glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo);
      glBufferData(GL_ARRAY_BUFFER, ov.size() * sizeof(OverlayVertex), ov.data(), GL_STREAM_DRAW);
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(ov.size()));
    }
    glDisable(GL_BLEND);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glUseProgram(0);
    glDisable(GL_SCISSOR_TEST);
  }
};

LessonSceneRenderer::LessonSceneRenderer() : impl_(std::make_unique<Impl>()) {}
LessonSceneRenderer::~LessonSceneRenderer() = default;

void LessonSceneRenderer::draw(const Snapshot& snapshot, const Snapshot* reference,
                               const LessonScene& scene, const OrbitCamera& camera,
                               const Viewport& viewport, const LessonViewOptions& options) {
  impl_->draw(snapshot, reference, scene, camera, viewport, options);
}

const std::vector<LessonOverlayItem>& LessonSceneRenderer::last_labels() const {
  return impl_->labels;
}

struct LessonFrameRenderer::Context {
  OsMesaBackend backend;  // the context and its buffer
  LessonSceneRenderer renderer;
  Context(int w, int h) : backend(w, h), renderer() {}
};

LessonFrameRenderer::LessonFrameRenderer(int width, int height, LessonViewOptions options)
    : width_(width), height_(height), options_(std::move(options)) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw RenderError("lesson view: width and height must be in 1..16384");
  ctx_ = std::make_unique<Context>(width, height);
}

LessonFrameRenderer::~LessonFrameRenderer() {
  if (ctx_) ctx_->backend.make_current();  // the renderer's GL objects go in their context
}

void LessonFrameRenderer::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  ctx_->backend.resize(width, height);
  width_ = width;
  height_ = height;
}

Image LessonFrameRenderer::render(const Snapshot& snapshot, const LessonScene& scene) {
  // Displacement and rotation from the start of the scene's colour phase (the sandpile's
  // collapse after its column settled), or of another set of bodies.
  if (!reference_ || reference_->positions.size() != snapshot.positions.size() ||
      reference_phase_ != scene.color_phase) {
    reference_ = snapshot;
    reference_phase_ = scene.color_phase;
    sphere_max_ = 0;
  }
  const float aspect = static_cast<float>(width_) / height_;
  const OrbitCamera goal = lesson_camera(scene, aspect);
  if (!camera_set_) {
    camera_ = goal;
    camera_set_ = true;
  } else {
    ease_camera(camera_, goal, camera_rate);
  }
  LessonViewOptions o = options_;
  // Grow-only colour range: a colour means the same from one frame to the next.
  const ColorMode mode = o.spheres.color;
  if (!o.spheres.color_max && mode != ColorMode::Radius && mode != ColorMode::Rolling) {
    for (double x : sphere_scalars(snapshot, &*reference_, mode))
      sphere_max_ = std::max(sphere_max_, x);
    o.spheres.color_max = std::max(sphere_max_, 1.0);  // at least 1 mm or 1 degree
  }
  ctx_->backend.make_current();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  ctx_->renderer.draw(snapshot, &*reference_, scene, camera_, Viewport{0, 0, width_, height_}, o);
  return ctx_->backend.read_pixels();
}

const std::vector<LessonOverlayItem>& LessonFrameRenderer::last_labels() const {
  return ctx_->renderer.last_labels();
}

}  // namespace triax::render
