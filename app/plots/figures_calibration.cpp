// The figure of a calibration directory: the objective against the candidate, the
// sensitivity panels (paper Fig. 11) and the verification curves (figures.hpp).
#include "app/plots/figures.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app/plots/figure_parts.hpp"

namespace triax::plots {

using namespace figure_parts;

namespace {

// One scatter-and-line panel: points grouped (one colour per group), each group sorted by x.
void group_panel(
    Canvas& cv, const Rect& cell, const std::string& title, const std::string& x_label,
    const std::string& y_label,
    const std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>>& groups,
    bool legend, const Theme& th, const std::string& empty_note = "no completed test") {
  const Sizes sz(cv);
  Columns store;
  std::vector<PlotSeries> ser;
  std::vector<double> allx, ally;
  for (size_t g = 0; g < groups.size(); ++g) {
    auto pts = groups[g].second;
    std::sort(pts.begin(), pts.end());
    std::vector<double> xs, ys;
    for (auto& [a, b] : pts) {
      xs.push_back(a), ys.push_back(b);
      allx.push_back(a), ally.push_back(b);
    }
    ser.push_back(series(groups[g].first, store.add(std::move(xs)), store.add(std::move(ys)),
                         palette_color(th, static_cast<int>(g)), SeriesStyle::LineMarkers,
                         MarkerShape::Circle, sz.line(1.5f), sz.line(3.5f)));
  }
  PlotOptions o;
  o.title = allx.empty() ? title + " (" + empty_note + ")" : title;
  o.x_label = x_label;
  o.y_label = y_label;
  o.x_include_zero = o.y_include_zero = false;
  o.legend = legend && groups.size() > 1 && !allx.empty();
  if (!allx.empty()) {
    o.x_range = padded(data_range(allx, false), 0.08);
    o.y_range = padded(data_range(ally, false), 0.12);
  }
  draw_plot(cv, cell, o, ser, nullptr, plot_theme(th));
}

}  // namespace

void draw_calibration(Canvas& cv, const Rect& r, const CalibrationData& d, const References& refs,
                      const Symbols& sym, const Theme& th) {
  const float lh = cv.line_height();
  cv.text({r.x0 + 4, r.y0}, packed(th.text),
          "calibration " + d.dir + ": " + std::to_string(d.evaluations.rows.size()) + " DEM tests" +
              (d.candidates ? ", " + std::to_string(d.candidates->rows.size()) + " candidates"
                            : std::string()));
  // Three rows: the search and Fig. 11's first two panels; Fig. 11's other two and psi;
  // the verification's curves.
  const Rect body{r.x0, r.y0 + lh * 1.5f, r.x1, r.y1};
  const float row_h = (body.height() - 2 * lh) / 3;
  const Rect top{body.x0, body.y0, body.x1, body.y0 + 2 * row_h + lh};
  const Rect bottom{body.x0, top.y1 + lh, body.x1, body.y1};
  // Which keys were free: the sensitivity runs' or the candidates' columns.
  auto free_key = [&](const char* key) {
    return (d.sensitivity && d.sensitivity->column(key) >= 0) ||
           (d.candidates && d.candidates->column(key) >= 0);
  };
  // With the sample's porosity free, two more panels (E and psi against it): a 4 x 2 grid.
  const bool porosity = free_key("sample.porosity");
  const auto cells = grid_cells(top, porosity ? 4 : 3, 2, lh);

  // 1. The objective of every candidate (log10) and the best so far.
  {
    std::vector<std::pair<double, double>> all, best;
    std::string best_label = "best so far";
    if (d.candidates) {
      const Table& c = *d.candidates;
      const auto id = c.numbers(c.column("candidate"));
      // The full sample's best when the table has it (what the calibration returns).
      const int cf = c.column("best_full_so_far");
      const int co = c.column("objective"), cb = cf >= 0 ? cf : c.column("best_so_far");
      if (cf >= 0) best_label = "best on the full sample";
      const auto obj = co >= 0 ? c.numbers(co) : std::vector<double>{};
      const auto bst = cb >= 0 ? c.numbers(cb) : std::vector<double>{};
      for (size_t i = 0; i < id.size(); ++i) {
        if (i < obj.size() && obj[i] > 0 && std::isfinite(obj[i]))
          all.push_back({id[i], std::log10(obj[i])});
        if (i < bst.size() && bst[i] > 0 && std::isfinite(bst[i]))
          best.push_back({id[i], std::log10(bst[i])});
      }
    }
    group_panel(cv, cells[0], "error against candidate", "candidate",
                "log10 objective (0: at tolerance)", {{"candidate", all}, {best_label, best}}, true,
                th);
  }
  // 2-6. The paper's Fig. 11 at the result: one parameter moved alone (the sensitivity runs,
  // moved_key = that key, plus the centre), one line per sigma3.
  struct Fig11 {
    const char* key;
    const char* measure;
    std::string title, x_label, y_label;
    double y_scale;
  };
  // Hertz-Mindlin calibrations move the grains' E and nu where the linear law moves kn, alpha.
  const bool hertz = !free_key("material.kn_pa") && free_key("material.young_pa");
  const Fig11 stiffness =
      hertz ? Fig11{"material.young_pa", "young_modulus_MPa", "E against grain E",
                    "grain E [Pa]",      "E [MPa]",           1}
            : Fig11{"material.kn_pa", "young_modulus_MPa", "E against kn", "kn [Pa]", "E [MPa]", 1};
  const Fig11 ratio =
      hertz ? Fig11{"material.poisson",  "poisson_ratio",   sym.nu() + " against grain " + sym.nu(),
                    "grain " + sym.nu(), sym.nu() + " [-]", 1}
            : Fig11{"material.alpha",
                    "poisson_ratio",
                    sym.nu() + " against " + (sym.greek ? "α" : "alpha"),
                    sym.greek ? "α = ks/kn" : "alpha = ks/kn",
                    sym.nu() + " [-]",
                    1};
  std::vector<Fig11> panels = {
      stiffness,
      ratio,
      {"material.beta", "peak_friction_angle_deg",
       sym.phi() + " against " + (sym.greek ? "β" : "beta"), sym.greek ? "β" : "beta",
       sym.phi() + " [deg]", 1},
      {"material.mu_deg", "peak_friction_angle_deg",
       sym.phi() + " against " + (sym.greek ? "μ" : "mu"),
       (sym.greek ? "μ" : "mu") + std::string(" [deg]"), sym.phi() + " [deg]", 1},
      {"material.eta", "dilatancy_angle_deg", sym.psi() + " against " + (sym.greek ? "η" : "eta"),
       sym.greek ? "η" : "eta", sym.psi() + " [deg]", 1}};
  if (porosity) {  // the density: E and the dilatancy move most with it
    panels.push_back(
        {"sample.porosity", "young_modulus_MPa", "E against porosity", "porosity", "E [MPa]", 1});
    panels.push_back({"sample.porosity", "dilatancy_angle_deg", sym.psi() + " against porosity",
                      "porosity", sym.psi() + " [deg]", 1});
  }
  for (size_t k = 0; k < panels.size(); ++k) {
    const Fig11& f = panels[k];
    std::map<double, std::vector<std::pair<double, double>>> by_sigma3;
    if (d.sensitivity) {
      const Table& t = *d.sensitivity;
      const int cm = t.column("moved_key"), cx = t.column(f.key), cy = t.column(f.measure),
                cs = t.column("sigma3_kPa"), cc = t.column("completed");
      if (cm >= 0 && cx >= 0 && cy >= 0 && cs >= 0) {
        const auto x = t.numbers(cx), y = t.numbers(cy), s3 = t.numbers(cs);
        const auto done = cc >= 0 ? t.numbers(cc) : std::vector<double>(x.size(), 1.0);
        for (size_t i = 0; i < t.rows.size(); ++i) {
          const std::string& moved = t.rows[i].size() > size_t(cm) ? t.rows[i][cm] : "";
          if (!(moved.empty() || moved == f.key) || !(done[i] > 0)) continue;
          if (std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(s3[i]))
            by_sigma3[s3[i]].push_back({x[i], y[i] * f.y_scale});
        }
      }
    }
    std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>> groups;
    for (auto& [s3, pts] : by_sigma3)
      groups.push_back({sym.sigma3() + fmt(" = %.0f kPa", s3), std::move(pts)});
    group_panel(cv, cells[k + 1], f.title, f.x_label, f.y_label, groups, true, th,
                d.sensitivity ? "no completed test" : "no sensitivity runs");
  }
  // 7. The verification series over the lab values (the studio's reference lines).
  if (!d.verification.runs.empty()) {
    // Over the calibration's own target: the Labenne references only for the Labenne table.
    References over = refs;
    if (!d.target_is_labenne()) {
      over.paper = ReferenceSet{};
      over.lab = d.target_rows ? *d.target_rows : ReferenceSet{};
      over.lab.name = "target " + std::filesystem::path(d.target).filename().string();
    }
    draw_curves(cv, bottom, d.verification, over, sym, {}, th);
  } else {
    cv.text({bottom.x0 + 4, bottom.y0 + lh}, packed(th.muted_text),
            "no verification series (the calibration was stopped before it)");
  }
}

}  // namespace triax::plots
