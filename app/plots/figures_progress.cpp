// The progress of one or more calibrations on one figure: the best objective so far
// against the calibration's wall time (candidates.csv: elapsed_s, best_full_so_far, or
// best_so_far in tables written before it), one line per
// folder, so that two strategies on the same targets compare at a glance.
#include <cmath>
#include <string>
#include <vector>

#include "app/plots/figure_parts.hpp"
#include "app/plots/figures.hpp"

namespace triax::plots {

using namespace figure_parts;

void draw_progress(Canvas& cv, const Rect& r, const std::vector<ProgressRun>& runs, const Symbols&,
                   const Theme& th) {
  const Sizes sz(cv);
  Columns store;
  std::vector<PlotSeries> ser;
  std::vector<double> allx, ally;
  std::string skipped;
  for (size_t i = 0; i < runs.size(); ++i) {
    const Table& t = runs[i].candidates;
    // The full sample's best (what the calibration returns if stopped then). Tables written
    // before that column: the objectives of the rows at the full level, or without any the
    // best at any level.
    const int cf = t.column("best_full_so_far"), cl = t.column("level"), co = t.column("objective");
    const int ce = t.column("elapsed_s"), cb = cf >= 0 ? cf : t.column("best_so_far");
    if (ce < 0 || cb < 0)
      throw FigureDataError(runs[i].label + ": candidates.csv has no elapsed_s or best_so_far");
    const std::vector<double> el = t.numbers(ce);
    std::vector<double> best = t.numbers(cb);
    if (cf < 0 && cl >= 0 && co >= 0) {
      std::vector<double> full = t.numbers(co);
      bool any = false;
      for (size_t k = 0; k < full.size(); ++k) {
        const bool at_full =
            k < t.rows.size() && size_t(cl) < t.rows[k].size() && t.rows[k][size_t(cl)] == "full";
        if (!at_full) full[k] = NAN;
        any = any || (at_full && std::isfinite(full[k]));
      }
      if (any) best = full;
    }
    // Rows come in the order the candidates finished; the line is the running minimum.
    std::vector<double> xs, ys;
    double low = INFINITY;
    for (size_t k = 0; k < el.size() && k < best.size(); ++k) {
      if (!(best[k] > 0) || !std::isfinite(best[k]) || !std::isfinite(el[k])) continue;
      if (best[k] >= low) continue;
      low = best[k];
      xs.push_back(el[k] / 60);
      ys.push_back(std::log10(low));
    }
    if (xs.empty()) {
      skipped += " " + runs[i].label;
      continue;
    }
    // Held to the last candidate's time: where the search stopped.
    double last = 0;
    for (double e : el)
      if (std::isfinite(e)) last = std::max(last, e / 60);
    if (last > xs.back()) {
      xs.push_back(last);
      ys.push_back(ys.back());
    }
    allx.insert(allx.end(), xs.begin(), xs.end());
    ally.insert(ally.end(), ys.begin(), ys.end());
    char final_value[64];
    std::snprintf(final_value, sizeof final_value, " (%.3g at %.1f min)", low, last);
    ser.push_back(series(runs[i].label + final_value, store.add(std::move(xs)),
                         store.add(std::move(ys)), palette_color(th, int(i)),
                         SeriesStyle::LineMarkers, MarkerShape::Circle, sz.line(2.0f),
                         sz.line(3.5f)));
  }
  PlotOptions o;
  o.title = "best full-sample objective so far against wall time";
  if (!skipped.empty()) o.title += " (no completed candidate:" + skipped + ")";
  o.x_label = "calibration wall time [min]";
  o.y_label = "log10 best objective (0: at tolerance)";
  o.y_include_zero = false;
  if (!allx.empty()) {
    o.x_range = padded(data_range(allx, true), 0.04);
    o.y_range = padded(data_range(ally, false), 0.1);
  }
  draw_plot(cv, r, o, ser, nullptr, plot_theme(th));
}

}  // namespace triax::plots
