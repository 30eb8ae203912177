// `triax render` glue: a small results.h5 with snapshots becomes PNG frames; bad input
// gets exit code 2 and a message, never a crash.
#include <gtest/gtest.h>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>

#include "app/cli/render_command.hpp"
#include "app/formats/results_file.hpp"

using namespace triax;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("triax-render-cmd-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

Snapshot snap(int k) {
  Snapshot s;
  s.step = 100 * k;
  s.positions = {Vec3(0.01 * k, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  s.radii = {0.3, 0.4, 0.5};
  s.orientations.assign(3, Quat::Identity());
  s.velocities.assign(3, Vec3::Zero());
  s.angular_velocities.assign(3, Vec3::Zero());
  SnapshotContact c;
  c.a = 0;
  c.b = 1;
  c.fn = 10;
  s.contacts = {c};
  s.test.stage = k < 1 ? "isotropic" : "shear";
  return s;
}

std::string results_with(const fs::path& dir, int snapshots) {
  const std::string path = (dir / "results.h5").string();
  ResultsWriter w(path, TriaxConfig{});
  for (int k = 0; k < snapshots; ++k) w.write_snapshot(snap(k));
  w.flush();
  return path;
}

}  // namespace

TEST(RenderCommand, WritesOneFramePerPickedSnapshot) {
  const fs::path dir = temp_dir("ok");
  RenderCommandOptions o;
  o.results = results_with(dir, 5);
  o.out_dir = (dir / "frames").string();
  o.width = 96;
  o.height = 64;
  o.every = 2;  // 0, 2, 4
  o.view = "both";
  o.color = "displacement";
  EXPECT_EQ(run_render_command(o), 0);
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_00000.png"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_00002.png"));
  EXPECT_FALSE(fs::exists(dir / "frames" / "frame_00003.png"));
  fs::remove_all(dir);
}

TEST(RenderCommand, BadInputIsExitCode2) {
  const fs::path dir = temp_dir("bad");
  RenderCommandOptions o;
  o.out_dir = (dir / "frames").string();
  o.results = (dir / "missing.h5").string();
  EXPECT_EQ(run_render_command(o), 2);  // unreadable file
  o.results = results_with(dir, 0);
  EXPECT_EQ(run_render_command(o), 2);  // no snapshots
  o.results = results_with(dir, 2);
  o.view = "everything";
  EXPECT_EQ(run_render_command(o), 2);
  o.view = "spheres";
  o.color = "speed";
  EXPECT_EQ(run_render_command(o), 2);
  o.color = "radius";
  o.out_dir = "/etc/passwd/frames";
  EXPECT_EQ(run_render_command(o), 2);  // cannot create the directory
  o.out_dir = (dir / "frames").string();
  o.every = 0;
  EXPECT_EQ(run_render_command(o), 2);
  fs::remove_all(dir);
}

TEST(RenderCommand, RegistersWithCli11AndReportsTheCode) {
  const fs::path dir = temp_dir("cli");
  const std::string results = results_with(dir, 0);
  CLI::App app("triax");
  add_render_command(app);
  const std::string out = (dir / "f").string();
  std::vector<std::string> args = {"triax",   "render", results,    "--out", out,
                                   "--width", "64",     "--height", "48"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  int code = 0;
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    code = app.exit(e);
  }
  EXPECT_EQ(code, 2);  // a file without snapshots
  fs::remove_all(dir);
}
