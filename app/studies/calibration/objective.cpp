#include "app/studies/calibration/objective.hpp"

#include <algorithm>
#include <cmath>

#include "app/formats/config_file.hpp"
#include "engine/error.hpp"

namespace triax::studies {

double normalised_term(Measure m, double sim, double target, const Tolerances& tol) {
  if (!std::isfinite(sim)) return std::numeric_limits<double>::quiet_NaN();
  switch (m) {
    case Measure::E:  // log form: linear in log kn (E ~ kn), = relative error near 0
      return sim > 0 ? std::log(sim / target) / tol.e_rel
                     : std::numeric_limits<double>::quiet_NaN();
    case Measure::Nu:
      return (sim / target - 1) / tol.nu_rel;
    case Measure::Phi:
      return (sim - target) / tol.phi_deg;
    case Measure::Psi:
      return (sim - target) / tol.psi_deg;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

namespace calibration {

double measure_of(const TestSummary& s, Measure m) {
  switch (m) {
    case Measure::E:
      return s.macro.young_modulus;
    case Measure::Nu:
      return s.macro.poisson_ratio;
    case Measure::Phi:
      return s.macro.peak_friction_deg;
    case Measure::Psi:
      return s.macro.dilatancy_deg;
  }
  return kNan;
}

double raw_error(Measure m, double sim, double target) {
  if (!std::isfinite(sim)) return kNan;
  if (m == Measure::E || m == Measure::Nu) return sim / target - 1;
  return sim - target;
}

std::vector<Measure> measures_at(bool elastic) {
  if (elastic) return {Measure::E, Measure::Nu};
  return {Measure::E, Measure::Nu, Measure::Phi, Measure::Psi};
}

const char* term_name(const ErrorTerm& t) {
  return t.curve >= 0 ? (t.curve == 0 ? "q-curve" : "epsv-curve") : measure_name(t.m);
}

Objective::Objective(const TargetTable& target, const TargetCurves* curves, double elastic_end,
                     double full_end, Tolerances tol)
    : target_(target), curves_(curves), tol_(tol) {
  for (size_t r = 0; r < target_.rows.size(); ++r) {
    const TargetRow& row = target_.rows[r];
    for (int m = 0; m < kMeasures; ++m)
      if (row.has(Measure(m)) && row.weight[m] > 0)
        terms_.push_back({int(r), Measure(m), row.weight[m]});
    const TargetCurve* tc = curves_ ? curves_->at(row.sigma3) : nullptr;
    // The shears' ends, with room for the last recorded point's round-off past them.
    for (int q = 0; tc && q < kCurveQuantities; ++q)
      if (tc->has(CurveQuantity(q)))
        terms_.push_back({int(r), Measure::E, 1.0, q,
                          tc->count(CurveQuantity(q), elastic_end * 1.001) >= 2,
                          tc->count(CurveQuantity(q), full_end * 1.001) >= 2});
  }
  if (terms_.empty())
    throw ConfigError(target_.origin + ": every target has weight 0: nothing to calibrate");
  need_strength_ = target_.has(Measure::Phi) || target_.has(Measure::Psi);
  // Curves measured past the elastic levels' strain need the full shear.
  if (curves_)
    for (const TargetCurve& tc : curves_->curves)
      if (tc.eps1.back() > elastic_end) need_strength_ = true;
}

bool Objective::counts(size_t s, const std::vector<Measure>& M, bool elastic) const {
  const ErrorTerm& t = terms_[s];
  if (t.curve < 0) return std::find(M.begin(), M.end(), t.m) != M.end();
  return elastic ? t.on_elastic : t.on_full;
}

double Objective::value(const Eigen::VectorXd& r, const std::vector<Measure>& M, bool elastic,
                        bool* ok) const {
  double sum = 0, w = 0;
  bool all = true;
  for (size_t s = 0; s < terms_.size(); ++s) {
    if (!counts(s, M, elastic)) continue;
    w += terms_[s].weight;
    if (std::isfinite(r[s]))
      sum += r[s] * r[s];
    else
      all = false;
  }
  if (ok) *ok = all && w > 0;
  return all && w > 0 ? sum / w : kInf;
}

std::array<double, kMeasures> Objective::test_errors(size_t row, const TestSummary& s,
                                                     bool elastic) const {
  std::array<double, kMeasures> e{kNan, kNan, kNan, kNan};
  const TargetRow& tr = target_.rows[row];
  for (int m = 0; m < kMeasures; ++m) {
    if (!tr.has(Measure(m))) continue;
    if (elastic && (Measure(m) == Measure::Phi || Measure(m) == Measure::Psi)) continue;
    e[m] = raw_error(Measure(m), measure_of(s, Measure(m)), tr.get(Measure(m)));
  }
  return e;
}

std::array<double, kCurveQuantities> Objective::curve_errors(
    size_t row, const std::vector<CurvePoint>& curve) const {
  std::array<double, kCurveQuantities> e{kNan, kNan};
  const TargetCurve* tc = curves_ ? curves_->at(target_.rows[row].sigma3) : nullptr;
  if (!tc || curve.empty()) return e;
  for (int q = 0; q < kCurveQuantities; ++q)
    if (tc->has(CurveQuantity(q))) e[q] = curve_misfit(*tc, CurveQuantity(q), curve);
  return e;
}

void Objective::score(Candidate& c, const std::vector<const TestRecord*>& per_row) const {
  const std::vector<Measure> M = measures_at(c.elastic);
  c.r = Eigen::VectorXd::Constant(terms_.size(), kNan);
  bool all_tests = true;
  for (size_t r = 0; r < target_.rows.size(); ++r) {
    const TestRecord* rec = r < per_row.size() ? per_row[r] : nullptr;
    if (!rec) {
      all_tests = false;
      continue;
    }
    if (!rec->result.ok) all_tests = false;
    const TargetRow& row = target_.rows[r];
    for (size_t s = 0; s < terms_.size(); ++s) {
      const ErrorTerm& t = terms_[s];
      if (t.row != int(r) || !counts(s, M, c.elastic)) continue;
      if (t.curve >= 0) {
        c.r[s] = rec->curve_error[t.curve] / tol_.curve_rel * std::sqrt(t.weight);
        continue;
      }
      double sim = measure_of(rec->result.summary, t.m);
      // A completed test without a dilatant regime has psi <= 0: 0 is its error's proxy.
      if (t.m == Measure::Psi && rec->result.ok && !std::isfinite(sim)) sim = 0;
      c.r[s] = normalised_term(t.m, sim, row.get(t.m), tol_) * std::sqrt(t.weight);
    }
    c.elapsed = std::max(c.elapsed, rec->elapsed);
  }
  bool ok = false;
  c.objective = value(c.r, M, c.elastic, &ok);
  c.ok = ok && all_tests;
  if (!c.ok) c.objective = kInf;
  c.max_term = 0;
  for (size_t s = 0; s < terms_.size(); ++s)
    if (std::isfinite(c.r[s]))
      c.max_term = std::max(c.max_term, std::abs(c.r[s]) / std::sqrt(terms_[s].weight));
}

}  // namespace calibration
}  // namespace triax::studies
