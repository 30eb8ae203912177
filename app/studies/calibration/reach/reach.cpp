#include "app/studies/calibration/reach/reach.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "app/formats/config_file.hpp"
#include "app/studies/calibration/reach/response_surface.hpp"
#include "app/studies/calibration/search/design.hpp"
#include "engine/state_hash.hpp"

namespace triax::studies::calibration {

namespace {

// What a surface is fitted to: ln E (the objective's E term is logarithmic), the others as
// they are.
double to_fit(Measure m, double v) {
  return m == Measure::E ? (v > 0 ? std::log(v) : kNan) : v;
}
double from_fit(Measure m, double y) {
  return m == Measure::E ? std::exp(y) : y;
}
// One tolerance in the fitted quantity's units.
double fit_tolerance(const ReachTarget& t, const Tolerances& tol) {
  switch (t.m) {
    case Measure::E:
      return tol.e_rel;
    case Measure::Nu:
      return tol.nu_rel * std::abs(t.value);
    case Measure::Phi:
      return tol.phi_deg;
    case Measure::Psi:
      return tol.psi_deg;
  }
  return 1;
}

double value_of(const ReachTest& t, Measure m) {
  switch (m) {
    case Measure::E:
      return t.e;
    case Measure::Nu:
      return t.nu;
    case Measure::Phi:
      return t.phi;
    case Measure::Psi:
      return t.psi;
  }
  return kNan;
}

std::string fmtg(double v, int digits = 4) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

// In the units the table uses (MPa for E).
std::string shown(Measure m, double v) {
  if (!std::isfinite(v)) return "-";
  if (m == Measure::E) return fmtg(v / 1e6) + " MPa";
  if (m == Measure::Nu) return fmtg(v, 3);
  return fmtg(v, 4) + "°";
}

}  // namespace

int reach_design_size(size_t free_parameters) {
  return std::max(8, 4 * static_cast<int>(free_parameters) + 4);
}

int ReachResult::reachable() const {
  return int(std::count_if(targets.begin(), targets.end(),
                           [](const TargetReach& t) { return t.verdict == Verdict::Reachable; }));
}
int ReachResult::conflicting() const {
  return int(std::count_if(targets.begin(), targets.end(),
                           [](const TargetReach& t) { return t.verdict == Verdict::Conflicting; }));
}
int ReachResult::outside() const {
  return int(std::count_if(targets.begin(), targets.end(),
                           [](const TargetReach& t) { return t.verdict == Verdict::Outside; }));
}

std::string reach_identity(const ParameterSpace& space, const Level& level,
                           const std::vector<ReachTarget>& targets, const ReachSettings& s,
                           double elastic_strain) {
  std::ostringstream id;
  id.precision(17);
  id << to_toml(space.base()) << "\nlevel=" << level.name << " " << level.sample.count << " "
     << level.elastic << "\nelastic_strain=" << elastic_strain;
  for (const FreeParameter& p : space.params())
    id << "\nfree=" << p.key << " " << p.lo << " " << p.hi << " " << p.log_scale;
  id << "\ndesign=" << (s.samples > 0 ? s.samples : reach_design_size(space.size())) << " "
     << s.seed << " " << s.dense_points;
  for (const ReachTarget& t : targets)
    id << "\ntarget=" << t.sigma3 << " " << measure_name(t.m) << " " << t.value << " " << t.weight;
  // FNV-1a 64: a short, stable name of all that.
  const std::string text = id.str();
  Fnv1a h;
  h.bytes(text.data(), text.size());
  return hex_digest(h.digest());
}

ReachResult run_reach_phase(Evaluation& ev, Levels& levels, const ParameterSpace& space,
                            const Objective& objective, const ReachSettings& s,
                            double elastic_strain, const Log& log) {
  const Level& L = levels.screen();
  const Tolerances& tol = objective.tolerances();
  const TargetTable& table = objective.target();
  ReachResult out;
  out.level = L.name;
  out.seed = s.seed;
  out.tolerances = tol;
  out.complete = true;
  std::vector<ReachTarget> targets = reach_targets(table, L.elastic);
  out.identity = reach_identity(space, L, targets, s, elastic_strain);
  out.design_size = s.samples > 0 ? s.samples : reach_design_size(space.size());
  for (const FreeParameter& p : space.params()) out.free_keys.push_back(p.key);
  const size_t d = space.size(), T = targets.size();

  log("phase reach: a %d-point maximin Latin hypercube over %zu parameters at the %s level "
      "(%zu targets)",
      out.design_size, d, L.name.c_str(), T);
  ev.enter_phase("reach", L.name);
  // A sample key (porosity) on a grid of a tenth of its range: every distinct value grows a
  // sample, which costs more than the tests on it.
  std::vector<std::vector<double>> design =
      space_filling_design(size_t(out.design_size), d, s.seed);
  for (auto& u : design)
    for (size_t k = 0; k < d; ++k)
      if (space.params()[k].key.rfind("sample.", 0) == 0) u[k] = std::round(u[k] * 10) / 10;
  // The reach measures one level: a sample that level cannot grow is reported, not run above.
  struct FallbackOff {
    Evaluation& e;
    bool was;
    ~FallbackOff() { e.level_fallback = was; }
  } fallback_off{ev, ev.level_fallback};
  ev.level_fallback = false;
  const int64_t runs0 = ev.runs(), replayed0 = ev.replayed();
  const size_t first_test = ev.tests().size();
  // In batches of two candidates per worker: a stop (Ctrl-C, the studio's Stop) keeps the
  // batches already done as whole candidates, at the cost of a short wait at each batch's
  // end.
  std::vector<Candidate> cands;
  const size_t batch = size_t(std::max(1, 2 * ev.workers()));
  for (size_t k = 0; k < design.size(); k += batch) {
    if (k > 0 && ev.out_of_time()) break;
    const std::vector<std::vector<double>> part(
        design.begin() + k, design.begin() + std::min(design.size(), k + batch));
    for (Candidate& c : ev.evaluate("reach", L, part)) cands.push_back(std::move(c));
  }
  if (cands.size() < design.size()) out.complete = false;
  out.runs = ev.runs() - runs0;
  out.replayed = ev.replayed() - replayed0;

  // The design's tests, by candidate and row.
  std::map<int64_t, size_t> index_of;
  for (size_t k = 0; k < cands.size(); ++k) index_of[cands[k].id] = k;
  std::vector<std::vector<const ReachTest*>> by_cand(
      cands.size(), std::vector<const ReachTest*>(table.rows.size()));
  const std::vector<TestRecord>& recs = ev.tests();
  out.tests.reserve(recs.size() - first_test);
  for (size_t i = first_test; i < recs.size(); ++i) {
    const TestRecord& r = recs[i];
    if (!index_of.count(r.candidate)) continue;
    ReachTest t;
    t.candidate = r.candidate;
    t.x = r.params;
    t.sigma3 = r.sigma3;
    t.ok = r.result.ok;
    t.error = r.result.error;
    t.source = r.source;
    if (r.source == "run" && !r.counted) out.complete = false;  // cut short by a stop
    if (t.ok) {
      const MacroParameters& m = r.result.summary.macro;
      t.e = m.young_modulus;
      t.nu = m.poisson_ratio;
      t.phi = m.peak_friction_deg;
      // A completed test without a dilatant regime has psi <= 0: 0 stands for it, as in
      // the objective.
      t.psi = std::isfinite(m.dilatancy_deg) ? m.dilatancy_deg : 0.0;
      if (L.elastic) t.phi = t.psi = kNan;
    }
    out.tests.push_back(std::move(t));
  }
  for (const ReachTest& t : out.tests)
    for (size_t row = 0; row < table.rows.size(); ++row)
      if (table.rows[row].sigma3 == t.sigma3) by_cand[index_of[t.candidate]][row] = &t;

  // The DEM points.
  std::vector<ReachPoint> dem(cands.size());
  for (size_t k = 0; k < cands.size(); ++k) {
    dem[k].u = cands[k].u;
    dem[k].candidate = cands[k].id;
    dem[k].value.assign(T, kNan);
    for (size_t j = 0; j < T; ++j)
      if (const ReachTest* t = by_cand[k][size_t(targets[j].row)])
        dem[k].value[j] = value_of(*t, targets[j].m);
  }
  // A surface per target, trusted where its leave-one-out error is within one tolerance.
  std::vector<ResponseSurface> surf(T);
  out.targets.resize(T);
  for (size_t j = 0; j < T; ++j) {
    std::vector<std::vector<double>> us;
    std::vector<double> ys;
    for (const ReachPoint& p : dem) {
      us.push_back(p.u);
      ys.push_back(to_fit(targets[j].m, p.value[j]));
    }
    surf[j] = ResponseSurface::fit(us, ys);
    TargetReach& tr = out.targets[j];
    tr.target = targets[j];
    tr.surrogate = surf[j].kind_name();
    if (surf[j].usable()) {
      tr.surrogate_loo = surf[j].loo_rms() / fit_tolerance(targets[j], tol);
      tr.surrogate_trusted = tr.surrogate_loo <= 1.0;
    }
  }
  std::vector<ReachPoint> all = dem;
  if (std::any_of(out.targets.begin(), out.targets.end(),
                  [](const TargetReach& t) { return t.surrogate_trusted; }))
    for (const std::vector<double>& u : halton_points(s.dense_points, d)) {
      ReachPoint p;
      p.u = u;
      p.value.assign(T, kNan);
      for (size_t j = 0; j < T; ++j)
        if (out.targets[j].surrogate_trusted)
          p.value[j] = from_fit(targets[j].m, surf[j].predict(u));
      all.push_back(std::move(p));
    }
  const ReachAnalysis a_dem = analyse_reach(targets, dem, tol);
  const ReachAnalysis a_all = analyse_reach(targets, all, tol);

  for (size_t j = 0; j < T; ++j) {
    TargetReach& tr = out.targets[j];
    if (a_dem.verdict[j] == Verdict::Reachable) {
      tr.verdict = Verdict::Reachable;
      tr.basis = "dem";
    } else if (a_all.verdict[j] == Verdict::Reachable) {
      tr.verdict = Verdict::Reachable;
      tr.basis = "surrogate";
    } else if (a_all.alone[j]) {
      tr.verdict = Verdict::Conflicting;
      tr.conflicts = a_all.conflicts[j];
      tr.basis = a_dem.alone[j] ? "dem" : "surrogate";
    } else {
      tr.verdict = Verdict::Outside;
      tr.basis = tr.surrogate_trusted ? "dem and surrogate"
                 : surf[j].usable()   ? "dem (surrogate not trusted: leave-one-out error " +
                                          fmtg(tr.surrogate_loo, 2) + " tolerances)"
                                    : "dem (no surrogate: too few completed tests)";
    }
    for (const ReachPoint& p : dem) {
      const double v = p.value[j];
      if (!std::isfinite(v)) continue;
      tr.dem_min = std::isfinite(tr.dem_min) ? std::min(tr.dem_min, v) : v;
      tr.dem_max = std::isfinite(tr.dem_max) ? std::max(tr.dem_max, v) : v;
    }
    // No point within the tolerance, but tests on both sides of the target: the measure
    // is continuous over the (connected) box, so some set between them gives it. Alone,
    // that is: too coarse a design to say more.
    if (tr.verdict == Verdict::Outside && tr.dem_min < targets[j].value &&
        targets[j].value < tr.dem_max) {
      tr.verdict = Verdict::Reachable;
      tr.basis = "dem: between attained values (alone; more --samples to judge it with the others)";
    }
    if (a_dem.nearest[j] >= 0) {
      const ReachPoint& p = dem[size_t(a_dem.nearest[j])];
      tr.nearest_dem = p.value[j];
      tr.nearest_dem_distance = reach_distance(targets[j], p.value[j], tol);
      tr.nearest_candidate = p.candidate;
      tr.nearest_dem_x = space.from_unit(p.u);
    }
    if (tr.surrogate_trusted) {
      for (size_t p = dem.size(); p < all.size(); ++p) {
        const double v = all[p].value[j];
        tr.sur_min = std::isfinite(tr.sur_min) ? std::min(tr.sur_min, v) : v;
        tr.sur_max = std::isfinite(tr.sur_max) ? std::max(tr.sur_max, v) : v;
      }
      double best = kInf;
      for (size_t p = dem.size(); p < all.size(); ++p) {
        const double z = reach_distance(targets[j], all[p].value[j], tol);
        if (z < best)
          best = z, tr.nearest_sur = all[p].value[j], tr.nearest_sur_x = space.from_unit(all[p].u);
      }
      tr.nearest_sur_distance = best;
    }
    if (a_all.compromise >= 0) {
      tr.compromise = all[size_t(a_all.compromise)].value[j];
      tr.compromise_distance = reach_distance(targets[j], tr.compromise, tol);
    }
  }
  if (a_all.compromise >= 0) {
    out.compromise_x = space.from_unit(all[size_t(a_all.compromise)].u);
    out.compromise_source = size_t(a_all.compromise) < dem.size() ? "dem" : "surrogate";
  }
  return out;
}

void log_reach(const ReachResult& r, const Log& log) {
  log("the reach's verdicts: %zu targets at the %s level over %d design points (%lld tests run, "
      "%lld "
      "replayed): %d reachable, %d conflicting, %d outside",
      r.targets.size(), r.level.c_str(), r.design_size, (long long)r.runs, (long long)r.replayed,
      r.reachable(), r.conflicting(), r.outside());
  for (const TargetReach& t : r.targets) {
    std::string with;
    for (int c : t.conflicts)
      with += (with.empty() ? " with " : ", ") + r.targets[c].target.label();
    log("  %-18s %-11s target %-10s attained %s..%s, nearest %s (%s)%s", t.target.label().c_str(),
        verdict_name(t.verdict), shown(t.target.m, t.target.value).c_str(),
        shown(t.target.m, t.dem_min).c_str(), shown(t.target.m, t.dem_max).c_str(),
        shown(t.target.m, t.nearest_dem).c_str(), t.basis.c_str(), with.c_str());
  }
}

}  // namespace triax::studies::calibration
