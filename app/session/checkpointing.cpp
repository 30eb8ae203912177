#include "app/session/checkpointing.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "app/formats/checkpoint_file.hpp"
#include "app/formats/config_file.hpp"
#include "engine/world.hpp"

namespace triax {

namespace fs = std::filesystem;

CheckpointPolicy parse_checkpoint_every(const std::string& text) {
  CheckpointPolicy p;
  p.adaptive = false;
  if (text == "off" || text == "0") {
    p.off = true;
    return p;
  }
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  const std::string unit = text.substr(used);
  const double scale = unit == "s"     ? 1.0
                       : unit == "min" ? 60.0
                       : unit == "h"   ? 3600.0
                       : unit == "%"   ? -0.01
                                       : 0.0;
  if (used == 0 || scale == 0 || !(v > 0) || !std::isfinite(v))
    throw std::invalid_argument("--checkpoint-every '" + text +
                                "': expected wall time (30s, 5min, 1h), axial strain (0.5%) "
                                "or off, with a positive number");
  if (scale < 0)
    p.every_strain = -scale * v;
  else
    p.every_seconds = scale * v;
  return p;
}

std::string checkpoint_path(const std::string& dir, bool previous) {
  const std::string p = (fs::path(dir) / "checkpoint.h5").string();
  return previous ? previous_checkpoint_path(p) : p;
}

namespace {
std::string value_text(const ConfigValue& v) {
  struct Print {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const {
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, d);  // shortest exact text
      return std::string(buf, r.ptr);
    }
    std::string operator()(const std::string& s) const { return '"' + s + '"'; }
    std::string operator()(const std::array<double, 3>& a) const {
      std::string out = "[";
      for (int k = 0; k < 3; ++k) out.append(k ? ", " : "").append((*this)(a[k]));
      return out.append("]");
    }
  };
  return std::visit(Print{}, v);
}

std::string config_text(TriaxConfig cfg) {
  cfg.test.threads = 0;  // results do not depend on it: any count may resume
  return to_toml(cfg);
}
}  // namespace

Checkpointer::Checkpointer(const CheckpointPolicy& policy, const std::string& dir,
                           const TriaxConfig& cfg)
    : policy_(policy), path_(checkpoint_path(dir)), cfg_(cfg), last_(Clock::now()) {
  if (policy_.every_strain > 0) next_strain_ = policy_.every_strain;
}

void Checkpointer::after_chunk(const TriaxialTest& test, size_t snapshots) {
  if (policy_.off) return;
  if (policy_.every_strain > 0) {
    if (test.stage() != Stage::Shear) return;
    const double eps = test.progress().axial_strain;
    // At the start of the shear stage, then at each multiple of the interval.
    if (shear_seen_ && eps < next_strain_) return;
    shear_seen_ = true;
    while (next_strain_ <= eps) next_strain_ += policy_.every_strain;
    save(test, snapshots);
    return;
  }
  const double since = std::chrono::duration<double>(Clock::now() - last_).count();
  const double interval =
      policy_.adaptive ? std::max(policy_.every_seconds, 50 * last_cost_) : policy_.every_seconds;
  if (since >= interval) save(test, snapshots);
}

void Checkpointer::save(const TriaxialTest& test, size_t snapshots) {
  if (policy_.off) return;
  const auto t0 = Clock::now();
  try {
    write_session_checkpoint(
        path_, cfg_, [&](StateWriter& w) { test.save_state(w); }, snapshots);
    ++written_;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "triax: warning: checkpoint not written (the run goes on): %s\n",
                 e.what());
  }
  last_ = Clock::now();
  last_cost_ = std::chrono::duration<double>(last_ - t0).count();
}

void write_session_checkpoint(const std::string& path, const TriaxConfig& cfg,
                              const std::function<void(StateWriter&)>& state, size_t snapshots) {
  const int64_t n = static_cast<int64_t>(snapshots);
  write_checkpoint(path, config_text(cfg), [&](StateWriter& w) {
    state(w);
    put_value(w, "session/snapshots", n);
  });
}

TriaxConfig checkpoint_config(const std::string& path) {
  const CheckpointReader r(path, false);
  return parse_config(r.config_toml(), path + ":/config_toml");
}

void check_same_config(const TriaxConfig& cfg, const TriaxConfig& checkpoint_cfg,
                       const std::string& what) {
  const std::vector<ConfigEntry> a = config_entries(cfg), b = config_entries(checkpoint_cfg);
  std::string diff;
  for (size_t k = 0; k < a.size() && k < b.size(); ++k) {
    if (a[k].key == "test.threads" || a[k].value == b[k].value) continue;
    diff += (diff.empty() ? "" : ", ") + a[k].key + " = " + value_text(a[k].value) + " here, " +
            value_text(b[k].value) + " in the checkpoint";
  }
  if (a.size() != b.size()) diff += (diff.empty() ? "" : ", ") + std::string("(key count)");
  if (!diff.empty())
    throw CheckpointError(what + ": the config does not match the checkpoint's (differs in " +
                          diff + "); a checkpoint continues only the run that wrote it");
}

ResumePoint load_resume_point(const std::string& path, const TriaxConfig& cfg,
                              bool allow_other_engine) {
  // The reader has refused another state layout (naming both); the physics version
  // decides whether the run continues bitwise.
  const CheckpointReader r(path);
  std::string not_bitwise;
  if (r.engine().physics != kPhysicsVersion) {
    const std::string theirs =
        r.engine().physics > 0 ? "physics version " + std::to_string(r.engine().physics)
                               : "an engine before physics versions (" + r.engine_version() + ")";
    const std::string what = "written by " + theirs + ", this triax has physics version " +
                             std::to_string(kPhysicsVersion);
    if (!allow_other_engine)
      throw CheckpointError(path + ": " + what +
                            ": it would not continue bitwise; resume it with the triax that "
                            "wrote it, start the run again, or continue it anyway with "
                            "--allow-other-engine");
    not_bitwise = "Resumed from " + path + ", " + what +
                  " (--allow-other-engine): not bitwise the uninterrupted run.";
  }
  TriaxConfig saved;
  try {
    saved = parse_config(r.config_toml(), path + ":/config_toml");
  } catch (const ConfigError& e) {
    throw CheckpointError(path + ": its config does not parse: " + e.what());
  }
  check_same_config(cfg, saved, path);
  ResumePoint rp;
  try {
    rp.test = TriaxialTest::restore(cfg, r);
    const int64_t snapshots = get_value<int64_t>(r, "session/snapshots");
    if (snapshots < 0) throw StateError("session/snapshots is negative");
    rp.snapshots = static_cast<size_t>(snapshots);
  } catch (const StateError& e) {
    throw CheckpointError(path + ": " + e.what());
  }
  if (!not_bitwise.empty()) {
    std::fprintf(stderr, "triax: warning: %s\n", not_bitwise.c_str());
    rp.test->add_note(not_bitwise);
  }
  return rp;
}

}  // namespace triax
