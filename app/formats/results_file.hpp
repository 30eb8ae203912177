// results.h5: the HDF5 file a triaxial run writes and the renderer/studio replay.
// Layout (documented in app/formats/README-results.md):
//   /config            attribute "toml" (text) + one attribute per key
//   /curve             extendable compound table of CurvePoint rows, appended and
//                      flushed as the run goes (a killed run keeps its curve)
//   /summary           attributes (sigma3_kpa, young_modulus_mpa, ...)
//   /fabric/<when>/... histograms ("isotropic", "final")
//   /snapshots/NNNNNN  groups: positions, radii, orientations (w,x,y,z), velocities,
//                      angular_velocities, contacts (a, b, normal, fn, ft, moment,
//                      rolling_ratio, sliding), walls; attributes step, time, stage, ...
// All HDF5 errors are turned into ResultsError with the file name.
#pragma once
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/curve.hpp"
#include "engine/fabric.hpp"
#include "engine/macro.hpp"
#include "engine/snapshot.hpp"
#include "engine/triaxial_config.hpp"
#include "engine/triaxial_test.hpp"

namespace triax {

class ResultsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ResultsWriter {
 public:
  // Creates (truncates) the file and stores the config.
  ResultsWriter(const std::string& path, const TriaxConfig& cfg);
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  void append_curve(const CurvePoint& p);  // one row, flushed to disk
  void write_snapshot(const Snapshot& s);  // next /snapshots/NNNNNN
  void write_fabric(const std::string& when, const Fabric& f);
  void write_summary(const TestSummary& s);
  void flush();
  const std::string& path() const;
  size_t snapshot_count() const;  // snapshots written so far (a checkpoint records it)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class ResultsReader {
 public:
  explicit ResultsReader(const std::string& path);  // throws ResultsError
  ~ResultsReader();
  ResultsReader(const ResultsReader&) = delete;
  ResultsReader& operator=(const ResultsReader&) = delete;

  std::string config_toml() const;
  TriaxConfig config() const;  // config_toml() parsed back; throws ResultsError
  std::vector<CurvePoint> curve() const;
  std::optional<TestSummary> summary() const;
  size_t snapshot_count() const;
  Snapshot snapshot(size_t k) const;  // k in [0, snapshot_count())
  std::optional<Fabric> fabric(const std::string& when) const;
  // Reads every dataset (Fletcher-32) and checks every group's attribute digest; throws
  // ResultsError naming the first damaged one. Replays and renders call it first, so a
  // damaged file is refused whole rather than drawn in part.
  void verify() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// curve.csv: one header line, then one row per CurvePoint (kPa for stresses).
void write_curve_csv(const std::string& path, const std::vector<CurvePoint>& curve);
// summary.json with sigma3_kpa, young_modulus_mpa, poisson_ratio, peak_friction_angle_deg,
// dilatancy_angle_deg, peak_deviator_kpa, axial_strain_at_peak, initial_porosity,
// particles, steps, wall_seconds (+ status, secant modulus, characteristic state).
std::string summary_json(const TestSummary& s);
// envelope.json of a series: the Coulomb envelope and every test's summary object.
std::string envelope_json(const CoulombEnvelope& e, double wall_seconds,
                          const std::vector<TestSummary>& tests);
void write_text_file(const std::string& path, const std::string& text);  // throws ResultsError

}  // namespace triax
