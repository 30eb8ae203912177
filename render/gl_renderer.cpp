#include "render/gl_renderer.hpp"

#include <glad/gl.h>

#include <cmath>
#include <string>
#include <vector>

#include "render/gl_program.hpp"
#include "render/overlay.hpp"

namespace triax::render {

void load_gl(GlProcLoader loader) {
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(loader));
  if (version == 0) throw RenderError("could not load OpenGL entry points (no current context?)");
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
    throw RenderError("OpenGL 3.3 core is required, the context offers " +
                      std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
                      std::to_string(GLAD_VERSION_MINOR(version)));
  }
}

FrameStats count_scene(const Scene& scene, int width, int height) {
  FrameStats st;
  st.width = width;
  st.height = height;
  st.spheres = scene.spheres.size();
  st.segments = scene.segments.size();
  st.box_edges = scene.box.visible ? 12 : 0;
  st.box_faces = scene.box.visible && scene.box.style == WallStyle::Translucent ? 6 : 0;
  st.overlay_triangles = build_overlay(scene, width, height).size() / 3;
  st.color_bars = scene.color_bars.size();
  st.hud_lines = scene.hud.size();
  return st;
}

namespace {

constexpr const char* kSphereVs = R"(#version 330 core
layout(location = 0) in vec2 corner;
layout(location = 1) in vec4 centre_radius;
layout(location = 2) in vec4 color;
uniform mat4 view;
uniform mat4 proj;
out vec3 v_pos;
flat out vec3 v_centre;
flat out float v_radius;
flat out vec4 v_color;
void main() {
  vec3 c = (view * vec4(centre_radius.xyz, 1.0)).xyz;
  float r = centre_radius.w;
  float d = max(length(c), 1.0001 * r);
  vec3 w = c / length(c);
  vec3 u = normalize(abs(w.y) < 0.99 ? cross(vec3(0, 1, 0), w) : cross(vec3(1, 0, 0), w));
  vec3 v = cross(w, u);
  // Billboard perpendicular to the eye ray at the sphere's front point, just large enough
  // to cover its silhouette (the tangent cone cut at that depth).
  float front = d - r;
  float half_size = r * front / sqrt(d * d - r * r) * 1.02;
  vec3 p = w * front + (corner.x * u + corner.y * v) * half_size;
  v_pos = p;
  v_centre = c;
  v_radius = r;
  v_color = color;
  gl_Position = proj * vec4(p, 1.0);
}
)";

constexpr const char* kSphereFs = R"(#version 330 core
in vec3 v_pos;
flat in vec3 v_centre;
flat in float v_radius;
flat in vec4 v_color;
uniform mat4 proj;
out vec4 frag;
void main() {
  vec3 dir = normalize(v_pos);
  float b = dot(dir, v_centre);
  float h = b * b - (dot(v_centre, v_centre) - v_radius * v_radius);
  if (h < 0.0) discard;
  vec3 p = (b - sqrt(h)) * dir;
  vec3 n = (p - v_centre) / v_radius;
  // Head light (the centre shows the exact map colour) plus a small specular from a key
  // light above left, which gives the spheres their shape.
  float diff = max(dot(n, -dir), 0.0);
  vec3 key = normalize(vec3(-0.5, 0.7, 0.6));
  float spec = pow(max(dot(reflect(-key, n), -dir), 0.0), 40.0);
  frag = vec4(v_color.rgb * (0.22 + 0.78 * diff) + 0.28 * spec, 1.0);
  vec4 clip = proj * vec4(p, 1.0);
  gl_FragDepth = 0.5 * (clip.z / clip.w) + 0.5;
}
)";

constexpr const char* kSegmentVs = R"(#version 330 core
layout(location = 0) in vec2 corner;  // x: 0 at a, 1 at b; y: -1..1 across
layout(location = 1) in vec4 a_width;
layout(location = 2) in vec4 b_pad;
layout(location = 3) in vec4 color;
uniform mat4 view;
uniform mat4 proj;
uniform float px_scale;  // > 0: width is in pixels, world size per pixel at depth 1
out float v_across;
out vec4 v_color;
void main() {
  vec3 pa = (view * vec4(a_width.xyz, 1.0)).xyz;
  vec3 pb = (view * vec4(b_pad.xyz, 1.0)).xyz;
  vec3 p = mix(pa, pb, corner.x);
  vec3 side = cross(pb - pa, p);  // across the segment, facing the eye
  float len = length(side);
  side = len > 1e-12 ? side / len : vec3(1, 0, 0);
  float width = px_scale > 0.0 ? a_width.w * px_scale * max(-p.z, 1e-6) : a_width.w;
  p += side * (0.5 * width * corner.y);
  v_across = corner.y;
  v_color = color;
  gl_Position = proj * vec4(p, 1.0);
}
)";

constexpr const char* kSegmentFs = R"(#version 330 core
in float v_across;
in vec4 v_color;
uniform float tube;  // 1: shade as a tube, 0: flat
out vec4 frag;
void main() {
  float shade = mix(1.0, 0.45 + 0.55 * sqrt(max(1.0 - v_across * v_across, 0.0)), tube);
  frag = vec4(v_color.rgb * shade, v_color.a);
}
)";

constexpr const char* kFlatVs = R"(#version 330 core
layout(location = 0) in vec3 pos;
uniform mat4 view;
uniform mat4 proj;
void main() { gl_Position = proj * view * vec4(pos, 1.0); }
)";

constexpr const char* kFlatFs = R"(#version 330 core
uniform vec4 color;
out vec4 frag;
void main() { frag = color; }
)";

void set_mat(GLuint prog, const char* name, const Mat4f& m) {
  glUniformMatrix4fv(glGetUniformLocation(prog, name), 1, GL_FALSE, m.data());  // column major
}

struct SegmentGpu {
  float a[3], width, b[3], pad, color[4];
};

void push_segment(std::vector<SegmentGpu>& out, const Vec3f& a, const Vec3f& b, float width,
                  const Color& c) {
  out.push_back({{a.x(), a.y(), a.z()}, width, {b.x(), b.y(), b.z()}, 0, {c.r, c.g, c.b, c.a}});
}

}  // namespace

struct Renderer::Impl {
  GLuint sphere_prog = 0, segment_prog = 0, flat_prog = 0, overlay_prog = 0;
  GLuint sphere_vao = 0, segment_vao = 0, flat_vao = 0, overlay_vao = 0;
  GLuint quad_vbo = 0, segment_quad_vbo = 0, sphere_vbo = 0, segment_vbo = 0, flat_vbo = 0,
         overlay_vbo = 0;
  FrameStats stats;
  std::vector<float> sphere_data;
  std::vector<SegmentGpu> segment_data;

  Impl() {
    if (!glCreateShader) throw RenderError("Renderer: GL is not loaded (call load_gl first)");
    sphere_prog = link_program(kSphereVs, kSphereFs, "sphere");
    segment_prog = link_program(kSegmentVs, kSegmentFs, "segment");
    flat_prog = link_program(kFlatVs, kFlatFs, "wall");
    overlay_prog = link_program(kOverlayVertexShader, kVertexColorFragmentShader, "overlay");

    const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    const float seg_quad[] = {0, -1, 1, -1, 0, 1, 1, 1};
    GLuint bufs[6];
    glGenBuffers(6, bufs);
    quad_vbo = bufs[0], segment_quad_vbo = bufs[1], sphere_vbo = bufs[2], segment_vbo = bufs[3];
    flat_vbo = bufs[4], overlay_vbo = bufs[5];
    GLuint vaos[4];
    glGenVertexArrays(4, vaos);
    sphere_vao = vaos[0], segment_vao = vaos[1], flat_vao = vaos[2], overlay_vao = vaos[3];

    glBindVertexArray(sphere_vao);
    glBindBuffer(GL_ARRAY_BUFFER, quad_vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, sphere_vbo);
    for (GLuint k = 1; k <= 2; ++k) {
      glEnableVertexAttribArray(k);
      glVertexAttribPointer(k, 4, GL_FLOAT, GL_FALSE, 8 * sizeof(float),
                            reinterpret_cast<void*>((k - 1) * 4 * sizeof(float)));
      glVertexAttribDivisor(k, 1);
    }

    glBindVertexArray(segment_vao);
    glBindBuffer(GL_ARRAY_BUFFER, segment_quad_vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof seg_quad, seg_quad, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, segment_vbo);
    for (GLuint k = 1; k <= 3; ++k) {
      glEnableVertexAttribArray(k);
      glVertexAttribPointer(k, 4, GL_FLOAT, GL_FALSE, sizeof(SegmentGpu),
                            reinterpret_cast<void*>((k - 1) * 4 * sizeof(float)));
      glVertexAttribDivisor(k, 1);
    }

    glBindVertexArray(flat_vao);
    glBindBuffer(GL_ARRAY_BUFFER, flat_vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);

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
    const GLuint bufs[] = {quad_vbo,    segment_quad_vbo, sphere_vbo,
                           segment_vbo, flat_vbo,         overlay_vbo};
    glDeleteBuffers(6, bufs);
    const GLuint vaos[] = {sphere_vao, segment_vao, flat_vao, overlay_vao};
    glDeleteVertexArrays(4, vaos);
    for (GLuint p : {sphere_prog, segment_prog, flat_prog, overlay_prog}) glDeleteProgram(p);
  }

  void draw_segments(const std::vector<SegmentGpu>& segs, const Mat4f& view, const Mat4f& proj,
                     float px_scale, bool tube) {
    if (segs.empty()) return;
    glUseProgram(segment_prog);
    set_mat(segment_prog, "view", view);
    set_mat(segment_prog, "proj", proj);
    glUniform1f(glGetUniformLocation(segment_prog, "px_scale"), px_scale);
    glUniform1f(glGetUniformLocation(segment_prog, "tube"), tube ? 1.0f : 0.0f);
    glBindVertexArray(segment_vao);
    glBindBuffer(GL_ARRAY_BUFFER, segment_vbo);
    glBufferData(GL_ARRAY_BUFFER, segs.size() * sizeof(SegmentGpu), segs.data(), GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(segs.size()));
  }

  void draw(const Scene& scene, const OrbitCamera& camera, const Viewport& vp) {
    stats = FrameStats{};
    stats.width = vp.width;
    stats.height = vp.height;
    if (vp.width <= 0 || vp.height <= 0) return;
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_SCISSOR_TEST);  // clear only our rectangle of a shared framebuffer
    glScissor(vp.x, vp.y, vp.width, vp.height);
    const Color& bg = scene.background;
    glClearColor(bg.r, bg.g, bg.b, bg.a);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const float aspect = static_cast<float>(vp.width) / vp.height;
    // Depth range from the scene's extent around the target, not only the box.
    const float reach = scene.bounding_radius() + (scene.bounds_centre() - camera.target).norm();
    const Mat4f view = camera.view();
    const Mat4f proj = camera.projection(aspect, reach);
    const float px_scale =
        2.0f * std::tan(0.5f * camera.fov_y_deg * static_cast<float>(M_PI) / 180) / vp.height;

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);

    // Opaque: spheres, then chains.
    if (!scene.spheres.empty()) {
      sphere_data.resize(scene.spheres.size() * 8);
      float* d = sphere_data.data();
      for (const SphereInstance& s : scene.spheres) {
        *d++ = s.centre.x(), *d++ = s.centre.y(), *d++ = s.centre.z(), *d++ = s.radius;
        *d++ = s.color.r, *d++ = s.color.g, *d++ = s.color.b, *d++ = s.color.a;
      }
      glUseProgram(sphere_prog);
      set_mat(sphere_prog, "view", view);
      set_mat(sphere_prog, "proj", proj);
      glBindVertexArray(sphere_vao);
      glBindBuffer(GL_ARRAY_BUFFER, sphere_vbo);
      glBufferData(GL_ARRAY_BUFFER, sphere_data.size() * sizeof(float), sphere_data.data(),
                   GL_STREAM_DRAW);
      glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(scene.spheres.size()));
    }
    segment_data.clear();
    for (const Segment& s : scene.segments) push_segment(segment_data, s.a, s.b, s.width, s.color);
    draw_segments(segment_data, view, proj, 0, true);

    // Walls: translucent faces (depth-tested, not depth-written) and edges.
    if (scene.box.visible) {
      const Vec3f& lo = scene.box.min;
      const Vec3f& hi = scene.box.max;
      const auto corner = [&](int k) {
        return Vec3f(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
      };
      if (scene.box.style == WallStyle::Translucent) {
        static constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                             {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
        std::vector<float> tri;
        for (const auto& f : kFaces) {
          for (int k : {0, 1, 2, 0, 2, 3}) {
            const Vec3f p = corner(f[k]);
            tri.insert(tri.end(), {p.x(), p.y(), p.z()});
          }
        }
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
        glUseProgram(flat_prog);
        set_mat(flat_prog, "view", view);
        set_mat(flat_prog, "proj", proj);
        const Color& c = scene.box.face;
        glUniform4f(glGetUniformLocation(flat_prog, "color"), c.r, c.g, c.b, c.a);
        glBindVertexArray(flat_vao);
        glBindBuffer(GL_ARRAY_BUFFER, flat_vbo);
        glBufferData(GL_ARRAY_BUFFER, tri.size() * sizeof(float), tri.data(), GL_STREAM_DRAW);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(tri.size() / 3));
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
        stats.box_faces = 6;
      }
      std::vector<SegmentGpu> edges;
      for (int k = 0; k < 8; ++k) {
        for (int bit : {1, 2, 4}) {
          if (!(k & bit)) push_segment(edges, corner(k), corner(k | bit), 1.5f, scene.box.edge);
        }
      }
      draw_segments(edges, view, proj, px_scale, false);
      stats.box_edges = edges.size();
    }

    // Overlay on top of everything.
    const std::vector<OverlayVertex> overlay = build_overlay(scene, vp.width, vp.height);
    if (!overlay.empty()) {
      glDisable(GL_DEPTH_TEST);
      glEnable(GL_BLEND);
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      glUseProgram(overlay_prog);
      glUniform2f(glGetUniformLocation(overlay_prog, "size"), static_cast<float>(vp.width),
                  static_cast<float>(vp.height));
      glBindVertexArray(overlay_vao);
      glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo);
      glBufferData(GL_ARRAY_BUFFER, overlay.size() * sizeof(OverlayVertex), overlay.data(),
                   GL_STREAM_DRAW);
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(overlay.size()));
      glDisable(GL_BLEND);
    }

    // Leave a neutral state for whoever draws next (e.g. ImGui).
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glUseProgram(0);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);

    stats.spheres = scene.spheres.size();
    stats.segments = scene.segments.size();
    stats.overlay_triangles = overlay.size() / 3;
    stats.color_bars = scene.color_bars.size();
    stats.hud_lines = scene.hud.size();
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

void Renderer::draw(const Scene& scene, const OrbitCamera& camera, const Viewport& viewport) {
  impl_->draw(scene, camera, viewport);
}

const FrameStats& Renderer::last_stats() const {
  return impl_->stats;
}

Image read_framebuffer(int width, int height) {
  Image img;
  img.width = width;
  img.height = height;
  img.bottom_up = true;
  img.rgba.resize(static_cast<size_t>(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR) throw RenderError("glReadPixels failed, GL error " + std::to_string(err));
  return img;
}

}  // namespace triax::render
