// Lesson "sandpile": a column of grains settled under gravity in a square box on a rough
// floor (the floor wall with the grains' friction and rolling resistance), released by
// removing the four side walls; the grains collapse into a pile. Its angle of repose is
// measured from the surface: the highest grain top in rings around the column's axis, and
// the least-squares slope of that profile over the pile's flank. Rolling resistance (beta,
// eta) keeps grains from rolling down the flank: the angle rises with eta.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "engine/lessons/lesson.hpp"
#include "engine/lessons/lesson_scene_parts.hpp"
#include "engine/sample_generation.hpp"
#include "engine/world.hpp"

namespace triax {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kSides[4] = {0, 1, 4, 5};  // x-, x+, z-, z+ (y is up)

LessonParameters sandpile_defaults() {
  return LessonParameters({
      {"count", 800, 20, 200000, "number of grains", false, true},
      {"r_min", 0.04, 1e-3, 10, "smallest radius (m); radii uniform in [r_min, r_max]"},
      {"r_max", 0.06, 1e-3, 10, "largest radius (m)"},
      {"column_width_m", 0.6, 0.05, 100, "side of the square column (m)"},
      {"density", 2650, 1, 1e5, "grain density (kg/m^3)"},
      {"kn_pa", 1e8, 1e5, 1e12, "normal stiffness modulus kn (Pa); softer is faster"},
      {"alpha", 0.04, 1e-3, 10, "ks / kn"},
      {"mu_deg", 30, 0, 89, "friction angle, grains and floor (deg)"},
      {"beta", 0.12, 0, 10, "rolling stiffness coefficient"},
      {"eta", 1.0, 0, 10, "plastic moment coefficient"},
      {"damping", 0.3, 0, 0.9, "Cundall local damping (the law has no other dissipation)"},
      {"g", 9.81, 0.01, 100, "gravity (m/s^2)"},
      {"release_speed_m_per_s", 0.3, 0, 100,
       "side walls move outward at this speed (0: removed at once)"},
      {"fill_s", 1.0, 0.1, 100, "time for the column to settle before the release (s)"},
      {"max_time_s", 4.0, 0.1, 1000, "longest time after the release (s)"},
      {"dt_safety", 0.5, 1e-3, 0.9, "time step / critical time step"},
      {"seed", 1, 0, 1e9, "random placement seed", false, true},
  });
}

class SandpileLesson : public Lesson {
 public:
  explicit SandpileLesson(LessonParameters p) : Lesson(std::move(p)) {
    Material m;
    m.kn = params_.get("kn_pa");
    m.alpha = params_.get("alpha");
    m.mu_deg = params_.get("mu_deg");
    m.beta = params_.get("beta");
    m.eta = params_.get("eta");
    m.density = params_.get("density");
    m.damping = params_.get("damping");
    WallMaterial wm;
    wm.mu_deg = m.mu_deg;
    wm.rolling = true;
    const double r0 = params_.get("r_min"), r1 = params_.get("r_max");
    if (!(r1 >= r0)) throw LessonError("sandpile: r_max must be at least r_min");
    Rng rng(static_cast<uint64_t>(params_.get("seed")));
    const int n = static_cast<int>(params_.get("count"));
    std::vector<double> radii(n);
    double vs = 0;
    for (double& r : radii) {
      r = r0 + (r1 - r0) * rng.uniform();
      vs += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    }
    r_mean_ = 0.5 * (r0 + r1);
    const double w = params_.get("column_width_m");
    if (w < 4 * r1) throw LessonError("sandpile: column_width_m must be at least 4 r_max");
    const double h = vs / (0.25 * w * w);  // placed loosely, at a solid fraction of 0.25
    const Packing pk =
        place_without_overlap(radii, Vec3(-w / 2, 0, -w / 2), Vec3(w / 2, h, w / 2), rng);
    world_ = std::make_unique<World>(m, wm);
    for (size_t k = 0; k < pk.centers.size(); ++k) world_->add_particle(pk.centers[k], pk.radii[k]);
    world_->set_box(Vec3(-w / 2, 0, -w / 2), Vec3(w / 2, h, w / 2));
    world_->walls()[3].active = false;  // open top (y is up)
    world_->set_gravity(Vec3(0, -params_.get("g"), 0));
    world_->set_threads(1);
    world_->step();  // contacts for the time step
    // Under the column's weight a grain has more contacts than when placed: a margin.
    world_->set_dt(params_.get("dt_safety") * 0.5 * world_->critical_time_step());
    height0_ = h;
  }

  std::string name() const override { return "sandpile"; }
  bool finished() const override { return phase_ == 2; }
  double fraction_done() const override {
    const double total = params_.get("fill_s") + params_.get("max_time_s");
    return phase_ == 2 ? 1.0 : std::min(1.0, world_->time() / total);
  }
  double simulated_time() const override { return world_->time(); }
  int64_t steps() const override { return world_->step_count(); }

  bool advance(int64_t max_steps) override {
    World& w = *world_;
    for (int64_t k = 0; k < max_steps && phase_ < 2; ++k) {
      w.step();
      const bool check = w.step_count() % 100 == 0;
      if (phase_ == 0 && w.time() >= params_.get("fill_s")) {
        const double v = params_.get("release_speed_m_per_s");
        for (int j : kSides) {
          if (v > 0)
            w.walls()[j].velocity = -w.walls()[j].inward() * v;  // the box opens slowly
          else
            w.walls()[j].active = false;  // lifted at once
        }
        w.invalidate_neighbors();
        phase_ = 1;
        t_release_ = w.time();
      } else if (phase_ == 1 && check) {
        // An opening box is removed once it is far from the pile.
        const double half = 0.5 * params_.get("column_width_m");
        if (w.walls()[1].active && w.walls()[1].position > half + 8 * half) {
          for (int j : kSides) {
            w.walls()[j].active = false;
            w.walls()[j].velocity = 0;
          }
          w.invalidate_neighbors();
        }
        const double t = w.time() - t_release_;
        // At rest: the mean kinetic energy below 1e-6 of a grain's weight times its radius.
        const double m = w.mass(0), e_ref = m * params_.get("g") * r_mean_;
        const double ke = w.kinetic_energy() / w.particle_count();
        if (w.step_count() % 1000 == 0) rows_.push_back({t, ke / e_ref, measure().angle_deg});
        if ((t > 0.5 && ke < 1e-6 * e_ref) || t >= params_.get("max_time_s")) {
          phase_ = 2;
          final_ = measure();
          rows_.push_back({t, ke / e_ref, final_.angle_deg});
        }
      }
    }
    return phase_ < 2;
  }

  Snapshot snapshot() const override {
    Snapshot s = world_->snapshot();
    s.test.stage = phase_ == 0 ? "column" : (phase_ == 1 ? "collapse" : "at rest");
    if (phase_ >= 1) {  // a floor box around the pile for the picture
      const Profile pr = measure();
      const double reach = std::max(pr.reach, params_.get("column_width_m"));
      s.walls[0].position = s.walls[4].position = -reach;
      s.walls[1].position = s.walls[5].position = reach;
      double top = 0;
      for (size_t k = 0; k < s.positions.size(); ++k)
        top = std::max(top, s.positions[k].y() + s.radii[k]);
      s.walls[3].position = std::max(top, 0.5 * reach);
    }
    return s;
  }

  LessonTable table() const override {  // the surface profile (final once at rest)
    LessonTable t;
    t.columns = {"distance_from_axis_m", "surface_height_m", "fit_height_m"};
    const Profile pr = phase_ == 2 ? final_ : measure();
    for (size_t k = 0; k < pr.rho.size(); ++k)
      t.rows.push_back({pr.rho[k], pr.h[k], pr.intercept + pr.slope * pr.rho[k]});
    return t;
  }

  LessonPlot plot() const override {
    LessonPlot p;
    p.title = "surface of the pile (highest grain top by distance from the axis)";
    p.x_label = "distance from the axis (m)";
    p.y_label = "height (m)";
    const Profile pr = phase_ == 2 ? final_ : measure();
    LessonLine run{"surface", pr.rho, pr.h, false};
    char label[64];
    std::snprintf(label, sizeof label, "fit: angle of repose %.1f deg", pr.angle_deg);
    LessonLine fit{label, {}, {}, true};
    if (pr.fit_n >= 2) {
      fit.x = {pr.fit_rho0, pr.fit_rho1};
      fit.y = {pr.intercept + pr.slope * pr.fit_rho0, pr.intercept + pr.slope * pr.fit_rho1};
    }
    p.lines = {std::move(run), std::move(fit)};
    return p;
  }

  std::vector<LessonCheck> checks() const override {
    std::vector<LessonCheck> out;
    // The angle is not a closed form: the lesson checks that a pile formed (a flank of at
    // least three rings) and reports the angle; the trend with eta is the ctest's check.
    out.push_back({"angle of repose", final_.angle_deg, 0.0, 0.0, LessonCheck::Relation::AtLeast,
                   "deg", "measured from the surface; rises with eta"});
    out.push_back({"rings on the pile's flank used by the fit", double(final_.fit_n), 3.0, 0.0,
                   LessonCheck::Relation::AtLeast, "", "a pile formed"});
    return out;
  }

  std::vector<std::string> status_lines() const override {
    std::ostringstream a, b;
    const Profile pr = phase_ == 2 ? final_ : measure();
    a << (phase_ == 0 ? "column settling" : (phase_ == 1 ? "collapsing" : "at rest"))
      << ", t = " << world_->time() << " s";
    if (phase_ >= 1) a << ", angle of the surface " << pr.angle_deg << " deg";
    b << "beta = " << params_.get("beta") << ", eta = " << params_.get("eta")
      << ": rolling resistance holds grains on the flank";
    return {a.str(), b.str()};
  }

  // The rough floor, the column's side walls while they stand (translucent), gravity, the
  // grains' label, and once the pile forms its fitted flank on both sides of the axis in the
  // plane z = 0 (facing the suggested camera), with the angle of repose written beside it.
  LessonScene scene() const override {
    LessonScene sc;
    const Snapshot s = world_->snapshot();
    const double w = params_.get("column_width_m");
    const Profile pr = phase_ == 2 ? final_ : measure();
    const double reach = phase_ >= 1 ? std::max(pr.reach, w) : 0.5 * w;
    sc.scale = 2 * r_mean_;
    sc.azimuth_deg = 0;
    sc.elevation_deg = 14;
    double top = 0;
    for (size_t k = 0; k < s.positions.size(); ++k)
      top = std::max(top, s.positions[k].y() + s.radii[k]);
    const double half = std::max(reach, w) + 4 * r_mean_;
    sc.surfaces.push_back(
        floor_surface(-half, half, -half, half, 0.0,
                      scene_value("rough floor: mu", params_.get("mu_deg"), "deg")));
    for (int j : kSides) {
      const Wall& wall = world_->walls()[j];
      if (!wall.active || phase_ == 2) continue;
      LessonSurface side;
      const Vec3 n = Vec3::Unit(wall.axis);
      // Across to the two walls beside it (x walls span z, z walls span x), as they open.
      const int across = 2 - wall.axis;
      const double lo = world_->walls()[2 * across].position,
                   hi = world_->walls()[2 * across + 1].position;
      side.centre =
          wall.position * n + 0.5 * (lo + hi) * Vec3::Unit(across) + 0.5 * height0_ * Vec3::UnitY();
      side.u = 0.5 * (hi - lo) * Vec3::Unit(across);
      side.v = 0.5 * height0_ * Vec3::UnitY();
      side.color = {0.70f, 0.78f, 0.90f, 0.14f};
      side.role = SceneRole::Other;
      sc.surfaces.push_back(side);
    }
    sc.arrows.push_back(gravity_arrow(Vec3(-0.8 * half, std::max(top, 0.3 * w), 0),
                                      Vec3(0, -params_.get("g"), 0), 0.25 * w));
    char grains[96];
    std::snprintf(grains, sizeof grains, "%zu grains, rolling resistance beta %.2g, eta %.2g",
                  s.positions.size(), params_.get("beta"), params_.get("eta"));
    sc.labels.push_back({Vec3(0, top + 2 * r_mean_, 0), grains, kSceneBody[0], SceneRole::Body});
    if (phase_ >= 1 && pr.fit_n >= 2) {
      char angle[64];
      std::snprintf(angle, sizeof angle, "angle of repose %.1f deg (fit)", pr.angle_deg);
      for (double side : {1.0, -1.0}) {
        LessonSceneLine flank;
        flank.a = Vec3(side * pr.fit_rho0, pr.intercept + pr.slope * pr.fit_rho0, 0);
        flank.b = Vec3(side * pr.fit_rho1, pr.intercept + pr.slope * pr.fit_rho1, 0);
        flank.label = side > 0 ? angle : "";
        flank.color = kSceneFit;
        flank.on_top = true;
        sc.lines.push_back(flank);
        // The level the angle is measured from, at the flank's foot.
        LessonSceneLine level;
        level.a = flank.b;
        level.b = Vec3(side * pr.fit_rho0, flank.b.y(), 0);
        level.color = {kSceneFit.r, kSceneFit.g, kSceneFit.b, 0.6f};
        level.on_top = true;
        sc.lines.push_back(level);
      }
      frame_points(sc, {Vec3(-reach, 0, -reach), Vec3(reach, top, reach)}, 2 * r_mean_);
    } else {
      frame_points(sc,
                   {Vec3(-0.5 * w, 0, -0.5 * w), Vec3(0.5 * w, std::max(top, 0.5 * w), 0.5 * w)},
                   2 * r_mean_);
    }
    return sc;
  }

 private:
  struct Row {
    double t, ke, angle;
  };
  struct Profile {
    std::vector<double> rho, h;  // ring centre, highest grain top
    double slope = 0, intercept = 0, angle_deg = NAN, reach = 0;
    double fit_rho0 = 0, fit_rho1 = 0;
    int fit_n = 0;
  };

  // The surface: rings of width 2 r_mean around the axis, each the highest grain top, out to
  // the first empty ring (grains that rolled away alone are not the pile). The flank is the
  // rings whose height is between 15 % and 85 % of the way from one grain layer up to the
  // top ring; the angle is that of their least-squares line.
  Profile measure() const {
    Profile pr;
    const Snapshot s = world_->snapshot();
    const double dr = 2 * r_mean_;
    std::vector<double> top(400, -1);
    for (size_t k = 0; k < s.positions.size(); ++k) {
      const Vec3& x = s.positions[k];
      const double rho = std::hypot(x.x(), x.z());
      const size_t b = static_cast<size_t>(rho / dr);
      if (b < top.size()) top[b] = std::max(top[b], x.y() + s.radii[k]);
    }
    for (size_t b = 0; b < top.size() && top[b] > 0; ++b) {
      pr.rho.push_back((b + 0.5) * dr);
      pr.h.push_back(top[b]);
      pr.reach = (b + 1) * dr;
    }
    if (pr.h.empty()) return pr;
    const double h_top = *std::max_element(pr.h.begin(), pr.h.end());
    const double base = 2 * r_mean_, span = h_top - base;
    std::vector<double> fx, fy;
    const size_t peak = std::max_element(pr.h.begin(), pr.h.end()) - pr.h.begin();
    for (size_t b = peak; b < pr.h.size() && pr.h[b] >= base + 0.15 * span; ++b)
      if (pr.h[b] <= base + 0.85 * span) {
        fx.push_back(pr.rho[b]);
        fy.push_back(pr.h[b]);
      }
    const LineFit f = fit_line(fx, fy);
    pr.fit_n = f.n;
    if (f.n >= 2) {
      pr.slope = f.slope;
      pr.intercept = f.intercept;
      pr.angle_deg = std::atan(-f.slope) / kDeg;
      pr.fit_rho0 = fx.front();
      pr.fit_rho1 = fx.back();
    } else {
      // No flank (a flat layer): the angle from the top to the edge.
      pr.angle_deg = std::atan(std::max(0.0, span) / std::max(dr, pr.reach)) / kDeg;
    }
    return pr;
  }

  std::unique_ptr<World> world_;
  double r_mean_ = 0, height0_ = 0, t_release_ = 0;
  int phase_ = 0;  // 0 column, 1 collapse, 2 at rest (or out of time)
  Profile final_;
  std::vector<Row> rows_;
};

}  // namespace

LessonInfo sandpile_lesson_info() {
  LessonInfo i;
  i.name = "sandpile";
  i.title = "Sandpile: the angle of repose rises with rolling resistance";
  i.summary =
      "A column of grains released on a rough floor collapses into a pile; its angle of "
      "repose, measured from the surface, is larger with eta = 1 than with eta = 0.";
  i.color_mode = "displacement";
  i.defaults = sandpile_defaults();
  i.make = [](const LessonParameters& p) { return std::make_unique<SandpileLesson>(p); };
  return i;
}

}  // namespace triax
