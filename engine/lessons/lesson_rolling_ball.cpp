// Lesson "rolling-ball": a sphere launched along the floor, rolling without slip, with
// rolling resistance at the wall (WallMaterial::rolling). In the plastic regime of the law
// the rolling moment stays at eta R |Fn| and the ball decelerates uniformly until it turns;
// then the rolling spring, loaded to theta_c = Mpl / kr, gives the motion back: the ball
// rocks about its rest point, undamped (the law has no rolling dashpot, and the lesson runs
// without Cundall damping so that the deceleration is the law's alone). With beta = 0 the
// law has no moment and the ball rolls on.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/lessons/lesson.hpp"
#include "engine/lessons/lesson_ball.hpp"
#include "engine/lessons/lesson_closed_forms.hpp"
#include "engine/lessons/lesson_scene_parts.hpp"

namespace triax {

namespace {

LessonParameters rolling_ball_defaults() {
  return LessonParameters({
      {"radius_m", 0.1, 1e-3, 10, "ball radius R (m)"},
      {"density", 2650, 1, 1e5, "ball density (kg/m^3)"},
      {"kn_pa", 9.6e8, 1e5, 1e12, "normal stiffness modulus kn (Pa)"},
      {"alpha", 0.04, 1e-3, 10, "ks / kn"},
      {"beta", 0.12, 0, 10, "rolling stiffness coefficient (0: no rolling resistance)"},
      {"eta", 0.1, 0, 10, "plastic moment coefficient: Mpl = eta R |Fn|"},
      {"wall_mu_deg", 30, 0, 89, "friction angle at the floor (no slip needs tan >= 5/7 eta)"},
      {"v0_m_per_s", 1.0, 1e-3, 100, "launch speed (rolling without slip)"},
      {"g", 9.81, 0.01, 100, "gravity (m/s^2)"},
      {"dt_safety", 0.1, 1e-3, 0.9, "time step / critical time step"},
      {"duration_factor", 1.25, 1.01, 10, "run time / time to stop (closed form)"},
  });
}

class RollingBallLesson : public Lesson {
 public:
  explicit RollingBallLesson(LessonParameters p) : Lesson(std::move(p)) {
    Material m;
    m.kn = params_.get("kn_pa");
    m.alpha = params_.get("alpha");
    m.beta = params_.get("beta");
    m.eta = params_.get("eta");
    m.density = params_.get("density");
    m.damping = 0;  // the law alone decelerates the ball
    WallMaterial wm;
    wm.mu_deg = params_.get("wall_mu_deg");
    wm.rolling = true;
    g_ = params_.get("g");
    v0_ = params_.get("v0_m_per_s");
    const double reach =
        m.eta > 0 && m.beta > 0 ? closed_form::textbook_stop_distance(v0_, m.eta, g_) : 2.0 * v0_;
    ball_ = make_floor_ball(m, wm, params_.get("radius_m"), Vec3(0, -g_, 0), 0, 0,
                            std::min(reach, 100.0), params_.get("dt_safety"));
    const double R = ball_.radius, d = ball_.d0, eta = m.eta;
    // Rolling without slip along +x on the floor below: omega = -v / d about z.
    ball_.world->set_velocity(ball_.id, Vec3(v0_, 0, 0), Vec3(0, 0, -v0_ / d));
    resists_ = m.beta > 0 && eta > 0;
    const double fn = ball_.mass * g_;
    theta_c_ = resists_ ? eta * R * fn / ball_.wall.kr : 0.0;
    a_exact_ = resists_ ? closed_form::rolling_deceleration(eta, g_, R, d) : 0.0;
    a_text_ = closed_form::textbook_deceleration(eta, g_);
    s_exact_ = resists_ ? closed_form::rolling_stop_distance(v0_, eta, g_, R, d, theta_c_) : 0.0;
    s_text_ = eta > 0 ? closed_form::textbook_stop_distance(v0_, eta, g_) : 0.0;
    // Without resistance: as long as the resisting ball would take (or 2 s).
    const double t_stop = eta > 0 ? v0_ / closed_form::rolling_deceleration(eta, g_, R, d) : 2.0;
    t_end_ = params_.get("duration_factor") * t_stop;
    record_every_ = std::max<int64_t>(1, int64_t(t_end_ / ball_.world->dt() / 4000));
    record();
  }

  std::string name() const override { return "rolling-ball"; }
  bool finished() const override { return ball_.world->time() >= t_end_; }
  double fraction_done() const override { return std::min(1.0, ball_.world->time() / t_end_); }
  double simulated_time() const override { return ball_.world->time(); }
  int64_t steps() const override { return ball_.world->step_count(); }

  bool advance(int64_t max_steps) override {
    for (int64_t k = 0; k < max_steps && !finished(); ++k) {
      ball_.world->step();
      const double x = ball_.world->position(ball_.id).x();
      x_max_ = std::max(x_max_, x);
      if (ball_.world->velocity(ball_.id).x() <= 0 && !turned_) {
        turned_ = true;
        t_turn_ = ball_.world->time();
      }
      if (turned_) {
        x_min_after_ = std::min(x_min_after_, x);
        x_max_after_ = std::max(x_max_after_, x);
      }
      if (ball_.world->step_count() % record_every_ == 0) record();
    }
    return !finished();
  }

  Snapshot snapshot() const override { return ball_.world->snapshot(); }

  LessonTable table() const override {
    LessonTable t;
    t.columns = {"t_s",
                 "x_m",
                 "v_m_per_s",
                 "omega_rad_per_s",
                 "slip_m_per_s",
                 "moment_nm",
                 "moment_over_mpl",
                 "rolling_plastic",
                 "v_closed_form_m_per_s"};
    for (const Row& r : rows_)
      t.rows.push_back({r.t, r.x, r.v, r.omega, r.v - r.omega * ball_.d0, r.m, r.ratio,
                        r.plastic ? 1.0 : 0.0, v_closed(r.t)});
    return t;
  }

  LessonPlot plot() const override {
    LessonPlot p;
    p.title = "speed of the ball";
    p.x_label = "t (s)";
    p.y_label = "v (m/s)";
    LessonLine run{"engine", {}, {}, false},
        law{"v0 - a t, a = eta g R d/(0.4R^2+d^2)", {}, {}, true};
    for (const Row& r : rows_) {
      run.x.push_back(r.t);
      run.y.push_back(r.v);
    }
    const int n = 200;
    for (int k = 0; k <= n; ++k) {
      const double t = t_end_ * k / n;
      law.x.push_back(t);
      law.y.push_back(v_closed(t));
    }
    p.lines = {std::move(run), std::move(law)};
    return p;
  }

  std::vector<LessonCheck> checks() const override {
    std::vector<LessonCheck> out;
    if (!resists_) {
      const double v = ball_.world->velocity(ball_.id).x();
      out.push_back({"rolls on without rolling resistance: v(t_end) / v0", v / v0_, 1.0, 1e-3,
                     LessonCheck::Relation::Relative, "", "beta = 0 or eta = 0: no moment"});
      return out;
    }
    // Uniform deceleration: the speed between 90 % and 10 % of v0, before the turn.
    std::vector<double> ts, vs;
    for (const Row& r : rows_)
      if ((!turned_ || r.t < t_turn_) && r.v < 0.9 * v0_ && r.v > 0.1 * v0_) {
        ts.push_back(r.t);
        vs.push_back(r.v);
      }
    const double a = -fit_line(ts, vs).slope;
    out.push_back({"deceleration vs (5/7) eta g", a, a_text_, 0.02, LessonCheck::Relation::Relative,
                   "m/s^2", "textbook, d = R"});
    out.push_back({"deceleration vs eta g R d / (0.4 R^2 + d^2)", a, a_exact_, 0.02,
                   LessonCheck::Relation::Relative, "m/s^2",
                   "this law: arm d = R - Un, cap eta R Fn"});
    const double s = x_max_;
    out.push_back({"stopping distance vs 7 v0^2 / (10 eta g)", s, s_text_, 0.02,
                   LessonCheck::Relation::Relative, "m", "textbook"});
    out.push_back({"stopping distance vs v0^2/(2a) + d theta_c/2", s, s_exact_, 0.02,
                   LessonCheck::Relation::Relative, "m", "this law, elastic part included"});
    // After the turn the rolling spring rocks the ball: half its swing is d theta_c when the
    // ball does not slip (the tangential spring adds its own small compliance).
    const double swing = turned_ ? 0.5 * (x_max_after_ - x_min_after_) : NAN;
    out.push_back({"rocking amplitude after the turn vs d theta_c", swing, ball_.d0 * theta_c_,
                   0.25, LessonCheck::Relation::Relative, "m",
                   "elastic part: theta_c = eta R Fn / kr"});
    return out;
  }

  std::vector<std::string> status_lines() const override {
    std::ostringstream a, b;
    const FloorBall::Contact c = ball_.floor_contact();
    a << "x = " << ball_.world->position(ball_.id).x()
      << " m, v = " << ball_.world->velocity(ball_.id).x() << " m/s, |M|/Mpl = " << c.ratio
      << (c.plastic ? " (plastic)" : " (elastic)");
    if (resists_)
      b << "closed form: a = " << a_exact_ << " m/s^2 ((5/7) eta g = " << a_text_
        << "), stops after " << s_exact_ << " m (7 v0^2/(10 eta g) = " << s_text_ << ")";
    else
      b << "no rolling resistance (beta = 0 or eta = 0): it rolls on at v0";
    return {a.str(), b.str()};
  }

  // The floor, gravity, the ball with its label, its speed and the rolling moment the floor
  // puts on it, the path it has rolled (its centre, from the recorded rows).
  LessonScene scene() const override {
    LessonScene sc;
    const World& w = *ball_.world;
    const double R = ball_.radius;
    const Vec3 c = w.position(ball_.id);
    sc.scale = R;
    sc.azimuth_deg = 0;
    sc.elevation_deg = 22;
    const double reach = std::max(x_max_, resists_ ? s_exact_ : 2.0 * v0_ * t_end_ / 2);
    sc.surfaces.push_back(floor_surface(-3 * R, std::min(reach, 100.0) + 3 * R, -2.5 * R, 2.5 * R,
                                        0.0, "floor: friction and rolling resistance"));
    sc.arrows.push_back(gravity_arrow(c + Vec3(-2.6 * R, 2.0 * R, 0), Vec3(0, -g_, 0), 1.5 * R));
    const Vec3 v = w.velocity(ball_.id);
    LessonArrow va;
    va.origin = c;
    va.vector = v / v0_ * 2.0 * R;  // 2 R at the launch speed
    va.value = v.x();
    va.unit = "m/s";
    va.label = scene_value("v", v.x(), "m/s");
    va.color = kSceneVelocity;
    va.role = SceneRole::Velocity;
    if (v.norm() > 0.03 * v0_) sc.arrows.push_back(va);  // not a dot at rest
    const FloorBall::Contact fc = ball_.floor_contact();
    if (fc.touching && resists_) {
      const double m_pl = params_.get("eta") * ball_.wall.r_mean * fc.fn;
      LessonArrow m = moment_arrow(c, fc.moment_on_ball, m_pl, 1.35 * R, "M");
      m.label += fc.plastic ? ", plastic: eta R Fn" : ", elastic";
      sc.arrows.push_back(m);
    }
    std::string name = resists_ ? scene_value("rolling resistance: eta", params_.get("eta"), "")
                                : std::string("no rolling resistance");
    sc.labels.push_back({c + Vec3(0, 1.15 * R, 0), name, kSceneBody[0], SceneRole::Body});
    sc.markers.push_back(body_spot(c, w.snapshot().orientations[ball_.id], R));
    LessonPath path;
    for (const Row& r : rows_) path.points.push_back(Vec3(r.x, ball_.d0, 0));
    path.points.push_back(c);
    path.points = thin_path(path.points, 400);
    path.color = kSceneBody[0];
    path.label = scene_value("rolled", x_max_, "m");
    sc.paths.push_back(std::move(path));
    frame_points(sc, {Vec3(std::min(0.0, c.x()), 0, 0), c, Vec3(x_max_, c.y(), c.z())}, 2.2 * R);
    return sc;
  }

 private:
  struct Row {
    double t, x, v, omega, m, ratio;
    bool plastic;
  };
  double v_closed(double t) const {
    if (!resists_) return v0_;
    return std::max(0.0, v0_ - a_exact_ * t);
  }
  void record() {
    const World& w = *ball_.world;
    const FloorBall::Contact c = ball_.floor_contact();
    rows_.push_back({w.time(), w.position(ball_.id).x(), w.velocity(ball_.id).x(),
                     -w.angular_velocity(ball_.id).z(), c.moment, c.ratio, c.plastic});
  }

  FloorBall ball_;
  double g_ = 0, v0_ = 0, theta_c_ = 0, a_exact_ = 0, a_text_ = 0, s_exact_ = 0, s_text_ = 0;
  double t_end_ = 0, t_turn_ = 0;
  bool resists_ = false, turned_ = false;
  double x_max_ = 0, x_min_after_ = INFINITY, x_max_after_ = -INFINITY;
  int64_t record_every_ = 1;
  std::vector<Row> rows_;
};

}  // namespace

LessonInfo rolling_ball_lesson_info() {
  LessonInfo i;
  i.name = "rolling-ball";
  i.title = "Rolling ball: rolling resistance stops a ball rolling on a floor";
  i.summary =
      "A sphere launched at v0, rolling without slip: it decelerates at (5/7) eta g and stops "
      "after 7 v0^2/(10 eta g), then rocks on the rolling spring; with beta = 0 it rolls on "
      "(checks within 2 %).";
  i.color_mode = "rotation";
  i.defaults = rolling_ball_defaults();
  i.make = [](const LessonParameters& p) { return std::make_unique<RollingBallLesson>(p); };
  return i;
}

}  // namespace triax
