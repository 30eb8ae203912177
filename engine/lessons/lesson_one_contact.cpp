// Lesson "one-contact" (the paper's Fig. 4c): two spheres of radius r pressed together by
// |Fn|, both kinematic (World::set_kinematic), spun in opposite senses about an axis in
// the contact plane so that the contact rolls without slip: the relative rolling rotation
// theta_r goes 0 -> +A -> -A -> +A ... and the moment M the law returns traces the
// elastic-perfectly-plastic loop: slope kr = beta Ks r^2, cap eta r |Fn|, elastic unloading.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/contact_law.hpp"
#include "engine/lessons/lesson.hpp"
#include "engine/lessons/lesson_closed_forms.hpp"
#include "engine/lessons/lesson_scene_parts.hpp"
#include "engine/world.hpp"

namespace triax {

namespace {

LessonParameters one_contact_defaults() {
  return LessonParameters({
      {"radius_m", 0.05, 1e-3, 10, "radius of both spheres (m)"},
      {"kn_pa", 9.6e8, 1e5, 1e12, "normal stiffness modulus kn (Pa)"},
      {"alpha", 0.04, 1e-3, 10, "ks / kn"},
      {"beta", 0.12, 1e-3, 10, "rolling stiffness coefficient: kr = beta Ks r^2"},
      {"eta", 1.0, 1e-3, 10, "plastic moment coefficient: Mpl = eta r |Fn|"},
      {"fn_n", 1000, 1e-3, 1e7, "normal force pressing the spheres together (N)"},
      {"amplitude", 3, 1.01, 100, "rolling rotation amplitude A in units of theta_c = Mpl/kr"},
      {"cycles", 2, 1, 20, "full loops +A -> -A -> +A", false, true},
      {"steps_per_cap", 200, 10, 100000, "steps per theta_c (resolution of the loop)", false, true},
  });
}

class OneContactLesson : public Lesson {
 public:
  explicit OneContactLesson(LessonParameters p) : Lesson(std::move(p)), world_(material()) {
    const double r = params_.get("radius_m");
    const LawParameters law = LawParameters::from(world_.material());
    stiff_ = pair_stiffness(law, world_.material().kn, world_.material().kn,
                            world_.material().alpha * world_.material().kn,
                            world_.material().alpha * world_.material().kn, r, r);
    fn_ = params_.get("fn_n");
    m_pl_ = params_.get("eta") * stiff_.r_mean * fn_;
    theta_c_ = m_pl_ / stiff_.kr;
    amplitude_ = params_.get("amplitude") * theta_c_;
    dtheta_ = theta_c_ / params_.get("steps_per_cap");
    const double overlap = fn_ / stiff_.kn;
    a_ = world_.add_particle(Vec3::Zero(), r);
    b_ = world_.add_particle(Vec3(2 * r - overlap, 0, 0), r);
    world_.set_kinematic(a_, Vec3::Zero(), Vec3::Zero());
    world_.set_kinematic(b_, Vec3::Zero(), Vec3::Zero());
    world_.set_threads(1);
    world_.set_dt(1e-5);  // kinematic: any step; the spin sets theta_r per step
    legs_.push_back(amplitude_);
    for (int c = 0; c < static_cast<int>(params_.get("cycles")); ++c) {
      legs_.push_back(-amplitude_);
      legs_.push_back(amplitude_);
    }
    total_steps_ = 0;
    double at = 0;
    for (double target : legs_) {
      total_steps_ += static_cast<int64_t>(std::ceil(std::abs(target - at) / dtheta_));
      at = target;
    }
  }

  std::string name() const override { return "one-contact"; }
  bool finished() const override { return leg_ >= legs_.size(); }
  double fraction_done() const override {
    return total_steps_ ? std::min(1.0, double(world_.step_count()) / total_steps_) : 1.0;
  }
  double simulated_time() const override { return world_.time(); }
  int64_t steps() const override { return world_.step_count(); }

  bool advance(int64_t max_steps) override {
    for (int64_t k = 0; k < max_steps && !finished(); ++k) {
      const double target = legs_[leg_];
      const double sign = target > theta_ ? 1.0 : -1.0;
      // The last step of a leg lands on the target.
      const double dth = std::min(dtheta_, std::abs(target - theta_));
      const double omega = sign * dth / world_.dt();
      const Vec3 axis = Vec3::UnitZ();
      world_.set_velocity(a_, Vec3::Zero(), -0.5 * omega * axis);
      world_.set_velocity(b_, Vec3::Zero(), 0.5 * omega * axis);
      world_.step();
      // What the contact integrates: (wB - wA) dt, in the same operations.
      theta_ += (0.5 * omega - (-0.5 * omega)) * world_.dt();
      record(sign);
      if (std::abs(theta_ - target) <= 1e-12 * amplitude_) ++leg_;
    }
    return !finished();
  }

  Snapshot snapshot() const override { return world_.snapshot(); }

  LessonTable table() const override {
    LessonTable t;
    t.columns = {"step",           "leg", "theta_r_rad", "moment_nm", "moment_over_mpl", "fn_n",
                 "rolling_plastic"};
    for (const Row& r : rows_)
      t.rows.push_back(
          {double(r.step), double(r.leg), r.theta, r.m, r.m / m_pl_, r.fn, r.plastic ? 1.0 : 0.0});
    return t;
  }

  LessonPlot plot() const override {
    LessonPlot p;
    p.title = "rolling moment against rolling rotation";
    p.x_label = "theta_r (mrad)";
    p.y_label = "M (N m)";
    LessonLine run{"engine", {}, {}, false};
    for (const Row& r : rows_) {
      run.x.push_back(1e3 * r.theta);
      run.y.push_back(r.m);
    }
    // The closed-form loop: elastic slope kr from the origin, cap +-Mpl, unloading with kr.
    LessonLine law{"kr = beta Ks r^2, cap eta r Fn", {}, {}, true};
    auto corner = [&](double th, double m) {
      law.x.push_back(1e3 * th);
      law.y.push_back(m);
    };
    const double A = amplitude_, c = theta_c_;
    corner(0, 0);
    corner(c, m_pl_);
    corner(A, m_pl_);
    for (size_t k = 1; k < legs_.size(); k += 2) {
      corner(A - 2 * c, -m_pl_);
      corner(-A, -m_pl_);
      corner(-A + 2 * c, m_pl_);
      corner(A, m_pl_);
    }
    p.lines = {std::move(run), std::move(law)};
    return p;
  }

  std::vector<LessonCheck> checks() const override {
    std::vector<LessonCheck> out;
    // Loading from the origin while elastic: least squares through the origin.
    double smt = 0, stt = 0;
    size_t k = 0;
    for (; k < rows_.size() && rows_[k].leg == 0 && !rows_[k].plastic; ++k) {
      smt += rows_[k].m * rows_[k].theta;
      stt += rows_[k].theta * rows_[k].theta;
    }
    out.push_back({"elastic slope kr (loading)", stt > 0 ? smt / stt : NAN, stiff_.kr, 1e-9,
                   LessonCheck::Relation::Relative, "N m/rad", "kr = beta Ks r^2 (eq. 9)"});
    // The cap: every plastic step is at eta r |Fn|, none above it.
    double largest = 0, smallest_plastic = INFINITY, fn_worst = fn_;
    for (const Row& r : rows_) {
      largest = std::max(largest, std::abs(r.m));
      if (r.plastic) smallest_plastic = std::min(smallest_plastic, std::abs(r.m));
      if (std::abs(r.fn - fn_) > std::abs(fn_worst - fn_)) fn_worst = r.fn;
    }
    out.push_back({"plastic moment cap (largest |M|)", largest, m_pl_, 1e-9,
                   LessonCheck::Relation::Relative, "N m", "Mpl = eta r |Fn| (eq. 10)"});
    out.push_back({"plastic moment cap (smallest |M| at the cap)", smallest_plastic, m_pl_, 1e-9,
                   LessonCheck::Relation::Relative, "N m",
                   "M stays at Mpl while plastic (eq. 14)"});
    // Unloading after the first reversal, elastic: slope of dM / dtheta from the turn.
    size_t turn = 0;
    while (turn < rows_.size() && rows_[turn].leg == 0) ++turn;
    double sdm = 0, sdt = 0;
    if (turn > 0)
      for (size_t j = turn; j < rows_.size() && rows_[j].leg == 1 && !rows_[j].plastic; ++j) {
        const double dt = rows_[j].theta - rows_[turn - 1].theta;
        sdm += (rows_[j].m - rows_[turn - 1].m) * dt;
        sdt += dt * dt;
      }
    out.push_back({"elastic slope kr (unloading)", sdt > 0 ? sdm / sdt : NAN, stiff_.kr, 1e-9,
                   LessonCheck::Relation::Relative, "N m/rad", "unloading is elastic (eq. 11)"});
    // The last closed loop (+A -> -A -> +A): its area is the plastic work of one cycle.
    double area = 0;
    const size_t last_loop = legs_.size() >= 3 ? legs_.size() - 2 : legs_.size();
    for (size_t j = 1; j < rows_.size(); ++j)
      if (rows_[j].leg >= last_loop) {
        const Row &a = rows_[j - 1], &b = rows_[j];
        area += 0.5 * (a.m + b.m) * (b.theta - a.theta);
      }
    out.push_back({"loop area (plastic work per cycle)", std::abs(area),
                   closed_form::loop_area(m_pl_, amplitude_, theta_c_), 1e-2,
                   LessonCheck::Relation::Relative, "J", "4 Mpl (A - theta_c)"});
    out.push_back({"normal force |Fn| (farthest from the set value)", fn_worst, fn_, 1e-9,
                   LessonCheck::Relation::Relative, "N", "Kn Un with Un = Fn / Kn"});
    return out;
  }

  std::vector<std::string> status_lines() const override {
    std::ostringstream a, b;
    const Row* r = rows_.empty() ? nullptr : &rows_.back();
    a << "theta_r = " << (r ? 1e3 * r->theta : 0.0) << " mrad, M = " << (r ? r->m : 0.0) << " N m ("
      << (r ? 100 * r->m / m_pl_ : 0.0) << " % of Mpl)"
      << (r && r->plastic ? ", rolling-plastic" : ", elastic");
    b << "kr = " << stiff_.kr << " N m/rad, Mpl = eta r Fn = " << m_pl_
      << " N m, theta_c = " << 1e3 * theta_c_ << " mrad";
    return {a.str(), b.str()};
  }

  // The two spheres, the normal force on each at the contact and the rolling moment on A
  // there, with the engine's values; a spot on each sphere shows the imposed rolling.
  LessonScene scene() const override {
    LessonScene sc;
    const Snapshot s = world_.snapshot();
    const double r = params_.get("radius_m");
    sc.scale = r;
    sc.azimuth_deg = 0;
    sc.elevation_deg = 15;
    for (uint32_t id : {a_, b_})
      sc.markers.push_back(body_spot(s.positions[id], s.orientations[id], r));
    const Vec3 mid = 0.5 * (s.positions[a_] + s.positions[b_]);
    const bool spun = !rows_.empty();
    const bool turning_up = legs_.empty() || leg_ >= legs_.size() || legs_[leg_] > theta_;
    // Sphere A turns with -omega/2, B with +omega/2 about +z (seen from +z: the camera's side).
    const char* a_turn = turning_up ? "clockwise" : "anticlockwise";
    const char* b_turn = turning_up ? "anticlockwise" : "clockwise";
    sc.labels.push_back({s.positions[a_] + Vec3(0, 1.05 * r, 0),
                         std::string("A: turned ") + (spun ? a_turn : "(at rest)"), kSceneBody[0],
                         SceneRole::Body});
    sc.labels.push_back({s.positions[b_] + Vec3(0, 1.05 * r, 0),
                         std::string("B: turned ") + (spun ? b_turn : "(at rest)"), kSceneBody[1],
                         SceneRole::Body});
    if (!s.contacts.empty()) {
      const SnapshotContact& c = s.contacts.front();
      const Vec3 n_ab = c.a == a_ ? c.normal : Vec3(-c.normal);  // from A towards B
      // Arrows 1.2 r long at the set force: the length reads as a fraction of it.
      const double per_newton = 1.2 * r / fn_;
      LessonArrow on_b, on_a;
      on_b.origin = mid;
      on_b.vector = n_ab * c.fn * per_newton;
      on_b.value = c.fn;
      on_b.unit = "N";
      on_b.label = scene_value("Fn", c.fn, "N", 4);
      on_b.color = kSceneForce;
      on_b.role = SceneRole::Force;
      on_a = on_b;
      on_a.vector = -on_b.vector;
      on_a.label.clear();  // the same force, once written
      sc.arrows.push_back(on_b);
      sc.arrows.push_back(on_a);
      const Vec3 m_on_a = c.a == a_ ? c.moment : Vec3(-c.moment);
      LessonArrow m = moment_arrow(mid, m_on_a, m_pl_, 0.55 * r, "M");
      const bool plastic = !rows_.empty() && rows_.back().plastic;
      m.label += plastic ? ", rolling-plastic" : ", elastic";
      sc.arrows.push_back(m);
    }
    frame_points(sc, {s.positions[a_], s.positions[b_]}, 1.3 * r);
    return sc;
  }

 private:
  struct Row {
    int64_t step;
    size_t leg;
    double theta, m, fn;
    bool plastic;
  };

  Material material() const {
    Material m;
    m.kn = params_.get("kn_pa");
    m.alpha = params_.get("alpha");
    m.beta = params_.get("beta");
    m.eta = params_.get("eta");
    m.damping = 0;
    return m;
  }

  void record(double /*sign*/) {
    const Snapshot s = world_.snapshot();
    Row r{world_.step_count(), leg_, theta_, 0, 0, false};
    if (!s.contacts.empty()) {
      const SnapshotContact& c = s.contacts.front();
      // The moment on A about the spin axis (the snapshot gives it on its sphere `a`).
      const Vec3 m_on_a = c.a == a_ ? c.moment : Vec3(-c.moment);
      r.m = m_on_a.z();
      r.fn = c.fn;
      const ContactStore& cs = world_.contacts();
      for (size_t k = 0; k < cs.size(); ++k)
        if (cs.flags[k] & kTouching) r.plastic = cs.flags[k] & kRollingPlastic;
    }
    rows_.push_back(r);
  }

  World world_;
  PairStiffness stiff_;
  uint32_t a_ = 0, b_ = 0;
  double fn_ = 0, m_pl_ = 0, theta_c_ = 0, amplitude_ = 0, dtheta_ = 0;
  double theta_ = 0;
  std::vector<double> legs_;
  size_t leg_ = 0;
  int64_t total_steps_ = 0;
  std::vector<Row> rows_;
};

}  // namespace

LessonInfo one_contact_lesson_info() {
  LessonInfo i;
  i.name = "one-contact";
  i.title = "One contact: the moment-rotation loop of the Moment Transfer Law";
  i.summary =
      "Two spheres pressed together, a rolling rotation imposed back and forth: M rises with "
      "slope kr = beta Ks r^2, stops at eta r |Fn|, unloads elastically (checks: slopes and cap "
      "to 1e-9, loop area).";
  i.color_mode = "rolling";
  i.defaults = one_contact_defaults();
  i.make = [](const LessonParameters& p) { return std::make_unique<OneContactLesson>(p); };
  return i;
}

}  // namespace triax
