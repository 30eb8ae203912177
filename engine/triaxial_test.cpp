#include "engine/triaxial_test.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "engine/error.hpp"
#include "engine/macro.hpp"
#include "engine/packing_io.hpp"
#include "engine/sample_generation.hpp"
#include "engine/world.hpp"

namespace triax {

namespace {
constexpr int kGrowthCycle = 25;         // steps between growth increments
constexpr int kConvergenceCheck = 50;    // steps between isotropic convergence checks
constexpr int kMaxStalledCycles = 400;   // growth cycles without growth before giving up
constexpr double kServoIntegral = 0.01;  // integral gain of the wall servo, per step
// Hertz-Mindlin stiffnesses grow with the overlaps: the time step follows them (its bound
// leaves room for the forces to grow 2.8 times, World::critical_time_step) this often. The
// isotropic stage refreshes it this often under either law: it starts from a sample with
// almost no contacts (generation ends by removing the overlaps), and a particle's critical
// step falls with the square root of its contact count as the walls close in. A step kept
// from the loose start ran ~2x past the stability limit once the sample was dense: the
// sample never came to rest (kinetic energy held by the instability against the damping)
// and the stage failed on its unbalanced-force criterion.
constexpr int kHertzDtInterval = 50;  // steps
// Under Hertz-Mindlin the first isotropic steps refresh it more often: a sample read from a
// packing starts with overlaps near zero, where the bound stands on the reference overlap,
// and walls closing at their speed limit press the first contacts far past it within a few
// dozen steps (measured: soft grains, E 1.5-9 GPa, blew up at steps 12-46 of 50, 95 of 720
// tests from packings). Every step for the first 100, every 10 up to 1,000; then as
// above. A function of the stage's step count, so a resumed test refreshes at the same steps.
bool isotropic_dt_refresh(bool hertz_law, int64_t step) {
  if (!hertz_law) return step % kHertzDtInterval == 0;
  if (step <= 100) return true;
  if (step <= 1000) return step % 10 == 0;
  return step % kHertzDtInterval == 0;
}

bool hertz(const Material& m) {
  return m.contact_law == ContactLaw::HertzMindlin;
}

double median_diameter(const World& w) {
  std::vector<double> r = w.particles().r;
  if (r.empty()) return 0;
  std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
  return 2 * r[r.size() / 2];
}

std::unique_ptr<World> world_from_packing(const Packing& pk, const Material& m,
                                          const WallMaterial& wm, int threads) {
  auto w = std::make_unique<World>(m, wm);
  for (size_t k = 0; k < pk.centers.size(); ++k) w->add_particle(pk.centers[k], pk.radii[k]);
  w->set_box(pk.box_lo, pk.box_hi);
  w->set_threads(threads);
  return w;
}
}  // namespace

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::Generation:
      return "generation";
    case Stage::Isotropic:
      return "isotropic";
    case Stage::Shear:
      return "shear";
    case Stage::Done:
      return "done";
    case Stage::Failed:
      return "failed";
  }
  return "?";
}

TriaxialTest::TriaxialTest(const TriaxConfig& cfg) : cfg_(cfg) {
  if (!cfg_.sample.packing_file.empty()) {
    // The packing goes before the first step, whose neighbour list sets the peak memory.
    world_ = world_from_packing(read_packing(cfg_.sample.packing_file), cfg_.material, cfg_.wall,
                                cfg_.test.threads);
    begin_isotropic();
    return;
  }
  Rng rng(cfg_.sample.seed);
  std::vector<double> radii = weibull_radii(cfg_.sample, rng);
  double vs = 0;
  for (double r : radii) vs += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const Vec3 size = cfg_.sample.size;
  const double volume = size.prod();
  // Place at a low solid fraction, then grow all radii to the target porosity.
  const double placement_fraction = 0.2;
  const double s0 = std::cbrt(placement_fraction * volume / vs);
  for (double& r : radii) r *= s0;
  const Packing pk = place_without_overlap(radii, Vec3::Zero(), size, rng);
  // Growth is frictionless and without rolling resistance: only the stiffnesses and the
  // density matter while the assembly is made (paper §8.1).
  Material growth = cfg_.material;
  growth.mu_deg = 0;
  growth.beta = 0;
  world_ = world_from_packing(pk, growth, WallMaterial{}, cfg_.test.threads);
  growth_target_scale_ = std::cbrt((1 - cfg_.sample.porosity) * volume / vs) / s0;
  strain_rate_ = 0;
  update_dt();
  stage_ = Stage::Generation;
}

TriaxialTest::TriaxialTest(const TriaxConfig& cfg, const World& prepared)
    : cfg_(cfg), world_(std::make_unique<World>(prepared)) {
  world_->set_threads(cfg_.test.threads);
  begin_isotropic();
}

TriaxialTest::~TriaxialTest() = default;

void TriaxialTest::update_dt() {
  world_->set_dt(cfg_.test.dt > 0 ? cfg_.test.dt
                                  : cfg_.test.dt_safety * world_->critical_time_step());
}

void TriaxialTest::set_stage(Stage s) {
  const Stage from = stage_;
  stage_ = s;
  if (events_.on_stage && from != s) events_.on_stage(from, s);
}

void TriaxialTest::run_generation() {
  while (stage_ == Stage::Generation) advance(1000);
}

bool TriaxialTest::advance(int64_t max_steps) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    // Stops at a stage boundary too, so callers can act between stages.
    const Stage at_start = stage_;
    for (int64_t k = 0; k < max_steps && stage_ == at_start; ++k) {
      if (stage_ == Stage::Generation)
        step_generation();
      else if (stage_ == Stage::Isotropic)
        step_isotropic();
      else if (stage_ == Stage::Shear)
        step_shear();
      else
        break;
    }
  } catch (const SimulationError& e) {
    message_ = e.what();
    set_stage(Stage::Failed);
    wall_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    throw;
  }
  wall_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stage_ != Stage::Done && stage_ != Stage::Failed;
}

void TriaxialTest::step_generation() {
  World& w = *world_;
  w.step();
  if (++phase_steps_ % kGrowthCycle != 0) return;
  if (hertz(cfg_.material)) update_dt();
  const double remaining = growth_target_scale_ / current_scale_;
  if (remaining > 1 + 1e-12) {
    // Grow faster while the spheres barely touch, wait while overlaps relax.
    const double overlap = w.max_overlap_ratio();
    double f = overlap < 0.002 ? 1.005 : (overlap < 0.01 ? 1.001 : 1.0);
    f = std::min(f, remaining);
    if (f > 1) {
      w.scale_radii(f);
      current_scale_ *= f;
      stalled_cycles_ = 0;
      if (++growth_cycles_ % 20 == 0) update_dt();
    } else if (++stalled_cycles_ > kMaxStalledCycles) {
      // Overlaps no longer relax: the frictionless assembly has jammed above the target.
      std::ostringstream m;
      m << "sample generation jammed at porosity " << w.porosity() << " before reaching "
        << cfg_.sample.porosity << " (overlaps stay above 1 % of the radii); use more spheres "
        << "or a larger box for the largest radius, or a higher sample.porosity";
      throw SimulationError(m.str(), w.step_count(), -1);
    }
    return;
  }
  // Target size reached: relax, then remove the remaining overlaps by shrinking radii.
  relax_steps_ += kGrowthCycle;
  const SnapshotObservables o = w.observables();
  // An assembly below jamming has rattlers, so the ratio may stay high: cap the wait.
  if (!(o.unbalanced_ratio < 0.01 || relax_steps_ >= 2000)) return;
  const ContactStore& c = w.contacts();
  const Particles& p = w.particles();
  std::vector<double> shrink(p.size(), 0.0);  // by id
  for (size_t k = 0; k < c.size(); ++k) {
    const uint32_t i = c.i[k], j = c.j[k];
    const double un = p.r[i] + p.r[j] - (p.x[j] - p.x[i]).norm();
    if (un <= 0) continue;
    shrink[p.id[i]] = std::max(shrink[p.id[i]], 0.5 * un);
    shrink[p.id[j]] = std::max(shrink[p.id[j]], 0.5 * un);
  }
  for (int wi = 0; wi < 6; ++wi) {
    const Wall& wall = w.walls()[wi];
    for (size_t s = 0; s < p.size(); ++s) {
      const double un = p.r[s] - wall.inward() * (p.x[s][wall.axis] - wall.position);
      if (un > 0) shrink[p.id[s]] = std::max(shrink[p.id[s]], un);
    }
  }
  for (uint32_t id = 0; id < shrink.size(); ++id)
    if (shrink[id] > 0) w.set_radius(id, p.r[w.slot_of_id()[id]] - shrink[id]);
  for (size_t s = 0; s < p.size(); ++s) {
    w.particles().v[s].setZero();
    w.particles().w[s].setZero();
  }
  w.set_material(cfg_.material);
  if (events_.on_sample_ready) events_.on_sample_ready();
  begin_isotropic();
}

Material TriaxialTest::material_for(Stage s) const {
  Material m = cfg_.material;
  if (s == Stage::Isotropic && cfg_.test.compaction_mu_deg >= 0)
    m.mu_deg = cfg_.test.compaction_mu_deg;
  return m;
}

void TriaxialTest::begin_isotropic() {
  World& w = *world_;
  w.set_material(material_for(Stage::Isotropic));
  w.invalidate_neighbors();
  w.step();  // forms the contacts so that the time step sees them
  update_dt();
  const double d50 = median_diameter(w);
  strain_rate_ =
      cfg_.test.strain_rate > 0
          ? cfg_.test.strain_rate
          : cfg_.test.inertial_number / (d50 * std::sqrt(cfg_.material.density / cfg_.test.sigma3));
  isotropic_steps_ = 0;
  set_stage(Stage::Isotropic);
}

void TriaxialTest::servo_wall(int k, double target_stress, double v_max) {
  Wall& wall = world_->walls()[k];
  const double err = target_stress * world_->walls().area(wall.axis) - wall.force;
  // Proportional part: move by the fraction `gain` of the displacement that would cancel
  // the force error, through the wall's current contact stiffness. Integral part: a wall
  // that must keep moving (dilation in shear) would otherwise lag by a steady error.
  if (wall.stiffness <= 0) {
    wall.velocity = wall.inward() * (err > 0 ? v_max : -v_max);
    return;
  }
  const double p = cfg_.test.servo_gain * err / (wall.stiffness * world_->dt());
  servo_integral_[k] = std::clamp(servo_integral_[k] + kServoIntegral * p, -v_max, v_max);
  wall.velocity = wall.inward() * std::clamp(p + servo_integral_[k], -v_max, v_max);
}

void TriaxialTest::step_isotropic() {
  World& w = *world_;
  for (int k = 0; k < 6; ++k)
    servo_wall(k, cfg_.test.sigma3, 2 * strain_rate_ * w.walls().length(k / 2));
  w.step();
  ++isotropic_steps_;
  if (isotropic_dt_refresh(hertz(cfg_.material), isotropic_steps_)) update_dt();
  if (isotropic_steps_ % kConvergenceCheck != 0) return;
  double worst = 0;
  for (int k = 0; k < 6; ++k)
    worst = std::max(worst, std::abs(w.walls().stress(k) - cfg_.test.sigma3) / cfg_.test.sigma3);
  iso_error_ = worst;
  if (worst < cfg_.test.stress_tolerance &&
      w.observables().unbalanced_ratio < cfg_.test.unbalanced_tolerance) {
    begin_shear();
    return;
  }
  if (isotropic_steps_ >= cfg_.test.max_isotropic_steps) {
    std::ostringstream m;
    // Say which of the two criteria was not met: the walls' stress or the equilibrium.
    const double unbalanced = w.observables().unbalanced_ratio;
    m << "isotropic compression did not reach sigma3 = " << cfg_.test.sigma3 / 1e3 << " kPa in "
      << isotropic_steps_ << " steps (worst wall off by " << 100 * worst << " %, tolerance "
      << 100 * cfg_.test.stress_tolerance << " %; unbalanced force ratio " << unbalanced
      << ", tolerance " << cfg_.test.unbalanced_tolerance << "); raise "
      << (worst >= cfg_.test.stress_tolerance
              ? "test.max_isotropic_steps"
              : "test.unbalanced_tolerance or test.max_isotropic_steps")
      << " or check the sample";
    message_ = m.str();
    set_stage(Stage::Failed);
  }
}

void TriaxialTest::begin_shear() {
  World& w = *world_;
  for (int k = 0; k < 6; ++k) w.walls()[k].velocity = 0;
  if (cfg_.test.compaction_mu_deg >= 0) w.set_material(material_for(Stage::Shear));
  update_dt();
  h0_ = w.walls().length(1);
  lx0_ = w.walls().length(0);
  lz0_ = w.walls().length(2);
  v0_ = w.walls().volume();
  initial_porosity_ = w.porosity();
  set_stage(Stage::Shear);
  set_strain_rate(strain_rate_);
  curve_.push_back(measure());
  if (events_.on_record) events_.on_record(curve_.back());
  next_record_ = cfg_.test.record_interval;
  next_snapshot_ = cfg_.test.snapshot_interval;
  if (cfg_.test.snapshot_interval > 0 && events_.on_snapshot_due) events_.on_snapshot_due();
}

void TriaxialTest::step_shear() {
  World& w = *world_;
  for (int k : {0, 1, 4, 5})
    servo_wall(k, cfg_.test.sigma3, 2 * strain_rate_ * w.walls().length(k / 2));
  w.step();
  if (hertz(cfg_.material) && w.step_count() % kHertzDtInterval == 0) update_dt();
  const double eps1 = (h0_ - w.walls().length(1)) / h0_;
  bool last = eps1 >= cfg_.test.axial_strain_max;
  bool past_peak = false;
  if (eps1 >= next_record_ || last) {
    curve_.push_back(measure());
    while (next_record_ <= eps1) next_record_ += cfg_.test.record_interval;
    if (events_.on_record) events_.on_record(curve_.back());
    past_peak = !last && cfg_.test.stop_past_peak && strength_window_closed(curve_);
    last = last || past_peak;
  }
  if (cfg_.test.snapshot_interval > 0 && (eps1 >= next_snapshot_ || last)) {
    while (next_snapshot_ <= eps1) next_snapshot_ += cfg_.test.snapshot_interval;
    if (events_.on_snapshot_due) events_.on_snapshot_due();
  }
  if (last) {
    for (int k = 0; k < 6; ++k) w.walls()[k].velocity = 0;
    message_ = "completed";
    if (past_peak) {
      char why[160];
      std::snprintf(why, sizeof why,
                    "the shear ended at eps1 = %.3g %%, past the peak and the steepest "
                    "dilatancy (test.stop_past_peak)",
                    100 * eps1);
      add_note(why);
    }
    set_stage(Stage::Done);
  }
}

CurvePoint TriaxialTest::measure() const {
  CurvePoint c = boundary_point();
  const World& w = *world_;
  c.porosity = w.porosity();
  const SnapshotObservables o = w.observables();
  c.coordination = o.coordination;
  c.unbalanced = o.unbalanced_ratio;
  if (o.contacts > 0) {
    c.sliding_fraction = static_cast<double>(o.sliding) / o.contacts;
    c.rolling_fraction = static_cast<double>(o.rolling_plastic) / o.contacts;
  }
  return c;
}

CurvePoint TriaxialTest::boundary_point() const {
  const World& w = *world_;
  const WallSet& ws = w.walls();
  CurvePoint c;
  c.step = w.step_count();
  c.time = w.time();
  if (h0_ > 0) {
    c.eps1 = (h0_ - ws.length(1)) / h0_;
    const double ex = (lx0_ - ws.length(0)) / lx0_, ez = (lz0_ - ws.length(2)) / lz0_;
    c.eps3 = 0.5 * (ex + ez);
    c.epsv = 1 - ws.volume() / v0_;
  }
  c.sigma1 = 0.5 * (ws.stress(2) + ws.stress(3));
  c.sigma3 = 0.25 * (ws.stress(0) + ws.stress(1) + ws.stress(4) + ws.stress(5));
  c.q = c.sigma1 - c.sigma3;
  c.p = (c.sigma1 + 2 * c.sigma3) / 3;
  return c;
}

Progress TriaxialTest::progress() const {
  Progress p;
  p.stage = stage_;
  p.step = world_->step_count();
  p.message = message_;
  switch (stage_) {
    case Stage::Generation:
      p.stage_fraction = growth_target_scale_ > 1
                             ? std::log(current_scale_) / std::log(growth_target_scale_)
                             : 1.0;
      break;
    case Stage::Isotropic:
      p.stage_fraction = std::clamp(1.0 - iso_error_, 0.0, 1.0);
      break;
    case Stage::Shear:
      p.axial_strain = h0_ > 0 ? (h0_ - world_->walls().length(1)) / h0_ : 0;
      p.stage_fraction = std::clamp(p.axial_strain / cfg_.test.axial_strain_max, 0.0, 1.0);
      break;
    default:
      p.stage_fraction = 1;
      p.axial_strain = curve_.empty() ? 0 : curve_.back().eps1;
  }
  return p;
}

Snapshot TriaxialTest::snapshot() const {
  Snapshot s = world_->snapshot();  // carries the observables already
  const CurvePoint c = boundary_point();
  s.test.stage = stage_name(stage_);
  s.test.axial_strain = c.eps1;
  s.test.volumetric_strain = c.epsv;
  s.test.sigma1 = c.sigma1;
  s.test.sigma3 = c.sigma3;
  s.test.deviator = c.q;
  return s;
}

TestSummary TriaxialTest::summary() const {
  TestSummary s;
  s.sigma3 = cfg_.test.sigma3;
  s.macro = extract_macro(curve_, modulus_window(cfg_.test));
  s.initial_porosity = initial_porosity_;
  s.particles = static_cast<int64_t>(world_->particle_count());
  s.steps = world_->step_count();
  s.wall_seconds = wall_seconds_;
  s.status =
      stage_ == Stage::Done
          ? "completed"
          : (message_.empty() ? std::string("stopped during ") + stage_name(stage_) : message_);
  s.notes = notes_;
  return s;
}

void TriaxialTest::add_note(const std::string& note) {
  notes_ += (notes_.empty() ? "" : " ") + note;
}

void TriaxialTest::set_friction_deg(double mu_deg) {
  cfg_.material.mu_deg = mu_deg;
  if (stage_ != Stage::Generation) world_->set_material(material_for(stage_));
}

void TriaxialTest::set_rolling(double beta, double eta) {
  cfg_.material.beta = beta;
  cfg_.material.eta = eta;
  if (stage_ != Stage::Generation) world_->set_material(material_for(stage_));
}

void TriaxialTest::set_damping(double damping) {
  cfg_.material.damping = damping;
  Material m = world_->material();
  m.damping = damping;
  world_->set_material(m);
}

void TriaxialTest::set_strain_rate(double rate) {
  strain_rate_ = rate;
  if (stage_ == Stage::Shear) {
    const double v = rate * h0_ / 2;
    world_->walls()[2].velocity = v;   // bottom moves up
    world_->walls()[3].velocity = -v;  // top moves down
  }
}

void TriaxialTest::request_stop(const std::string& why) {
  if (stage_ == Stage::Done || stage_ == Stage::Failed) return;
  message_ = why;
  set_stage(Stage::Failed);
}

}  // namespace triax
