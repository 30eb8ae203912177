// Snapshots to PNG frames and/or a movie in one object, for `triax render` and
// `triax run --movie`:
//   FrameRecorder rec(options);  for (...) rec.add(snapshot);  rec.finish();
// The camera is framed on the first snapshot and kept (optionally orbiting), and colour
// ranges only grow across frames, so a movie does not flicker.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "engine/snapshot.hpp"
#include "render/backend.hpp"
#include "render/camera.hpp"
#include "render/movie_writer.hpp"
#include "render/scene.hpp"

namespace triax::render {

struct RecorderOptions {
  View view = View::Spheres;
  ColorMode color = ColorMode::Radius;
  int width = 1280, height = 720;
  int fps = 30;
  std::string out_dir;            // PNG frames out_dir/frame_00000.png ...; empty: no PNGs
  std::string movie_path;         // H.264 movie; empty: no movie
  float orbit_deg_per_frame = 0;  // camera azimuth turn per frame
  BackendKind backend = BackendKind::OsMesa;
  SceneOptions scene;                 // the rest of the look (view and color above win)
  std::optional<OrbitCamera> camera;  // default: framed on the first snapshot's box
  bool sticky_ranges = true;          // colour/force ranges never shrink across frames
  // Displacement/rotation reference; default: the first snapshot added, replaced by the
  // first one in the "shear" stage.
  std::optional<Snapshot> reference;
  std::string ffmpeg = "ffmpeg";
  // Frames composed of more than the 3-D view (`triax render --with-plots`, side by
  // side): the view is rendered at view_width x view_height (0: width x height) and the
  // caller hands whole width x height frames to write().
  int view_width = 0, view_height = 0;
  bool render_only = false;  // no PNGs and no movie: render() only
  // The studio's cut-away: spheres between the camera and a plane facing it are left out;
  // the plane passes through the box centre moved by cut x half the box's half-diagonal
  // towards the camera (the studio's slider, -1..1).
  std::optional<float> cut;
};

class FrameRecorder {
 public:
  // Creates out_dir and starts ffmpeg as needed; throws RenderError (no PNG dir and no
  // movie, unwritable directory, missing ffmpeg, no GL context).
  explicit FrameRecorder(RecorderOptions options);
  ~FrameRecorder();
  FrameRecorder(const FrameRecorder&) = delete;
  FrameRecorder& operator=(const FrameRecorder&) = delete;

  // Renders one frame. Displacement and rotation are measured from the first snapshot,
  // or from the first one in the "shear" stage once it arrives.
  void add(const Snapshot& snapshot);
  // The two halves of add(): the 3-D view of a snapshot (view size), and one finished
  // frame (width x height) to the PNGs and the movie.
  Image render(const Snapshot& snapshot);
  void write(const Image& frame);
  // Finishes the movie (waits for ffmpeg); throws RenderError if it failed.
  void finish();

  size_t frames() const { return frames_; }
  OrbitCamera& camera() { return camera_; }
  Backend& backend() { return *backend_; }
  const std::string& last_png() const { return last_png_; }
  double last_frame_ms() const { return last_ms_; }  // render + read back + write

 private:
  RecorderOptions opt_;
  std::unique_ptr<Backend> backend_;
  std::unique_ptr<MovieWriter> movie_;
  OrbitCamera camera_;
  bool camera_set_ = false;
  std::optional<Snapshot> reference_;
  bool fixed_reference_ = false;
  double sphere_max_ = 0, force_max_ = 0;
  size_t frames_ = 0;
  std::string last_png_;
  double last_ms_ = 0;
};

}  // namespace triax::render
