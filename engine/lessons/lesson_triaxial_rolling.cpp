// Lesson "triaxial-rolling": the same small sample sheared twice, without rolling
// resistance (beta = 0) and with it (beta, eta), overlaid: the rolling resistance raises
// the peak (paper §6: beta controls the peak, eta the post-peak; both barely change the
// dilatancy), and with it a fraction of the contacts rolls plastically. The sample is
// generated once (frictionless growth, paper §8.1) and copied, as in `triax series`.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "engine/lessons/lesson.hpp"
#include "engine/lessons/lesson_scene_parts.hpp"
#include "engine/triaxial_test.hpp"
#include "engine/world.hpp"

namespace triax {

namespace {

LessonParameters triaxial_rolling_defaults() {
  return LessonParameters({
      {"count", 1500, 50, 200000, "spheres in the sample", false, true},
      {"porosity", 0.40, 0.3, 0.6, "porosity after radius expansion"},
      {"sigma3_kpa", 100, 1, 1e5, "confining pressure (kPa)"},
      {"axial_strain_max", 0.08, 0.005, 0.5, "end of the shear stage"},
      {"inertial_number", 2e-3, 1e-5, 0.1, "sets the strain rate"},
      {"kn_pa", 9.6e8, 1e5, 1e12, "normal stiffness modulus kn (Pa)"},
      {"alpha", 0.04, 1e-3, 10, "ks / kn"},
      {"mu_deg", 30, 0, 89, "friction angle (deg)"},
      {"beta", 0.12, 1e-3, 10, "rolling stiffness coefficient of the second run"},
      {"eta", 1.0, 1e-3, 10, "plastic moment coefficient of the second run"},
      {"seed", 1, 0, 1e9, "sample seed", false, true},
      {"threads", 0, 0, 64, "engine threads (0: all cores)", false, true},
  });
}

TriaxConfig config_for(const LessonParameters& p, double beta) {
  TriaxConfig c;
  c.material.kn = p.get("kn_pa");
  c.material.alpha = p.get("alpha");
  c.material.mu_deg = p.get("mu_deg");
  c.material.beta = beta;
  c.material.eta = p.get("eta");
  c.sample.count = static_cast<int64_t>(p.get("count"));
  c.sample.porosity = p.get("porosity");
  c.sample.seed = static_cast<uint64_t>(p.get("seed"));
  // The paper's radii (quick.toml): mean sphere volume 9.37e-4 m^3; a prism of slenderness 2.
  const double v = c.sample.count * 9.37e-4 / (1 - c.sample.porosity);
  const double d = std::cbrt(v / 2);
  c.sample.size = Vec3(d, 2 * d, d);
  c.test.sigma3 = 1e3 * p.get("sigma3_kpa");
  c.test.axial_strain_max = p.get("axial_strain_max");
  c.test.inertial_number = p.get("inertial_number");
  c.test.record_interval = std::min(1e-3, c.test.axial_strain_max / 40);
  c.test.snapshot_interval = 0;
  c.test.threads = static_cast<int>(p.get("threads"));
  return c;
}

class TriaxialRollingLesson : public Lesson {
 public:
  explicit TriaxialRollingLesson(LessonParameters p) : Lesson(std::move(p)) {
    prep_ = std::make_unique<TriaxialTest>(config_for(params_, 0.0));
  }

  std::string name() const override { return "triaxial-rolling"; }
  bool finished() const override { return done_[0] && done_[1]; }
  double fraction_done() const override {
    if (!runs_[0]) return 0.1 * (prep_ ? prep_->progress().stage_fraction : 0.0);
    double f = 0;
    for (int k = 0; k < 2; ++k) {
      const Progress pr = runs_[k]->progress();
      f += done_[k] ? 1.0
                    : (pr.stage == Stage::Shear
                           ? 0.2 + 0.8 * pr.axial_strain / params_.get("axial_strain_max")
                           : 0.2 * pr.stage_fraction);
    }
    return 0.1 + 0.9 * f / 2;
  }
  double simulated_time() const override {
    return runs_[1] ? runs_[1]->world().time() : (prep_ ? prep_->world().time() : 0.0);
  }
  int64_t steps() const override {
    int64_t n = prep_ ? prep_->world().step_count() : 0;
    for (int k = 0; k < 2; ++k)
      if (runs_[k]) n += runs_[k]->world().step_count();
    return n;
  }

  bool advance(int64_t max_steps) override {
    if (!runs_[0]) {
      prep_->advance(max_steps);
      if (prep_->stage() == Stage::Generation) return true;
      if (prep_->stage() == Stage::Failed) throw LessonError("sample generation failed");
      runs_[0] = std::make_unique<TriaxialTest>(config_for(params_, 0.0), prep_->world());
      runs_[1] =
          std::make_unique<TriaxialTest>(config_for(params_, params_.get("beta")), prep_->world());
      return true;
    }
    // Both runs side by side, in step: once one is in shear ahead of the other (its
    // isotropic stage ended sooner, or it is further in eps1), only the one behind runs.
    // Each run's own steps are the same whichever order they come in.
    const bool shear0 = runs_[0]->stage() == Stage::Shear,
               shear1 = runs_[1]->stage() == Stage::Shear;
    int only = -1;
    if (!done_[0] && !done_[1] && (shear0 || shear1)) {
      if (shear0 != shear1)
        only = shear0 ? 1 : 0;
      else
        only = runs_[0]->progress().axial_strain <= runs_[1]->progress().axial_strain ? 0 : 1;
    }
    for (int k = 0; k < 2; ++k) {
      if (done_[k] || (only >= 0 && k != only)) continue;
      const bool more = runs_[k]->advance(std::max<int64_t>(1, max_steps / 2));
      if (!more) {
        if (runs_[k]->stage() == Stage::Failed)
          throw LessonError("triaxial run " + std::to_string(k) +
                            " failed: " + runs_[k]->progress().message);
        done_[k] = true;
      }
    }
    return !finished();
  }

  Snapshot snapshot() const override {
    if (runs_[1]) return runs_[1]->snapshot();
    return prep_->snapshot();
  }
  std::vector<View> views() const override {  // beta = 0 beside beta > 0
    if (!runs_[1]) return {{prep_->snapshot(), scene()}};
    std::vector<View> v;
    for (int k = 0; k < 2; ++k) {
      Snapshot s = runs_[k]->snapshot();
      LessonScene sc = scene_of(s, k, true);
      v.push_back({std::move(s), std::move(sc)});
    }
    return v;
  }

  LessonTable table() const override {
    LessonTable t;
    t.columns = {"beta",
                 "eps1",
                 "q_kpa",
                 "epsv",
                 "sigma3_kpa",
                 "rolling_plastic_fraction",
                 "sliding_fraction",
                 "coordination"};
    for (int k = 0; k < 2; ++k) {
      if (!runs_[k]) continue;
      const double beta = k == 0 ? 0.0 : params_.get("beta");
      for (const CurvePoint& c : runs_[k]->curve())
        t.rows.push_back({beta, c.eps1, c.q / 1e3, c.epsv, c.sigma3 / 1e3, c.rolling_fraction,
                          c.sliding_fraction, c.coordination});
    }
    return t;
  }

  LessonPlot plot() const override {
    LessonPlot p;
    p.title = "deviator q against axial strain, without and with rolling resistance";
    p.x_label = "eps1 (%)";
    p.y_label = "q (kPa)";
    for (int k = 0; k < 2; ++k) {
      if (!runs_[k]) continue;
      std::ostringstream label;
      label << "beta = " << (k == 0 ? 0.0 : params_.get("beta"));
      LessonLine l{label.str(), {}, {}, false};
      double q_peak = 0;
      for (const CurvePoint& c : runs_[k]->curve()) {
        l.x.push_back(100 * c.eps1);
        l.y.push_back(c.q / 1e3);
        q_peak = std::max(q_peak, c.q / 1e3);
      }
      p.lines.push_back(std::move(l));
      if (done_[k]) {  // the peak, as a level line
        LessonLine pk{"peak, " + label.str(),
                      {0, 100 * params_.get("axial_strain_max")},
                      {q_peak, q_peak},
                      true};
        p.lines.push_back(std::move(pk));
      }
    }
    return p;
  }

  std::vector<LessonPlot> extra_plots() const override {
    LessonPlot v{"volumetric strain (compression positive): dilatancy", "eps1 (%)", "epsv (%)", {}};
    LessonPlot r{
        "contacts at the plastic rolling limit eta r |Fn|", "eps1 (%)", "rolling-plastic (%)", {}};
    for (int k = 0; k < 2; ++k) {
      if (!runs_[k]) continue;
      std::ostringstream label;
      label << "beta = " << (k == 0 ? 0.0 : params_.get("beta"));
      LessonLine lv{label.str(), {}, {}, false}, lr{label.str(), {}, {}, false};
      for (const CurvePoint& c : runs_[k]->curve()) {
        lv.x.push_back(100 * c.eps1);
        lv.y.push_back(100 * c.epsv);
        lr.x.push_back(100 * c.eps1);
        lr.y.push_back(100 * c.rolling_fraction);
      }
      v.lines.push_back(std::move(lv));
      r.lines.push_back(std::move(lr));
    }
    return {v, r};
  }

  std::vector<LessonCheck> checks() const override {
    std::vector<LessonCheck> out;
    if (!finished()) return out;
    MacroParameters m[2];
    double rolling[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      m[k] = runs_[k]->summary().macro;
      const auto& c = runs_[k]->curve();
      for (const CurvePoint& pt : c) rolling[k] = std::max(rolling[k], pt.rolling_fraction);
    }
    out.push_back({"peak friction angle, beta = 0", m[0].peak_friction_deg, 0, 0,
                   LessonCheck::Relation::AtLeast, "deg", "reported"});
    out.push_back({"peak friction angle, beta > 0", m[1].peak_friction_deg, 0, 0,
                   LessonCheck::Relation::AtLeast, "deg", "reported"});
    out.push_back({"peak friction angle rises with rolling resistance (difference)",
                   m[1].peak_friction_deg - m[0].peak_friction_deg, 0.5, 0,
                   LessonCheck::Relation::AtLeast, "deg", "paper §6: beta controls the peak"});
    out.push_back({"dilatancy angle, beta = 0", m[0].dilatancy_deg, 0, 0,
                   LessonCheck::Relation::AtLeast, "deg", "reported"});
    out.push_back({"dilatancy angle, beta > 0", m[1].dilatancy_deg, 0, 0,
                   LessonCheck::Relation::AtLeast, "deg", "reported"});
    out.push_back({"largest fraction of rolling-plastic contacts, beta > 0", rolling[1], 1e-3, 0,
                   LessonCheck::Relation::AtLeast, "", "contacts at eta r |Fn|"});
    out.push_back({"fraction of rolling-plastic contacts, beta = 0", rolling[0], 0, 0,
                   LessonCheck::Relation::Absolute, "", "no rolling moment without kr"});
    return out;
  }

  std::vector<std::string> status_lines() const override {
    std::ostringstream a, b;
    if (!runs_[0]) {
      a << "preparing the sample by radius expansion ("
        << static_cast<int>(100 * prep_->progress().stage_fraction) << " %)";
    } else {
      for (int k = 0; k < 2; ++k) {
        const Progress pr = runs_[k]->progress();
        const auto& c = runs_[k]->curve();
        (k == 0 ? a : b) << "beta = " << (k == 0 ? 0.0 : params_.get("beta")) << ": "
                         << stage_name(pr.stage) << ", eps1 = " << 100 * pr.axial_strain
                         << " %, q = " << (c.empty() ? 0.0 : c.back().q / 1e3)
                         << " kPa, rolling-plastic "
                         << (c.empty() ? 0.0 : 100 * c.back().rolling_fraction) << " %";
      }
    }
    return {a.str(), b.str()};
  }

  // The sample shown (the run with rolling resistance): its two platens, sigma1 pressing on
  // them and sigma3 on the sides as arrows with their values, and what the sample is.
  LessonScene scene() const override { return scene_of(snapshot(), 1, false); }

 private:
  // The picture of run k (0: beta = 0, 1: beta > 0; the sample while it is prepared);
  // `beside`: half a view wide, the label short (the movie writes eps1 above each view).
  LessonScene scene_of(const Snapshot& s, int k, bool beside) const {
    LessonScene sc;
    const Vec3 lo(s.walls[0].position, s.walls[2].position, s.walls[4].position);
    const Vec3 hi(s.walls[1].position, s.walls[3].position, s.walls[5].position);
    if (!(hi.x() > lo.x() && hi.y() > lo.y() && hi.z() > lo.z())) return sc;
    const Vec3 size = hi - lo, mid = 0.5 * (lo + hi);
    sc.scale = size.x();
    sc.azimuth_deg = 30;
    sc.elevation_deg = 18;
    sc.wall_box = true;
    for (double y : {lo.y(), hi.y()}) {
      LessonSurface p;
      p.centre = Vec3(mid.x(), y, mid.z());
      p.u = Vec3(0, 0, 0.6 * size.z());
      p.v = Vec3(0.6 * size.x(), 0, 0);
      p.color = {0.62f, 0.66f, 0.72f, 1};
      p.role = SceneRole::Board;
      p.label = y == hi.y() ? "platen" : "";
      sc.surfaces.push_back(p);
    }
    const double arrow = 0.35 * size.y();
    if (runs_[k]) {
      LessonArrow s1;
      s1.origin = Vec3(mid.x(), hi.y() + arrow, mid.z());
      s1.vector = Vec3(0, -arrow, 0);
      s1.value = s.test.sigma1 / 1e3;
      s1.unit = "kPa";
      s1.label = scene_value("sigma1", s1.value, "kPa");
      s1.color = kSceneForce;
      s1.role = SceneRole::Force;
      sc.arrows.push_back(s1);
      for (double side : {1.0, -1.0}) {
        LessonArrow s3;
        const double x = side > 0 ? hi.x() : lo.x();
        s3.origin = Vec3(x + side * 0.5 * arrow, mid.y(), mid.z());
        s3.vector = Vec3(-side * 0.5 * arrow, 0, 0);
        s3.value = s.test.sigma3 / 1e3;
        s3.unit = "kPa";
        s3.label = side > 0 ? scene_value("sigma3", s3.value, "kPa") : "";
        s3.color = kSceneGravity;
        s3.role = SceneRole::Force;
        sc.arrows.push_back(s3);
      }
    }
    char what[128];
    if (runs_[k] && beside)
      std::snprintf(what, sizeof what, "beta %.3g", k == 1 ? params_.get("beta") : 0.0);
    else if (runs_[k] && k == 1)
      std::snprintf(what, sizeof what, "rolling resistance: beta %.3g, eta %.3g, eps1 %.2f %%",
                    params_.get("beta"), params_.get("eta"), 100 * s.test.axial_strain);
    else if (runs_[k])
      std::snprintf(what, sizeof what, "no rolling resistance: beta 0, eps1 %.2f %%",
                    100 * s.test.axial_strain);
    else
      std::snprintf(what, sizeof what, "preparing the sample");
    sc.labels.push_back({Vec3(mid.x(), lo.y(), hi.z()), what, kSceneBody[1], SceneRole::Body});
    frame_points(sc, {lo, hi}, 0.15 * size.x());
    sc.frame_max.y() += arrow;  // the sigma1 arrow above the top platen
    return sc;
  }

  std::unique_ptr<TriaxialTest> prep_;
  std::unique_ptr<TriaxialTest> runs_[2];
  bool done_[2] = {false, false};
};

}  // namespace

LessonInfo triaxial_rolling_lesson_info() {
  LessonInfo i;
  i.name = "triaxial-rolling";
  i.title = "Triaxial test with and without rolling resistance";
  i.summary =
      "The same small sample sheared with beta = 0 and with beta = 0.12, overlaid: the peak "
      "rises with rolling resistance, the dilatancy barely changes, and a fraction of the "
      "contacts rolls plastically.";
  i.color_mode = "rolling";
  i.defaults = triaxial_rolling_defaults();
  i.make = [](const LessonParameters& p) { return std::make_unique<TriaxialRollingLesson>(p); };
  return i;
}

}  // namespace triax
