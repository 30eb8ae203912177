// TriaxialTest::save_state / restore (triaxial_test.hpp).
#include <cmath>

#include "engine/material_state.hpp"
#include "engine/state_layout.hpp"
#include "engine/triaxial_test.hpp"
#include "engine/world.hpp"

namespace triax {

namespace {

constexpr int kCurveDoubles = kCurvePointDoubles;  // CurvePoint's doubles after the step, in order

void curve_values(const CurvePoint& c, double* v) {
  const double all[kCurveDoubles] = {
      c.time, c.eps1,     c.epsv,         c.eps3,       c.sigma1,           c.sigma3,          c.q,
      c.p,    c.porosity, c.coordination, c.unbalanced, c.sliding_fraction, c.rolling_fraction};
  std::copy(all, all + kCurveDoubles, v);
}

CurvePoint curve_point(int64_t step, const double* v) {
  CurvePoint c;
  c.step = step;
  c.time = v[0];
  c.eps1 = v[1];
  c.epsv = v[2];
  c.eps3 = v[3];
  c.sigma1 = v[4];
  c.sigma3 = v[5];
  c.q = v[6];
  c.p = v[7];
  c.porosity = v[8];
  c.coordination = v[9];
  c.unbalanced = v[10];
  c.sliding_fraction = v[11];
  c.rolling_fraction = v[12];
  return c;
}

// The test parameters the driver reads, as bits: a config that went through text (kPa,
// decimal) could come back an ulp away.
constexpr int kTestDoubles = kTestConfigDoubles;
std::vector<double> test_values(const TestConfig& t) {
  return {t.sigma3,
          t.axial_strain_max,
          t.inertial_number,
          t.strain_rate,
          t.record_interval,
          t.snapshot_interval,
          t.small_strain,
          t.stress_tolerance,
          t.unbalanced_tolerance,
          t.dt_safety,
          t.dt,
          t.servo_gain,
          t.compaction_mu_deg};
}
void set_test_values(TestConfig& t, const std::vector<double>& v) {
  double* fields[kTestDoubles] = {&t.sigma3,
                                  &t.axial_strain_max,
                                  &t.inertial_number,
                                  &t.strain_rate,
                                  &t.record_interval,
                                  &t.snapshot_interval,
                                  &t.small_strain,
                                  &t.stress_tolerance,
                                  &t.unbalanced_tolerance,
                                  &t.dt_safety,
                                  &t.dt,
                                  &t.servo_gain,
                                  &t.compaction_mu_deg};
  for (int k = 0; k < kTestDoubles; ++k) *fields[k] = v[k];
}

}  // namespace

void TriaxialTest::save_state(StateWriter& out) const {
  put_value(out, "test/stage", int64_t(stage_));
  put_array(out, "test/message", std::vector<uint8_t>(message_.begin(), message_.end()));
  put_array(out, "test/material", material_state(cfg_.material));
  put_array(out, "test/config_test", test_values(cfg_.test));
  put_value(out, "test/config_max_isotropic_steps", cfg_.test.max_isotropic_steps);
  put_value(out, "test/strain_rate", strain_rate_);
  put_value(out, "test/step0", step0_);
  put_value(out, "test/growth_target_scale", growth_target_scale_);
  put_value(out, "test/current_scale", current_scale_);
  put_array(out, "test/counters",
            std::vector<int64_t>{phase_steps_, relax_steps_, growth_cycles_, stalled_cycles_,
                                 isotropic_steps_});
  put_value(out, "test/iso_error", iso_error_);
  put_array(out, "test/servo_integral",
            std::vector<double>(servo_integral_.begin(), servo_integral_.end()));
  put_array(out, "test/shear_reference", std::vector<double>{h0_, lx0_, lz0_, v0_});
  put_value(out, "test/next_record", next_record_);
  put_value(out, "test/next_snapshot", next_snapshot_);
  put_value(out, "test/initial_porosity", initial_porosity_);
  put_value(out, "test/wall_seconds", wall_seconds_);
  std::vector<int64_t> steps(curve_.size());
  std::vector<double> values(curve_.size() * kCurveDoubles);
  for (size_t k = 0; k < curve_.size(); ++k) {
    steps[k] = curve_[k].step;
    curve_values(curve_[k], &values[k * kCurveDoubles]);
  }
  put_array(out, "test/curve/step", steps);
  put_array(out, "test/curve/values", values);
  world_->save_state(out, "world");
}

TriaxialTest::TriaxialTest(const TriaxConfig& cfg, RestoreTag)
    : cfg_(cfg), world_(std::make_unique<World>(cfg.material, cfg.wall)) {
  world_->set_threads(cfg_.test.threads);
}

std::unique_ptr<TriaxialTest> TriaxialTest::restore(const TriaxConfig& cfg, const StateReader& in) {
  std::unique_ptr<TriaxialTest> t(new TriaxialTest(cfg, RestoreTag{}));
  const int64_t stage = get_value<int64_t>(in, "test/stage");
  if (stage < int64_t(Stage::Generation) || stage > int64_t(Stage::Failed))
    throw StateError("inconsistent state: test/stage " + std::to_string(stage));
  t->stage_ = static_cast<Stage>(stage);
  std::vector<uint8_t> msg;
  get_array(in, "test/message", msg);
  t->message_.assign(msg.begin(), msg.end());
  std::vector<double> mat;
  get_array(in, "test/material", mat, kMaterialStateDoubles);
  // the live parameters (the studio may change them)
  set_material_state(t->cfg_.material, mat);
  std::vector<double> test_config;
  get_array(in, "test/config_test", test_config, kTestDoubles);
  set_test_values(t->cfg_.test, test_config);  // the thread count stays cfg's
  t->cfg_.test.max_isotropic_steps = get_value<int64_t>(in, "test/config_max_isotropic_steps");
  t->strain_rate_ = get_value<double>(in, "test/strain_rate");
  t->step0_ = get_value<int64_t>(in, "test/step0");
  t->growth_target_scale_ = get_value<double>(in, "test/growth_target_scale");
  t->current_scale_ = get_value<double>(in, "test/current_scale");
  std::vector<int64_t> counters;
  get_array(in, "test/counters", counters, 5);
  t->phase_steps_ = counters[0];
  t->relax_steps_ = counters[1];
  t->growth_cycles_ = counters[2];
  t->stalled_cycles_ = counters[3];
  t->isotropic_steps_ = counters[4];
  t->iso_error_ = get_value<double>(in, "test/iso_error");
  std::vector<double> servo, ref;
  get_array(in, "test/servo_integral", servo, 6);
  std::copy(servo.begin(), servo.end(), t->servo_integral_.begin());
  get_array(in, "test/shear_reference", ref, 4);
  t->h0_ = ref[0];
  t->lx0_ = ref[1];
  t->lz0_ = ref[2];
  t->v0_ = ref[3];
  t->next_record_ = get_value<double>(in, "test/next_record");
  t->next_snapshot_ = get_value<double>(in, "test/next_snapshot");
  t->initial_porosity_ = get_value<double>(in, "test/initial_porosity");
  t->wall_seconds_ = get_value<double>(in, "test/wall_seconds");
  std::vector<int64_t> steps;
  std::vector<double> values;
  get_array(in, "test/curve/step", steps);
  get_array(in, "test/curve/values", values, steps.size() * kCurveDoubles);
  t->curve_.resize(steps.size());
  for (size_t k = 0; k < steps.size(); ++k)
    t->curve_[k] = curve_point(steps[k], &values[k * kCurveDoubles]);
  // A shear stage measures strains against its reference lengths: they must be positive.
  if (t->stage_ == Stage::Shear && !(t->h0_ > 0 && t->lx0_ > 0 && t->lz0_ > 0 && t->v0_ > 0))
    throw StateError("inconsistent state: shear stage without its reference lengths");
  if (t->stage_ == Stage::Shear && !(t->cfg_.test.record_interval > 0))
    throw StateError("inconsistent state: shear stage with record interval <= 0");
  t->world_->load_state(in, "world");
  return t;
}

}  // namespace triax
