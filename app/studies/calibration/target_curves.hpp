// Laboratory curves as calibration targets (`triax calibrate --target-curves FILE`): the
// measured q(eps1) and epsv(eps1) of each test, beside or instead of the table's E, nu,
// phi, psi. CSV, one row per measured point, '#' lines are comments:
//   sigma3_kPa (required), axial_strain (required, eps1 as a fraction, rising within each
//   sigma3), deviator_kPa and/or volumetric_strain (a fraction, contraction positive, as
//   `triax run`'s curve.csv); other columns are ignored. An empty deviator_kPa or
//   volumetric_strain cell means "not measured at that point".
// Each (sigma3, quantity) is one error term: the RMS, over the measured points the DEM curve
// reaches, of the DEM value interpolated at the measured eps1 minus the measured value,
// divided by the measured curve's scale (the largest |q|, the range of epsv). A term of
// 0.10 is 10 % of that scale off on average.
#pragma once
#include <limits>
#include <string>
#include <vector>

#include "app/studies/calibration/target_table.hpp"
#include "engine/curve.hpp"

namespace triax::studies {

enum class CurveQuantity { Deviator = 0, Volumetric = 1 };
constexpr int kCurveQuantities = 2;
const char* curve_quantity_name(CurveQuantity c);    // "q", "epsv"
const char* curve_quantity_column(CurveQuantity c);  // "deviator_kPa", "volumetric_strain"

struct TargetCurve {
  double sigma3 = 0;  // Pa
  int first_line = 0;
  std::vector<double> eps1;
  // Per quantity, parallel to eps1 (Pa for q); NaN where that point has no value.
  std::vector<double> value[kCurveQuantities];
  // Points with a value (at eps1 <= up_to).
  int count(CurveQuantity c, double up_to = std::numeric_limits<double>::infinity()) const;
  bool has(CurveQuantity c) const { return count(c) >= 2; }
  // The scale the error is divided by: the largest |q|, or the range of epsv.
  double scale(CurveQuantity c) const;
};

struct TargetCurves {
  std::string origin;
  std::vector<TargetCurve> curves;  // by first appearance in the file
  const TargetCurve* at(double sigma3) const;
};

// Throws TargetError naming the file, line and column: a missing column, a cell that is
// not a number, sigma3 <= 0, eps1 < 0 or not rising within a sigma3, a quantity with fewer
// than two points at a sigma3 that has it, a scale of zero (a flat epsv).
TargetCurves parse_target_curves(const std::string& text, const std::string& origin);
TargetCurves load_target_curves(const std::string& path);

// The RMS misfit of a DEM curve against a measured one over the measured points with
// eps1 <= the DEM curve's last eps1, divided by the measured scale; `points` (if not null)
// gets how many points entered. NaN when fewer than two did.
double curve_misfit(const TargetCurve& target, CurveQuantity c, const std::vector<CurvePoint>& dem,
                    int* points = nullptr);

// Writes the curve as CSV (eps1, q_kpa, epsv: the names of `triax run`'s curve.csv; empty
// cells where a point lacks a quantity) for the figures. Throws std::runtime_error.
void write_target_curve(const std::string& path, const TargetCurve& c);

// Adds a row with no table target for every curve pressure the table lacks (in the curves'
// order), so that the calibration runs a test there.
void add_curve_pressures(TargetTable& table, const TargetCurves& curves);

}  // namespace triax::studies
