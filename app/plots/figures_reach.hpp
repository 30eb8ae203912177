// The figure of a reach (`triax reach --out DIR`, or a calibration's first phase): what the
// design's DEM tests attained, (E, nu) per sigma3 and (phi, psi) over all pressures, with
// the target points and their tolerance boxes drawn over them, each panel titled with its
// targets' verdicts; below, one line per target (verdict, nearest attained value, what the
// verdict rests on). Read from DIR/reach.json and DIR/reach.csv.
#pragma once
#include <string>
#include <vector>

#include "app/plots/canvas.hpp"
#include "app/plots/figure_data.hpp"
#include "render/theme.hpp"

namespace triax::plots {

struct ReachData {
  struct Target {
    std::string label, measure, verdict, basis;  // measure: E, nu, phi, psi
    double sigma3_kpa = 0, value = 0;            // value in the table's units (MPa for E)
    double nearest = 0;                          // the nearest DEM value (NaN: none)
    std::vector<std::string> conflicts;
  };
  std::string dir, level;
  int design_size = 0;
  bool complete = false;
  std::vector<Target> targets;
  Table tests;            // reach.csv
  bool strength() const;  // phi or psi among the targets
};

// Throws FigureDataError naming the file when reach.json or reach.csv is missing or bad.
ReachData read_reach(const std::string& dir);
void draw_reach(Canvas& cv, const Rect& r, const ReachData& d, const Symbols& sym,
                const render::Theme& theme = render::kDarkTheme);
// The figure of DIR as `out` (.svg or .png; "": DIR/figures/reach.svg), width x height;
// returns its path. Throws FigureDataError (reading) or std::runtime_error (writing).
std::string write_reach_figure(const std::string& dir, const std::string& out = "",
                               int width = 1600, int height = 1000,
                               const render::Theme& theme = render::kDarkTheme);

}  // namespace triax::plots
