#include "app/cli/progress_line.hpp"

#include <cstdio>

#include "engine/world.hpp"

namespace triax {

ProgressLine::ProgressLine(std::string label, bool quiet)
    : label_(std::move(label)), quiet_(quiet) {
  start_ = last_print_ = stage_start_ = Clock::now();
}

void ProgressLine::update(const TriaxialTest& test, bool force) {
  const auto now = Clock::now();
  const Progress p = test.progress();
  if (p.stage != last_stage_) {
    last_stage_ = p.stage;
    stage_start_ = now;
    stage_fraction0_ = p.stage_fraction;
  }
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (quiet_ || (!force && since < 1.0)) return;
  const double rate = since > 0 ? (p.step - last_step_) / since : 0;
  last_step_ = p.step;
  last_print_ = now;
  char eta[64] = "";
  const double in_stage = std::chrono::duration<double>(now - stage_start_).count();
  const double done = p.stage_fraction - stage_fraction0_;
  if (p.stage == Stage::Shear && done > 1e-3)
    std::snprintf(eta, sizeof eta, ", ETA %.0f s", in_stage * (1 - p.stage_fraction) / done);
  char detail[160] = "";
  const World& w = test.world();
  if (p.stage == Stage::Generation)
    std::snprintf(detail, sizeof detail, "porosity %.3f -> %.3f", w.porosity(),
                  test.config().sample.porosity);
  else if (p.stage == Stage::Isotropic)
    // Both criteria of the stage's end, so that a stage that will not end says which.
    std::snprintf(detail, sizeof detail,
                  "wall stresses within %.1f %% of sigma3, unbalanced force ratio %.4f (< %g)",
                  100 * (1 - p.stage_fraction), w.observables().unbalanced_ratio,
                  test.config().test.unbalanced_tolerance);
  else if (p.stage == Stage::Shear && !test.curve().empty())
    std::snprintf(detail, sizeof detail, "eps1 %.2f %% (%.0f %%), q %.1f kPa, epsv %.2f %%",
                  100 * p.axial_strain, 100 * p.stage_fraction, test.curve().back().q / 1e3,
                  100 * test.curve().back().epsv);
  std::fprintf(stderr, "%s%s[%s] step %lld, %s, %.0f steps/s%s\n", label_.c_str(),
               label_.empty() ? "" : " ", stage_name(p.stage), static_cast<long long>(p.step),
               detail, rate, eta);
}

void ProgressLine::finish(const std::string& text) {
  if (quiet_) return;
  const double total = std::chrono::duration<double>(Clock::now() - start_).count();
  std::fprintf(stderr, "%s%s%s (%.1f s)\n", label_.c_str(), label_.empty() ? "" : " ", text.c_str(),
               total);
}

}  // namespace triax
