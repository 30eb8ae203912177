// The figures of `triax plot` and of the movies' side panels, composed of plots drawn
// with the studio's plot code (plot.hpp) on any Canvas:
//   curves       q-eps1 and epsv-eps1 (one panel each, sigma3 series overlaid) with the
//                Labenne lab and paper Table 3 references (as the studio's Plots panel)
//   mohr         Mohr circles at the peak, the envelope through the origin and its angle
//                (paper Fig. 14), beside the lab's and the paper's envelopes
//   macro        E, nu, phi, psi against sigma3 with the lab's and the paper's points (Fig. 13)
//   fabric       contact-normal rose and elevation, radius and normal-force histograms
//   sweep        a sweep's macro results against its swept key
//   calibration  a calibration directory: the objective against the candidate (best so far),
//                the paper's Fig. 11 at the result (E against kn, nu against alpha, phi
//                against beta and mu, from the sensitivity runs) and the verification's
//                q-eps1 / epsv-eps1 curves over the lab values; a bare calibration.csv:
//                its macro results and parameters against the evaluation
//   identifiability  a calibration directory's report.json: the singular values of its
//                targets' Jacobian at the result and each direction's parameter loadings
//   progress     one or more calibration directories: the best objective so far against
//                the wall time (candidates.csv), one line each
#pragma once
#include <optional>
#include <span>
#include <string>

#include "app/plots/canvas.hpp"
#include "app/plots/figure_data.hpp"
#include "app/plots/plot.hpp"

namespace triax::plots {

// A point on a run's curves (a movie frame's state: the snapshot's own eps1, q, epsv).
struct CurveMarker {
  double eps1 = 0, q = 0, epsv = 0;
};

struct CurvesOptions {
  bool stacked = false;  // q above epsv (a movie's side panel); else side by side
  bool references = true;
  std::optional<double> x_end;  // strain at the right end; default: the longest curve
  // One per run (may be shorter/empty): a marker and a cursor line at that state.
  std::span<const std::optional<CurveMarker>> markers;
};

// Every figure takes the colours of `theme` (render/theme.hpp; the page itself is the
// caller's: FigureContext::raster/svg with packed(theme.background)).
using render::kDarkTheme;
using render::Theme;
void draw_curves(Canvas& cv, const Rect& r, const SeriesData& s, const References& refs,
                 const Symbols& sym, const CurvesOptions& o = {}, const Theme& theme = kDarkTheme);
void draw_mohr(Canvas& cv, const Rect& r, const SeriesData& s, const References& refs,
               const Symbols& sym, const Theme& theme = kDarkTheme);
void draw_macro(Canvas& cv, const Rect& r, const SeriesData& s, const References& refs,
                const Symbols& sym, const Theme& theme = kDarkTheme);
void draw_fabric(Canvas& cv, const Rect& r, const SeriesData& s, const Symbols& sym,
                 const Theme& theme = kDarkTheme);
// The swept key: the first key column (a name with a '.', e.g. material.beta) whose values
// differ; another varying key, if any, makes one line per value. Throws FigureDataError
// when the table has no macro column or no varying key.
void draw_sweep(Canvas& cv, const Rect& r, const Table& t, const Symbols& sym,
                const Theme& theme = kDarkTheme);
void draw_calibration(Canvas& cv, const Rect& r, const Table& t, const Symbols& sym,
                      const Theme& theme = kDarkTheme);
void draw_calibration(Canvas& cv, const Rect& r, const CalibrationData& d, const References& refs,
                      const Symbols& sym, const Theme& theme = kDarkTheme);

// What a calibration's targets identify (report.json's "identifiability"): the singular
// values of the normalised residual Jacobian at the result and each direction's loadings
// on the free parameters (figures_identifiability.cpp).
struct IdentifiabilityData {
  std::string level;
  std::vector<std::string> names, verdicts;  // per free parameter
  std::vector<double> singular;              // largest first
  std::vector<bool> pinned;
  std::vector<std::vector<double>> loadings;  // per direction, per parameter
  double threshold = 0;                       // the singular value above which it is pinned
};
// DIR/report.json; throws FigureDataError when it has no (valid) identifiability.
IdentifiabilityData read_identifiability(const std::string& dir);
void draw_identifiability(Canvas& cv, const Rect& r, const IdentifiabilityData& d,
                          const Theme& theme = kDarkTheme);

// One calibration's candidates.csv and the name its line gets.
struct ProgressRun {
  std::string label;
  Table candidates;
};
// Throws FigureDataError when a table lacks elapsed_s or best_so_far.
void draw_progress(Canvas& cv, const Rect& r, const std::vector<ProgressRun>& runs,
                   const Symbols& sym, const Theme& theme = kDarkTheme);

// The azimuth rose of contact normals (directions: bins over 0-180 deg are mirrored).
// The first histogram is filled, the others outlined in their colours.
struct RoseSeries {
  const Histogram* histogram = nullptr;
  Color color = 0;
  std::string label;
};
void draw_rose(Canvas& cv, const Rect& r, std::span<const RoseSeries> series,
               const std::string& title, const PlotTheme& theme = {},
               Color rings = rgba(255, 255, 255, 40));

// Cells of a cols x rows grid inside r, `gap` pixels apart, row by row.
std::vector<Rect> grid_cells(const Rect& r, int cols, int rows, float gap);

}  // namespace triax::plots
