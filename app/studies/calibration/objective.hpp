// The calibration's objective: each target (a measure at a table row, or a measured curve's
// quantity at its pressure) is one error term, normalised by its tolerance (1 = exactly at
// the tolerance) and weighted; the objective of a candidate is the weighted mean square of
// the terms its level measures. The elastic levels shear to 1 %: E, nu and the curve terms
// whose measured points they reach; the full levels: every term.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <vector>

#include "app/studies/calibration/candidate.hpp"
#include "app/studies/calibration/target_curves.hpp"
#include "app/studies/calibration/target_table.hpp"
#include "engine/curve.hpp"
#include "engine/triaxial_test.hpp"

namespace triax::studies {

// Acceptance tolerances the error terms are scaled by (10 % on E and nu, 1 degree on phi
// and psi; a curve's RMS misfit 10 % of its measured scale).
struct Tolerances {
  double e_rel = 0.10, nu_rel = 0.10, phi_deg = 1.0, psi_deg = 1.0, curve_rel = 0.10;
};

// One normalised error term (1 = exactly at the tolerance): E as ln(sim/lab) / tol (the
// relative error near 0, linear in ln kn), nu relative, phi and psi in degrees. NaN when
// `sim` is not finite (or E <= 0).
double normalised_term(Measure m, double sim, double target, const Tolerances& tol = {});

namespace calibration {

double measure_of(const TestSummary& s, Measure m);
// Raw error: relative for E and nu (sim/lab - 1), degrees for the angles (sim - lab).
double raw_error(Measure m, double sim, double target);
// What a level measures: E and nu at the elastic levels, all four at the full-strain ones.
std::vector<Measure> measures_at(bool elastic);

// One error term: a measure at a target row, or (curve >= 0) a target curve's quantity there.
struct ErrorTerm {
  int row = 0;
  Measure m = Measure::E;
  double weight = 1;
  int curve = -1;  // CurveQuantity
  // A curve term counts at the levels whose shear reaches two of its measured points.
  bool on_elastic = true, on_full = true;
};
const char* term_name(const ErrorTerm& t);  // E, nu, phi, psi, q-curve, epsv-curve

class Objective {
 public:
  // `target` holds the curves' pressures already (add_curve_pressures); `curves` may be
  // null. `elastic_end` / `full_end`: the axial strains the two kinds of level shear to.
  // A curve point counts up to 1.001 times them (the last recorded point's round-off).
  // Throws ConfigError when no term has a weight.
  Objective(const TargetTable& target, const TargetCurves* curves, double elastic_end,
            double full_end, Tolerances tol = {});

  const std::vector<ErrorTerm>& terms() const { return terms_; }
  size_t size() const { return terms_.size(); }
  const TargetTable& target() const { return target_; }
  const TargetCurves* curves() const { return curves_; }
  const Tolerances& tolerances() const { return tol_; }
  // phi or psi targeted, or a curve measured past the elastic strain: the full shear decides.
  bool need_strength() const { return need_strength_; }

  // Whether term s is a term of the measures M at a level (elastic or not).
  bool counts(size_t s, const std::vector<Measure>& M, bool elastic) const;
  // The weighted mean square of the counted terms; inf (and *ok false) if one is missing.
  double value(const Eigen::VectorXd& r, const std::vector<Measure>& M, bool elastic,
               bool* ok) const;

  // One test's raw errors against target row `row` (NaN where not targeted, and for phi and
  // psi at an elastic level).
  std::array<double, kMeasures> test_errors(size_t row, const TestSummary& s, bool elastic) const;
  // One test's curve misfits against the row's target curve (NaN where none, or no curve).
  std::array<double, kCurveQuantities> curve_errors(size_t row,
                                                    const std::vector<CurvePoint>& curve) const;
  // c.r, c.objective, c.ok, c.max_term and c.elapsed from the candidate's test at each
  // target row (null: not run); c.elastic says which terms count.
  void score(Candidate& c, const std::vector<const TestRecord*>& per_row) const;

 private:
  TargetTable target_;
  const TargetCurves* curves_;
  Tolerances tol_;
  std::vector<ErrorTerm> terms_;
  bool need_strength_ = false;
};

}  // namespace calibration
}  // namespace triax::studies
