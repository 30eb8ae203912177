// Lesson "incline" (MercuryDPM's tutorial T9): three balls on a floor under gravity tilted by
// theta (the floor stays the y- wall, y up; g = g (sin theta, -cos theta, 0)). Each ball has its
// own World, since the law's parameters belong to a World: frictionless (it slides with
// g sin theta), frictional without rolling resistance (it rolls with (5/7) g sin theta), and
// frictional with rolling resistance (it stays while tan theta <= eta R / d ~ eta). The tilt
// follows its set value at a finite rate, like a board tilted by hand: suddenly applied, the
// undamped rolling spring would overshoot to twice its static moment. A second phase tilts
// the third ball slowly until it starts rolling: the measured threshold.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "engine/lessons/lesson.hpp"
#include "engine/lessons/lesson_ball.hpp"
#include "engine/lessons/lesson_closed_forms.hpp"
#include "engine/lessons/lesson_scene_parts.hpp"

namespace triax {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

LessonParameters incline_defaults() {
  return LessonParameters({
      {"tilt_deg", 20, 0, 60, "tilt of gravity from the floor normal (deg)", true},
      {"radius_m", 0.1, 1e-3, 10, "ball radius R (m)"},
      {"density", 2650, 1, 1e5, "ball density (kg/m^3)"},
      {"kn_pa", 9.6e8, 1e5, 1e12, "normal stiffness modulus kn (Pa)"},
      {"alpha", 0.04, 1e-3, 10, "ks / kn"},
      {"beta", 0.12, 1e-3, 10, "rolling stiffness coefficient of the third ball"},
      {"eta", 0.4, 1e-3, 10, "plastic moment coefficient of the third ball"},
      {"wall_mu_deg", 30, 0, 89, "floor friction angle of the second and third balls (deg)"},
      {"g", 9.81, 0.01, 100, "gravity (m/s^2)"},
      {"tilt_rate_deg_per_s", 40, 0.1, 1000, "how fast the tilt follows its set value"},
      {"duration_s", 0.8, 0.1, 100, "time held at the tilt, after the tilt is reached"},
      {"sweep_rate_deg_per_s", 2, 0.05, 100, "slow tilt of the threshold phase"},
      {"auto_sweep", 1, 0, 1,
       "threshold phase: 1 tilts on by itself; 0 follows tilt_deg (the teacher's slider)", false,
       true},
      {"dt_safety", 0.2, 1e-3, 0.9, "time step / critical time step"},
  });
}

Vec3 tilted_gravity(double g, double tilt) {
  return Vec3(g * std::sin(tilt), -g * std::cos(tilt), 0);
}

class InclineLesson : public Lesson {
 public:
  explicit InclineLesson(LessonParameters p) : Lesson(std::move(p)) {
    g_ = params_.get("g");
    for (int k = 0; k < 3; ++k) balls_[k] = make_ball(k, 0.0);
    sweep_ = make_ball(2, 0.0);
    sweep_.world->walls()[1].position = 12 * sweep_.radius;  // (inactive: the picture's box)
    const double R = balls_[2].radius;
    threshold_ = closed_form::rolling_threshold(params_.get("eta"), R, balls_[2].mass, g_,
                                                balls_[2].wall.kn);
    dt_ = balls_[0].world->dt();
    for (auto& b : balls_) b.world->set_dt(dt_);
    sweep_.world->set_dt(dt_);
    record_every_ = std::max<int64_t>(1, int64_t(0.002 / dt_));
    record();
  }

  std::string name() const override { return "incline"; }
  bool finished() const override { return phase_ == 2; }
  double fraction_done() const override {
    if (phase_ == 0) {
      const double t_total = target() / rate() + params_.get("duration_s");
      return 0.5 * std::min(1.0, time_ / t_total);
    }
    if (phase_ == 1)
      return auto_sweep() ? 0.5 + 0.5 * std::min(1.0, sweep_tilt_ / (threshold_ + kDeg)) : 0.75;
    return 1.0;
  }
  double simulated_time() const override { return time_ + sweep_time_; }
  int64_t steps() const override { return steps_; }

  void set_live(const std::string& key, double value) override {
    Lesson::set_live(key, value);
    held_since_ = -1;  // hold the new tilt for the whole duration once reached
  }

  bool advance(int64_t max_steps) override {
    for (int64_t k = 0; k < max_steps && phase_ < 2; ++k) {
      ++steps_;
      if (phase_ == 0) {
        // The tilt moves towards its set value at the tilt rate.
        const double step = rate() * dt_;
        tilt_ =
            tilt_ < target() ? std::min(target(), tilt_ + step) : std::max(target(), tilt_ - step);
        for (auto& b : balls_) {
          b.world->set_gravity(tilted_gravity(g_, tilt_));
          b.world->step();
        }
        time_ += dt_;
        if (tilt_ == target() && held_since_ < 0) held_since_ = time_;
        if (steps_ % record_every_ == 0) record();
        if (held_since_ >= 0 && time_ - held_since_ >= params_.get("duration_s")) {
          record();
          phase_ = 1;
          measured_tilt_ = tilt_;
        }
      } else {
        // Slowly near the threshold; the teacher's tilt (auto_sweep = 0) is reached at the
        // tilt rate while more than 3 degrees below it.
        const bool near = sweep_tilt_ > threshold_ - 3 * kDeg;
        const double step = (auto_sweep() || near ? params_.get("sweep_rate_deg_per_s")
                                                  : std::min(10.0, rate() / kDeg)) *
                            kDeg * dt_;
        if (auto_sweep())
          sweep_tilt_ += step;
        else  // the teacher's tilt, followed slowly
          sweep_tilt_ = sweep_tilt_ < target() ? std::min(target(), sweep_tilt_ + step)
                                               : std::max(target(), sweep_tilt_ - step);
        sweep_.world->set_gravity(tilted_gravity(g_, sweep_tilt_));
        sweep_.world->step();
        sweep_time_ += dt_;
        const FloorBall::Contact c = sweep_.floor_contact();
        sweep_ratio_ = c.ratio;
        if (steps_ % record_every_ == 0)
          sweep_rows_.push_back({sweep_tilt_, c.ratio, sweep_.world->position(sweep_.id).x()});
        if (c.plastic && onset_ < 0) onset_ = sweep_tilt_;
        // Past the onset by 1 degree (it rolls away), or 5 degrees past the closed form.
        if (c.plastic && onset_ >= 0 && onset_time_ < 0) onset_time_ = sweep_time_;
        if (auto_sweep() ? (onset_ >= 0 && sweep_tilt_ > onset_ + 1 * kDeg) ||
                               sweep_tilt_ > threshold_ + 5 * kDeg
                         : onset_time_ >= 0 && sweep_time_ > onset_time_ + 1.5)
          phase_ = 2;
      }
    }
    return phase_ < 2;
  }

  Snapshot snapshot() const override {
    if (phase_ >= 1) {
      Snapshot s = sweep_.world->snapshot();
      s.test.stage = "tilt sweep";
      return s;
    }
    // The three worlds side by side (ids 0, 1, 2), the first one's walls for the picture.
    Snapshot s = balls_[0].world->snapshot();
    for (int k = 1; k < 3; ++k) {
      const Snapshot o = balls_[k].world->snapshot();
      s.positions.push_back(o.positions[0]);
      s.radii.push_back(o.radii[0]);
      s.orientations.push_back(o.orientations[0]);
      s.velocities.push_back(o.velocities[0]);
      s.angular_velocities.push_back(o.angular_velocities[0]);
    }
    const double R = balls_[0].radius;
    s.walls[4].position = -4 * R;
    s.walls[5].position = 2 * 3 * R + 4 * R;
    s.test.stage = "tilted";
    return s;
  }

  LessonTable table() const override {
    LessonTable t;
    t.columns = {"t_s",
                 "tilt_deg",
                 "x_slide_m",
                 "v_slide_m_per_s",
                 "x_roll_m",
                 "v_roll_m_per_s",
                 "x_resist_m",
                 "v_resist_m_per_s",
                 "resist_moment_over_mpl"};
    for (const Row& r : rows_)
      t.rows.push_back(
          {r.t, r.tilt / kDeg, r.x[0], r.v[0], r.x[1], r.v[1], r.x[2], r.v[2], r.ratio});
    return t;
  }

  LessonPlot plot() const override {
    LessonPlot p;
    if (phase_ >= 1) {
      p.title = "threshold: rolling mobilisation of the third ball as the tilt rises";
      p.x_label = "tilt (deg)";
      p.y_label = "|M| / Mpl";
      LessonLine run{"engine", {}, {}, false}, law{"d tan(theta) / (eta R)", {}, {}, true};
      for (const SweepRow& r : sweep_rows_) {
        run.x.push_back(r.tilt / kDeg);
        run.y.push_back(r.ratio);
      }
      const double d = sweep_.d0, R = sweep_.radius, eta = params_.get("eta");
      for (int k = 0; k <= 100; ++k) {
        const double th = (threshold_ + 1 * kDeg) * k / 100;
        law.x.push_back(th / kDeg);
        law.y.push_back(std::min(1.0, d * std::tan(th) / (eta * R)));
      }
      p.lines = {std::move(run), std::move(law)};
      return p;
    }
    p.title = "speed down the slope";
    p.x_label = "t (s)";
    p.y_label = "v (m/s)";
    const char* names[3] = {"frictionless", "frictional", "rolling resistance"};
    for (int k = 0; k < 3; ++k) {
      LessonLine run{names[k], {}, {}, false};
      for (const Row& r : rows_) {
        run.x.push_back(r.t);
        run.y.push_back(r.v[k]);
      }
      p.lines.push_back(std::move(run));
    }
    // The closed forms from the moment the tilt is held (the ramp before it is the board
    // being tilted).
    if (held_since_ >= 0) {
      const auto expected = expected_accelerations();
      const char* laws[3] = {"g sin", "(5/7) g sin", "stays / plastic roll"};
      for (int k = 0; k < 3; ++k) {
        LessonLine law{laws[k], {}, {}, true};
        const double v_h = velocity_at(held_since_, k);
        for (int j = 0; j <= 20; ++j) {
          const double t = held_since_ + (time_ - held_since_) * j / 20;
          law.x.push_back(t);
          law.y.push_back(v_h + expected[k] * (t - held_since_));
        }
        p.lines.push_back(std::move(law));
      }
    }
    return p;
  }

  std::vector<LessonCheck> checks() const override {
    std::vector<LessonCheck> out;
    const auto expected = expected_accelerations();
    const double R = balls_[0].radius;
    std::array<double, 3> a{};
    for (int k = 0; k < 3; ++k) {
      std::vector<double> ts, vs;
      for (const Row& r : rows_)
        if (held_since_ >= 0 && r.t > held_since_ + 0.02) {
          ts.push_back(r.t);
          vs.push_back(r.v[k]);
        }
      a[k] = fit_line(ts, vs).slope;
    }
    const double tilt = measured_tilt_;
    out.push_back({"frictionless: acceleration vs g sin(theta)", a[0],
                   closed_form::slide_acceleration(g_, tilt), 0.01, LessonCheck::Relation::Relative,
                   "m/s^2", "slides, no rotation"});
    out.push_back({"frictional: acceleration vs (5/7) g sin(theta)", a[1],
                   5.0 / 7.0 * g_ * std::sin(tilt), 0.01, LessonCheck::Relation::Relative, "m/s^2",
                   "rolls without slip, d = R"});
    out.push_back({"frictional: acceleration vs g sin d^2/(d^2 + 0.4 R^2)", a[1], expected[1], 0.01,
                   LessonCheck::Relation::Relative, "m/s^2", "this law, arm d = R - Un"});
    if (tilt <= threshold_) {
      double travel = 0;
      for (const Row& r : rows_) travel = std::max(travel, std::abs(r.x[2] - rows_[0].x[2]));
      out.push_back({"rolling resistance: stays (largest displacement)", travel, 0.0, 0.01 * R,
                     LessonCheck::Relation::Absolute, "m",
                     "tan(theta) below eta R / d: elastic rotation only"});
    } else {
      out.push_back({"rolling resistance: acceleration past the threshold", a[2], expected[2], 0.01,
                     LessonCheck::Relation::Relative, "m/s^2",
                     "g (sin - eta (R/d) cos) d^2/(d^2 + 0.4 R^2)"});
    }
    out.push_back({"threshold tilt (slow sweep) vs atan(eta R / d)", onset_ / kDeg,
                   threshold_ / kDeg, 0.5, LessonCheck::Relation::Absolute, "deg",
                   "this law: moment arm d, cap eta R Fn"});
    out.push_back({"threshold tilt (slow sweep) vs atan(eta)", onset_ / kDeg,
                   std::atan(params_.get("eta")) / kDeg, 0.5, LessonCheck::Relation::Absolute,
                   "deg", "textbook: stays when eta >= tan(theta)"});
    return out;
  }

  std::vector<std::string> status_lines() const override {
    std::ostringstream a, b;
    if (phase_ == 0) {
      a << "tilt " << tilt_ / kDeg << " deg (set " << target() / kDeg
        << " deg); third ball |M|/Mpl = " << balls_[2].floor_contact().ratio;
    } else {
      a << "tilt sweep " << sweep_tilt_ / kDeg << " deg, |M|/Mpl = " << sweep_ratio_;
      if (onset_ >= 0) a << "; started rolling at " << onset_ / kDeg << " deg";
    }
    b << "stays while tan(theta) <= eta R / d: threshold " << threshold_ / kDeg
      << " deg (atan eta = " << std::atan(params_.get("eta")) / kDeg << " deg)";
    return {a.str(), b.str()};
  }

  // The board at its tilt (the picture's up is against gravity, so the board shows tilted),
  // gravity, each ball with its label, spot and path, the rolling moment that holds the
  // third one; in the threshold phase the one ball on the board tilting on.
  LessonScene scene() const override {
    LessonScene sc;
    const double R = balls_[0].radius;
    sc.scale = R;
    sc.azimuth_deg = 12;
    sc.elevation_deg = 24;
    const bool sweep = phase_ >= 1;
    const double tilt = sweep ? sweep_tilt_ : tilt_;
    const Vec3 g = tilted_gravity(g_, tilt);
    sc.up = -g.normalized();
    char board[96];
    if (sweep)
      std::snprintf(board, sizeof board, "board, tilt %.1f deg (rolls past %.1f deg)", tilt / kDeg,
                    threshold_ / kDeg);
    else
      std::snprintf(board, sizeof board, "board, tilt %.1f deg", tilt / kDeg);
    auto moment_of = [&](const FloorBall& b, const Vec3& c) {
      const FloorBall::Contact fc = b.floor_contact();
      const double m_pl = params_.get("eta") * b.wall.r_mean * fc.fn;
      LessonArrow m = moment_arrow(c, fc.moment_on_ball, m_pl, 1.35 * R, "M");
      m.label += fc.plastic ? ", plastic: it rolls" : ", elastic: it holds";
      return m;
    };
    std::vector<Vec3> framed;
    if (!sweep) {
      const Snapshot s = snapshot();  // the three balls, ids 0, 1, 2
      const double t_hold =
          params_.get("tilt_deg") / params_.get("tilt_rate_deg_per_s") + params_.get("duration_s");
      const double reach = std::min(0.5 * g_ * std::sin(target()) * t_hold * t_hold, 100.0);
      double x_far = reach;
      for (int k = 0; k < 3; ++k) x_far = std::max(x_far, s.positions[k].x());
      sc.surfaces.push_back(floor_surface(-4 * R, x_far + 4 * R, -2.5 * R, 8.5 * R, 0.0, board));
      sc.arrows.push_back(gravity_arrow(Vec3(-2.5 * R, 0, 3 * R) + 4.5 * R * sc.up, g, 2.5 * R));
      const char* names[3] = {"no friction", "friction", "rolling resistance"};
      for (int k = 0; k < 3; ++k) {
        const Vec3 c = s.positions[k];
        const double v = balls_[k].world->velocity(balls_[k].id).x();
        const char* verb = k == 0 ? "slides" : (k == 1 || v > 1e-3 ? "rolls" : "stays");
        sc.labels.push_back({c + 1.2 * R * sc.up, std::string(names[k]) + ": " + verb,
                             kSceneBody[k], SceneRole::Body});
        sc.markers.push_back(body_spot(c, s.orientations[k], R));
        LessonPath path;
        for (const Row& r : rows_) path.points.push_back(Vec3(r.x[k], balls_[k].d0, c.z()));
        path.points.push_back(c);
        path.points = thin_path(path.points, 400);
        path.color = kSceneBody[k];
        path.label = names[k];
        sc.paths.push_back(std::move(path));
        framed.push_back(c);
        framed.push_back(Vec3(0, c.y(), c.z()));  // where it started
      }
      sc.arrows.push_back(moment_of(balls_[2], s.positions[2]));
    } else {
      const Snapshot s = sweep_.world->snapshot();
      const Vec3 c = s.positions[0];
      sc.surfaces.push_back(floor_surface(-4 * R, 12 * R, -2.5 * R, 2.5 * R, 0.0, board));
      sc.arrows.push_back(gravity_arrow(Vec3(-2.5 * R, 0, 0) + 4.5 * R * sc.up, g, 2.5 * R));
      std::string what = "rolling resistance: ";
      if (onset_ >= 0) {
        char b[64];
        std::snprintf(b, sizeof b, "rolls (from %.1f deg)", onset_ / kDeg);
        what += b;
      } else {
        what += "stays";
      }
      sc.labels.push_back({c + 1.2 * R * sc.up, what, kSceneBody[2], SceneRole::Body});
      sc.markers.push_back(body_spot(c, s.orientations[0], R));
      sc.arrows.push_back(moment_of(sweep_, c));
      LessonPath path;
      for (const SweepRow& r : sweep_rows_) path.points.push_back(Vec3(r.x, sweep_.d0, c.z()));
      path.points.push_back(c);
      path.points = thin_path(path.points, 400);
      path.color = kSceneBody[2];
      sc.paths.push_back(std::move(path));
      framed = {c, Vec3(0, c.y(), c.z())};
    }
    frame_points(sc, framed, 2.5 * R);
    return sc;
  }

 private:
  struct Row {
    double t, tilt;
    std::array<double, 3> x, v;
    double ratio;
  };
  struct SweepRow {
    double tilt, ratio, x;  // x: the ball's centre, for its path in the picture
  };

  double target() const { return params_.get("tilt_deg") * kDeg; }
  bool auto_sweep() const { return params_.get("auto_sweep") != 0; }
  double rate() const { return params_.get("tilt_rate_deg_per_s") * kDeg; }

  FloorBall make_ball(int kind, double tilt) const {
    Material m;
    m.kn = params_.get("kn_pa");
    m.alpha = params_.get("alpha");
    m.density = params_.get("density");
    m.damping = 0;
    m.beta = kind == 2 ? params_.get("beta") : 0.0;
    m.eta = kind == 2 ? params_.get("eta") : 0.0;
    WallMaterial wm;
    wm.mu_deg = kind == 0 ? 0.0 : params_.get("wall_mu_deg");
    wm.rolling = kind == 2;
    const double R = params_.get("radius_m");
    // Gravity's normal part sets the resting overlap: placed for the flat floor; the tilt
    // comes slowly, so the overlap follows.
    // The picture's box: as far as the sliding ball gets.
    const double t =
        params_.get("tilt_deg") / params_.get("tilt_rate_deg_per_s") + params_.get("duration_s");
    const double reach = 0.5 * g_ * std::sin(params_.get("tilt_deg") * kDeg) * t * t;
    return make_floor_ball(m, wm, R, tilted_gravity(g_, tilt), 0, 3 * R * kind,
                           std::min(reach, 100.0), params_.get("dt_safety"));
  }

  std::array<double, 3> expected_accelerations() const {
    const double tilt = held_since_ >= 0 ? tilt_ : target();
    const double R = balls_[1].radius, eta = params_.get("eta");
    // d at the held tilt: the normal load is m g cos(theta).
    auto d_at = [&](const FloorBall& b) {
      return b.radius - b.mass * g_ * std::cos(tilt) / b.wall.kn;
    };
    const double a2 = tilt <= threshold_ ? 0.0
                                         : closed_form::plastic_roll_acceleration(g_, tilt, eta, R,
                                                                                  d_at(balls_[2]));
    return {closed_form::slide_acceleration(g_, tilt),
            closed_form::roll_acceleration(g_, tilt, R, d_at(balls_[1])), a2};
  }

  double velocity_at(double t, int k) const {
    for (const Row& r : rows_)
      if (r.t >= t) return r.v[k];
    return rows_.empty() ? 0.0 : rows_.back().v[k];
  }

  void record() {
    Row r{time_, tilt_, {}, {}, balls_[2].floor_contact().ratio};
    for (int k = 0; k < 3; ++k) {
      r.x[k] = balls_[k].world->position(balls_[k].id).x();
      r.v[k] = balls_[k].world->velocity(balls_[k].id).x();
    }
    rows_.push_back(r);
  }

  double g_ = 0, dt_ = 0;
  std::array<FloorBall, 3> balls_;
  FloorBall sweep_;
  double threshold_ = 0;
  int phase_ = 0;  // 0 the three balls, 1 the threshold sweep, 2 done
  double tilt_ = 0, time_ = 0, held_since_ = -1, measured_tilt_ = 0;
  double sweep_tilt_ = 0, sweep_time_ = 0, sweep_ratio_ = 0, onset_ = -1, onset_time_ = -1;
  int64_t steps_ = 0, record_every_ = 1;
  std::vector<Row> rows_;
  std::vector<SweepRow> sweep_rows_;
};

}  // namespace

LessonInfo incline_lesson_info() {
  LessonInfo i;
  i.name = "incline";
  i.title = "Three balls on an incline: slide, roll, stay";
  i.summary =
      "Gravity tilted by theta: frictionless slides with g sin(theta), frictional rolls with "
      "(5/7) g sin(theta), with rolling resistance it stays while tan(theta) <= eta and rolls "
      "once tilted past it (checks: accelerations within 1 %, threshold within 0.5 deg).";
  i.color_mode = "rotation";
  i.defaults = incline_defaults();
  i.make = [](const LessonParameters& p) { return std::make_unique<InclineLesson>(p); };
  return i;
}

}  // namespace triax
