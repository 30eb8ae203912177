#include "render/frame_recorder.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

namespace triax::render {
namespace fs = std::filesystem;

FrameRecorder::FrameRecorder(RecorderOptions options) : opt_(std::move(options)) {
  if (opt_.out_dir.empty() && opt_.movie_path.empty() && !opt_.render_only) {
    throw RenderError("frame recorder: give an output directory for PNGs and/or a movie path");
  }
  if (opt_.width <= 0 || opt_.height <= 0 || opt_.width > 16384 || opt_.height > 16384) {
    throw RenderError("frame recorder: width and height must be in 1..16384");
  }
  if (opt_.fps <= 0) throw RenderError("frame recorder: fps must be positive");
  if (!opt_.out_dir.empty()) {
    std::error_code ec;
    fs::create_directories(opt_.out_dir, ec);
    if (!fs::is_directory(opt_.out_dir)) {
      throw RenderError("cannot create the output directory " + opt_.out_dir +
                        (ec ? ": " + ec.message() : ""));
    }
    if (::access(opt_.out_dir.c_str(), W_OK) != 0) {
      throw RenderError("the output directory " + opt_.out_dir + " is not writable");
    }
  }
  if (!opt_.movie_path.empty() && !opt_.render_only) {
    MovieOptions mo;
    mo.path = opt_.movie_path;
    mo.width = opt_.width;
    mo.height = opt_.height;
    mo.fps = opt_.fps;
    mo.ffmpeg = opt_.ffmpeg;
    movie_ = std::make_unique<MovieWriter>(mo);  // checks ffmpeg before any GL work
  }
  if (opt_.render_only) {
    opt_.out_dir.clear();
    opt_.movie_path.clear();
  }
  const int vw = opt_.view_width > 0 ? opt_.view_width : opt_.width;
  const int vh = opt_.view_height > 0 ? opt_.view_height : opt_.height;
  backend_ = make_backend(opt_.backend, vw, vh);
  opt_.scene.view = opt_.view;
  opt_.scene.color = opt_.color;
  if (opt_.reference) {
    reference_ = std::move(opt_.reference);
    fixed_reference_ = true;
  }
  if (opt_.camera) {
    camera_ = *opt_.camera;
    camera_set_ = true;
  }
}

FrameRecorder::~FrameRecorder() = default;  // MovieWriter's destructor closes ffmpeg

void FrameRecorder::add(const Snapshot& s) {
  const auto t0 = std::chrono::steady_clock::now();
  write(render(s));
  last_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Image FrameRecorder::render(const Snapshot& s) {
  if (!fixed_reference_ &&
      (!reference_ || (s.test.stage == "shear" && reference_->test.stage != "shear"))) {
    reference_ = s;
  }
  const int vw = backend_->width(), vh = backend_->height();
  Vec3f lo, hi;
  snapshot_box(s, lo, hi);
  if (!camera_set_) {
    camera_.azimuth_deg = 35;
    camera_.elevation_deg = 18;
    camera_.fit(lo, hi, static_cast<float>(vw) / vh);
    camera_set_ = true;
  }

  SceneOptions so = opt_.scene;
  if (opt_.sticky_ranges) {
    // Grow-only ranges: colours mean the same thing from one frame to the next.
    if (!opt_.scene.color_max && opt_.color != ColorMode::Radius &&
        opt_.color != ColorMode::Rolling) {
      const std::vector<double> v = sphere_scalars(s, &*reference_, opt_.color);
      for (double x : v) sphere_max_ = std::max(sphere_max_, x);
      if (sphere_max_ > 0) so.color_max = sphere_max_;
    }
    if (opt_.scene.chain_force_ref <= 0) {
      for (const SnapshotContact& c : s.contacts) force_max_ = std::max(force_max_, c.fn);
      so.chain_force_ref = force_max_;
    }
  }
  if (opt_.cut) {  // as the studio's view (view3d_panel.cpp)
    const Vec3f n = (camera_.eye() - camera_.target).normalized();
    so.clip.enabled = true;
    so.clip.normal = n;
    so.clip.offset = n.dot(camera_.target) + *opt_.cut * 0.5f * (hi - lo).norm() * 0.5f;
  }
  const Scene scene = build_scene(s, &*reference_, so);
  backend_->draw(scene, camera_);
  Image img = backend_->read_pixels();
  camera_.orbit(opt_.orbit_deg_per_frame, 0);
  return img;
}

void FrameRecorder::write(const Image& img) {
  if (!opt_.out_dir.empty()) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", frames_);
    last_png_ = (fs::path(opt_.out_dir) / name).string();
    write_png(last_png_, img);
  }
  if (movie_) movie_->add_frame(img);
  ++frames_;
}

void FrameRecorder::finish() {
  if (movie_) movie_->finish();
}

}  // namespace triax::render
