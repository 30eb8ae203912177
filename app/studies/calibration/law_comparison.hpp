// `triax calibrate --laws linear,hertz_mindlin`: the same calibration once per contact law,
// each in DIR/<law>/ with its share of the budget, then a comparison of their verification
// series against the same target (which law fits the lab better, and by how much). The
// free parameters are named once for both laws: the elastic pair maps onto each law's own
// (kn <-> young, alpha <-> poisson); mu, beta, eta are shared. DIR/calibrated.toml is the better
// law's, DIR/laws.json and DIR/laws.csv hold the comparison.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "app/studies/calibration/calibration.hpp"
#include "engine/material.hpp"

namespace triax::studies {

// "linear" / "hertz_mindlin" -> the law; throws ConfigError naming the value otherwise.
ContactLaw parse_contact_law(const std::string& name);
const char* contact_law_name(ContactLaw law);

// A free-parameter (or --bounds KEY=...) name as the other law knows it: kn / material.kn_pa
// <-> young / material.young_pa, alpha / material.alpha <-> poisson / material.poisson. Names
// that mean the same for both laws come back unchanged.
std::string free_name_for_law(const std::string& name, ContactLaw law);

// One law's line of the comparison: the verification's score (the calibration's own
// objective, normalised_term, over the verification series: the mean square of the terms;
// 1 = every term at its tolerance) and the report's worst absolute errors (NaN if none).
struct LawResult {
  ContactLaw law = ContactLaw::Linear;
  std::string dir;
  CalibrationOutcome outcome;
  double objective = 0;  // NaN when the law's calibration was not verified
  double worst_e_rel = 0, worst_nu_rel = 0, worst_phi_deg = 0, worst_psi_deg = 0;
  int64_t runs = 0;  // the law's DEM tests, earlier sessions (the journal) included
};

// The verification score of a finished calibration directory (its report.json); throws
// std::runtime_error when the report is missing or unreadable.
LawResult read_law_result(const std::string& dir, const Tolerances& tol = {});

// Runs run_calibration per law (budget split evenly, each in opt.out_dir/<law>), then writes
// the comparison. The outcome is the better law's, with runs summed over the laws.
CalibrationOutcome run_law_comparison(const TriaxConfig& base, const CalibrationTargets& target,
                                      const CalibrationOptions& opt,
                                      const std::vector<ContactLaw>& laws, Evaluator& evaluator);

}  // namespace triax::studies
