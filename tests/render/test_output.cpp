// PNG files, the ffmpeg movie writer and the frame recorder.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <stb_image.h>

#include "render/backend_null.hpp"
#include "render/frame_recorder.hpp"
#include "render/image.hpp"
#include "render/movie_writer.hpp"

using namespace triax;
using namespace triax::render;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("triax-render-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// Bottom-up image whose top row is red and bottom row blue.
Image striped(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.bottom_up = true;
  img.rgba.assign(static_cast<size_t>(w) * h * 4, 255);
  for (int y = 0; y < h; ++y) {  // storage row y is picture row h-1-y
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &img.rgba[(static_cast<size_t>(y) * w + x) * 4];
      const bool top = y == h - 1, bottom = y == 0;
      p[0] = top ? 255 : 0;
      p[1] = static_cast<uint8_t>(x * 255 / (w - 1));
      p[2] = bottom ? 255 : 0;
    }
  }
  return img;
}

Snapshot tiny_snapshot(double shift) {
  Snapshot s;
  s.positions = {Vec3(0 + shift, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  s.radii = {0.3, 0.4, 0.5};
  s.orientations.assign(3, Quat::Identity());
  SnapshotContact c;
  c.a = 0;
  c.b = 1;
  c.fn = 10 + shift;
  s.contacts = {c};
  return s;
}

std::string run_capture(const std::string& cmd) {
  std::string out;
  FILE* f = ::popen(cmd.c_str(), "r");
  if (!f) return out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f)) out += buf;
  ::pclose(f);
  return out;
}

}  // namespace

TEST(Png, WrittenTopRowFirstAndReadable) {
  const fs::path dir = temp_dir("png");
  const std::string path = (dir / "a.png").string();
  const Image img = striped(16, 8);
  write_png(path, img);
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(w, 16);
  EXPECT_EQ(h, 8);
  EXPECT_EQ(data[0], 255);  // first file row = top of the picture = red
  EXPECT_EQ(data[2], 0);
  const unsigned char* last = data + (7 * 16) * 4;
  EXPECT_EQ(last[0], 0);
  EXPECT_EQ(last[2], 255);           // bottom blue
  EXPECT_EQ(data[15 * 4 + 1], 255);  // green ramps left to right
  stbi_image_free(data);
  EXPECT_EQ(img.pixel(0, 0)[0], 255);
  EXPECT_EQ(img.flipped().pixel(0, 0)[0], 255);  // pixel() hides the storage order
  fs::remove_all(dir);
}

TEST(Png, UnwritablePathIsAnError) {
  EXPECT_THROW(write_png("/nonexistent-dir-triax/x.png", striped(4, 4)), RenderError);
  Image bad;
  EXPECT_THROW(write_png("/tmp/x.png", bad), RenderError);
}

TEST(Movie, MissingFfmpegIsAClearError) {
  MovieOptions o;
  o.path = (temp_dir("noffmpeg") / "m.mp4").string();
  o.ffmpeg = "ffmpeg-that-does-not-exist-triax";
  try {
    MovieWriter m(o);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("not found on PATH"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(find_executable("ffmpeg-that-does-not-exist-triax").has_value());
  EXPECT_TRUE(find_executable("sh").has_value());
}

TEST(Movie, UnwritableDirectoryIsAClearError) {
  if (!find_executable("ffmpeg")) GTEST_SKIP() << "ffmpeg not installed";
  MovieOptions o;
  o.path = "/etc/passwd/sub/m.mp4";  // a file where a directory should be
  EXPECT_THROW(MovieWriter m(o), RenderError);
}

TEST(Movie, DeadEncoderGivesAnErrorNotSigpipe) {
  // `false` exits at once: writes hit a closed pipe, which must come back as an error.
  const auto f = find_executable("false");
  ASSERT_TRUE(f.has_value());
  MovieOptions o;
  o.path = (temp_dir("dead") / "m.mp4").string();
  o.width = 256;
  o.height = 256;
  o.ffmpeg = *f;
  MovieWriter m(o);
  ::usleep(200000);
  bool threw = false;
  try {
    for (int k = 0; k < 50; ++k) m.add_frame(striped(256, 256));  // > pipe buffer
    m.finish();
  } catch (const RenderError& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos);
  }
  EXPECT_TRUE(threw);
}

TEST(Movie, WritesAPlayableH264File) {
  if (!find_executable("ffmpeg") || !find_executable("ffprobe")) GTEST_SKIP() << "no ffmpeg";
  const fs::path dir = temp_dir("movie");
  MovieOptions o;
  o.path = (dir / "sub" / "m.mp4").string();  // directory created on the way
  o.width = 64;
  o.height = 48;
  o.fps = 10;
  {
    MovieWriter m(o);
    for (int k = 0; k < 12; ++k) m.add_frame(striped(64, 48));
    m.finish();
    EXPECT_EQ(m.frames(), 12u);
  }
  ASSERT_TRUE(fs::exists(o.path));
  const std::string info = run_capture(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,pix_fmt,nb_read_frames,width,height -of default=nw=1 '" +
      o.path + "'");
  EXPECT_NE(info.find("codec_name=h264"), std::string::npos) << info;
  EXPECT_NE(info.find("pix_fmt=yuv420p"), std::string::npos) << info;
  EXPECT_NE(info.find("nb_read_frames=12"), std::string::npos) << info;
  EXPECT_NE(info.find("width=64"), std::string::npos) << info;
  fs::remove_all(dir);
}

TEST(FrameRecorder, WritesNumberedPngsWithTheNullBackend) {
  const fs::path dir = temp_dir("rec");
  RecorderOptions o;
  o.out_dir = (dir / "frames").string();
  o.backend = BackendKind::Null;
  o.width = 64;
  o.height = 32;
  o.view = View::Both;
  o.color = ColorMode::Displacement;
  o.orbit_deg_per_frame = 10;
  FrameRecorder rec(o);
  for (int k = 0; k < 3; ++k) rec.add(tiny_snapshot(0.01 * k));
  rec.finish();
  EXPECT_EQ(rec.frames(), 3u);
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_00000.png"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_00002.png"));
  EXPECT_EQ(rec.last_png(), (dir / "frames" / "frame_00002.png").string());
  auto& nb = dynamic_cast<NullBackend&>(rec.backend());
  EXPECT_EQ(nb.frames_drawn(), 3u);
  EXPECT_EQ(nb.last_stats().spheres, 3u);
  EXPECT_EQ(nb.last_stats().segments, 1u);
  // Orbit: the camera turned 10 degrees per frame from the framed start.
  EXPECT_NEAR(rec.camera().azimuth_deg, 35 + 30, 1e-4);
  // Displacement measured from the first snapshot: 20 mm for sphere 0 in the last frame.
  ASSERT_FALSE(nb.last_scene().color_bars.empty());
  EXPECT_NEAR(nb.last_scene().color_bars[0].max, 20.0, 1e-6);
  fs::remove_all(dir);
}

TEST(FrameRecorder, RangesOnlyGrow) {
  const fs::path dir = temp_dir("sticky");
  RecorderOptions o;
  o.out_dir = dir.string();
  o.backend = BackendKind::Null;
  o.width = 32;
  o.height = 32;
  o.color = ColorMode::Displacement;
  FrameRecorder rec(o);
  rec.add(tiny_snapshot(0));
  rec.add(tiny_snapshot(0.05));
  rec.add(tiny_snapshot(0.01));  // moved back: the scale keeps 50 mm
  auto& nb = dynamic_cast<NullBackend&>(rec.backend());
  EXPECT_NEAR(nb.last_scene().color_bars[0].max, 50.0, 1e-6);
  fs::remove_all(dir);
}

TEST(FrameRecorder, BadOptionsAreErrors) {
  RecorderOptions o;
  o.backend = BackendKind::Null;
  EXPECT_THROW(FrameRecorder r(o), RenderError);  // no output at all
  o.out_dir = "/etc/passwd/frames";               // cannot be created
  EXPECT_THROW(FrameRecorder r(o), RenderError);
  o.out_dir = "/tmp";
  o.width = 0;
  EXPECT_THROW(FrameRecorder r(o), RenderError);
  o.width = 64;
  o.movie_path = "/tmp/triax-m.mp4";
  o.ffmpeg = "no-such-ffmpeg-triax";
  EXPECT_THROW(FrameRecorder r(o), RenderError);
}

TEST(FrameRecorder, OsMesaMovieEndToEnd) {
  if (!find_executable("ffmpeg") || !find_executable("ffprobe")) GTEST_SKIP() << "no ffmpeg";
  const fs::path dir = temp_dir("e2e");
  RecorderOptions o;
  o.out_dir = (dir / "png").string();
  o.movie_path = (dir / "movie.mp4").string();
  o.width = 160;
  o.height = 90;
  o.view = View::Both;
  {
    FrameRecorder rec(o);
    for (int k = 0; k < 5; ++k) rec.add(tiny_snapshot(0.02 * k));
    rec.finish();
  }
  const std::string info = run_capture(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,pix_fmt,nb_read_frames -of default=nw=1 '" +
      o.movie_path + "'");
  EXPECT_NE(info.find("nb_read_frames=5"), std::string::npos) << info;
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load((dir / "png" / "frame_00004.png").c_str(), &w, &h, &n, 4);
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(w, 160);
  // Not blank: some pixel differs from the corner (background).
  bool varied = false;
  for (int i = 0; i < w * h && !varied; ++i)
    varied = data[4 * i] != data[0] || data[4 * i + 1] != data[1];
  EXPECT_TRUE(varied);
  stbi_image_free(data);
  fs::remove_all(dir);
}
