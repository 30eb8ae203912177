// What `triax plot` and `triax render --with-plots` read to draw figures: a run
// (DIR/results.h5), a series (DIR/envelope.json + DIR/sigma3_<P>kPa/results.h5), a sweep
// (DIR/sweep.csv: one row per test with its keys and E, nu, phi, psi, q_peak columns) or a
// calibration (DIR/calibration.csv: one row per evaluation). Errors name the file.
#pragma once
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/plots/reference_data.hpp"
#include "engine/curve.hpp"
#include "engine/fabric.hpp"
#include "engine/macro.hpp"

namespace triax::plots {

class FigureDataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunData {
  std::string label;  // "σ3 = 100 kPa" style, or the directory name
  std::string path;   // results.h5
  double sigma3 = 0;  // Pa (nominal, from the summary or the config)
  std::vector<CurvePoint> curve;
  MacroParameters macro;  // the summary's, else extracted from the curve
  std::optional<Fabric> fabric_final, fabric_isotropic;
  // A measured curve to draw over this one (a calibration's target curve at this sigma3):
  // eps1, q (Pa) and epsv, NaN where a point lacks the quantity. Empty: none.
  struct Measured {
    std::vector<double> eps1, q, epsv;
  } measured;
};

struct SeriesData {
  std::vector<RunData> runs;                       // by rising sigma3
  double envelope_phi_deg = MacroParameters::nan;  // envelope.json (else fitted here)
};

// A CSV table (sweep.csv, calibration.csv); cells as text, numbers parsed on demand.
struct Table {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const;  // exact, case-insensitive; -1 if absent
  // The first column whose name is one of `names` (case-insensitive); -1 if none.
  int column_of(std::initializer_list<const char*> names) const;
  std::vector<double> numbers(int col) const;  // NaN where a cell is not a number
};

// A calibration directory (`triax calibrate --out DIR`): every DEM test, the candidates'
// objectives, the sensitivity runs around the result (paper Fig. 11) and the verification
// series' curves. Only calibration.csv is required; the others are empty when absent.
struct CalibrationData {
  std::string dir;
  Table evaluations;                 // calibration.csv
  std::optional<Table> candidates;   // candidates.csv
  std::optional<Table> sensitivity;  // figures/sensitivity.csv
  SeriesData verification;           // verification/sigma3_<P>kPa/curve.csv, by rising sigma3
  // The calibration's target file (report.json) and its rows where it has every column of a
  // reference table; a target other than the Labenne table replaces the lab references.
  std::string target;
  std::optional<ReferenceSet> target_rows;
  // No target recorded counts as the Labenne table (the calibration's default).
  bool target_is_labenne() const;
};

enum class PathKind { Run, Series, Sweep, Calibration };
// What PATH holds (a results.h5 file counts as a run); nullopt: none of these.
std::optional<PathKind> detect_path_kind(const std::string& path);
const char* path_kind_name(PathKind k);

RunData read_run(const std::string& path);  // DIR or DIR/results.h5
SeriesData read_series(const std::string& dir);
Table read_table(const std::string& csv_path);
CalibrationData read_calibration(const std::string& dir);
SeriesData as_series(RunData run);  // one run drawn as a series of one

// The Labenne lab and paper Table 3 rows from assets/reference/ (searched from the
// executable's and the working directory's trees); empty sets when not found.
struct References {
  ReferenceSet lab, paper;
};
References load_references(const std::string& assets_dir = "");

// The text forms of symbols: Greek where the font has it, else ASCII names.
struct Symbols {
  bool greek = true;
  std::string eps1() const { return greek ? "ε1" : "eps1"; }
  std::string epsv() const { return greek ? "εv" : "eps_v"; }
  std::string sigma3() const { return greek ? "σ3" : "sigma3"; }
  std::string sigma() const { return greek ? "σ" : "sigma"; }
  std::string tau() const { return greek ? "τ" : "tau"; }
  std::string phi() const { return greek ? "φ" : "phi"; }
  std::string psi() const { return greek ? "ψ" : "psi"; }
  std::string nu() const { return greek ? "ν" : "nu"; }
  std::string deg() const { return greek ? "°" : " deg"; }
};

}  // namespace triax::plots
