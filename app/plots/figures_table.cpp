// The figures of a table of results: a sweep's macro results against its swept key, and a
// bare calibration.csv against the evaluation (figures.hpp).
#include "app/plots/figures.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "app/plots/figure_parts.hpp"

namespace triax::plots {

using namespace figure_parts;

namespace {

struct MacroColumn {
  std::string title, y_label;
  int col;
  double scale;
};

// The macro columns of a sweep or calibration table, with units made explicit.
std::vector<MacroColumn> macro_columns(const Table& t, const Symbols& sym) {
  std::vector<MacroColumn> out;
  auto add = [&](std::initializer_list<const char*> names, std::string title, std::string unit,
                 double big, double big_scale) {
    const int c = t.column_of(names);
    if (c < 0) return;
    const std::string name = t.header[c];
    double scale = 1;
    // A name without a unit suffix in SI (Pa): shown in the engineering unit.
    const auto v = t.numbers(c);
    double m = 0;
    for (double x : v)
      if (std::isfinite(x)) m = std::max(m, std::abs(x));
    if (big > 0 && m > big) scale = big_scale;
    out.push_back({title, title.substr(0, title.find(' ')) + " [" + unit + "]", c, scale});
    out.back().y_label = name + " [" + unit + "]";
  };
  add({"E", "E_mpa", "young_modulus_mpa", "young_mpa", "E_MPa"}, "E", "MPa", 1e5, 1e-6);
  add({"nu", "poisson", "poisson_ratio", "nu_"}, sym.nu(), "-", 0, 1);
  add({"phi", "phi_deg", "peak_friction_angle_deg", "phi_peak_deg"}, sym.phi(), "deg", 0, 1);
  add({"psi", "psi_deg", "dilatancy_angle_deg"}, sym.psi(), "deg", 0, 1);
  add({"q_peak", "q_peak_kpa", "peak_deviator_kpa", "q_peak_kPa"}, "q_peak", "kPa", 1e4, 1e-3);
  return out;
}

void draw_columns_against(Canvas& cv, const Rect& r, const Table& t,
                          std::vector<MacroColumn> panels, const std::vector<double>& x,
                          const std::string& x_label, const std::vector<int>& group,
                          const std::vector<std::string>& group_names, const std::string& title,
                          const Theme& th) {
  const Sizes sz(cv);
  const int n = static_cast<int>(panels.size());
  const int cols = n <= 1 ? 1 : n <= 4 ? 2 : 3;
  const int rows = (n + cols - 1) / cols;
  const float lh = cv.line_height();
  cv.text({r.x0 + 4, r.y0}, packed(th.text), title);
  const auto cells = grid_cells({r.x0, r.y0 + lh * 1.5f, r.x1, r.y1}, cols, rows, lh);
  const int groups = group_names.empty() ? 1 : static_cast<int>(group_names.size());
  for (int k = 0; k < n; ++k) {
    Columns store;
    std::vector<PlotSeries> ser;
    const auto y = t.numbers(panels[k].col);
    for (int g = 0; g < groups; ++g) {
      std::vector<std::pair<double, double>> pts;
      for (size_t i = 0; i < x.size() && i < y.size(); ++i)
        if ((group.empty() || group[i] == g) && std::isfinite(x[i]) && std::isfinite(y[i]))
          pts.push_back({x[i], y[i] * panels[k].scale});
      std::sort(pts.begin(), pts.end());
      std::vector<double> xs, ys;
      for (auto& [a, b] : pts) {
        xs.push_back(a);
        ys.push_back(b);
      }
      ser.push_back(series(group_names.empty() ? "" : group_names[g], store.add(std::move(xs)),
                           store.add(std::move(ys)), palette_color(th, g), SeriesStyle::LineMarkers,
                           MarkerShape::Circle, sz.line(2.0f), sz.line(4.5f)));
    }
    PlotOptions o;
    o.title = panels[k].title + " against " + x_label;
    o.x_label = x_label;
    o.y_label = panels[k].y_label;
    o.x_include_zero = false;
    o.y_include_zero = false;
    o.legend = k == 0 && groups > 1;
    std::vector<double> all;
    for (const auto& se : ser) all.insert(all.end(), se.ys.begin(), se.ys.end());
    o.y_range = padded(data_range(all, false), 0.1);
    std::vector<double> allx;
    for (const auto& se : ser) allx.insert(allx.end(), se.xs.begin(), se.xs.end());
    o.x_range = padded(data_range(allx, false), 0.05);
    draw_plot(cv, cells[k], o, ser, nullptr, plot_theme(th));
  }
}

}  // namespace

void draw_sweep(Canvas& cv, const Rect& r, const Table& t, const Symbols& sym, const Theme& th) {
  auto panels = macro_columns(t, sym);
  if (panels.empty())
    throw FigureDataError(t.path + ": no macro column (E, nu, phi, psi, q_peak) in the header");
  // Key columns: names with a '.', numeric, with more than one value.
  std::vector<int> varying;
  for (size_t c = 0; c < t.header.size(); ++c) {
    if (t.header[c].find('.') == std::string::npos) continue;
    const auto v = t.numbers(static_cast<int>(c));
    std::set<double> distinct;
    for (double x : v)
      if (std::isfinite(x)) distinct.insert(x);
    if (distinct.size() > 1) varying.push_back(static_cast<int>(c));
  }
  if (varying.empty())
    throw FigureDataError(t.path +
                          ": no swept key (a numeric section.key column with several values)");
  // Along x the key with the most distinct values; a second one groups the lines.
  auto distinct_count = [&](int c) {
    std::set<double> d;
    for (double x : t.numbers(c))
      if (std::isfinite(x)) d.insert(x);
    return d.size();
  };
  std::stable_sort(varying.begin(), varying.end(),
                   [&](int a, int b) { return distinct_count(a) > distinct_count(b); });
  const int kx = varying[0];
  std::vector<int> group;
  std::vector<std::string> names;
  if (varying.size() > 1) {
    const int kg = varying[1];
    const auto g = t.numbers(kg);
    std::map<double, int> ids;
    for (double v : g)
      if (std::isfinite(v)) ids.emplace(v, 0);
    int id = 0;
    for (auto& [v, i] : ids) {
      i = id++;
      char b[96];
      std::snprintf(b, sizeof b, "%s = %g", t.header[kg].c_str(), v);
      names.push_back(b);
    }
    for (double v : g) group.push_back(std::isfinite(v) ? ids[v] : -1);
  }
  draw_columns_against(cv, r, t, panels, t.numbers(kx), t.header[kx], group, names,
                       "sweep " + t.path + ": " + std::to_string(t.rows.size()) + " rows", th);
}

void draw_calibration(Canvas& cv, const Rect& r, const Table& t, const Symbols& sym,
                      const Theme& th) {
  std::vector<MacroColumn> panels;
  for (size_t c = 0; c < t.header.size(); ++c) {
    const std::string h = t.header[c];
    std::string l = h;
    for (char& ch : l) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    const auto v = t.numbers(static_cast<int>(c));
    const bool numeric = std::any_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    if (numeric &&
        (l.find("error") != std::string::npos || l.find("objective") != std::string::npos ||
         l.find("loss") != std::string::npos || l.find("misfit") != std::string::npos)) {
      panels.push_back({h, h + " [-]", static_cast<int>(c), 1});
      break;  // the total (first) error column
    }
  }
  for (auto& m : macro_columns(t, sym)) panels.push_back(m);
  for (size_t c = 0; c < t.header.size() && panels.size() < 9; ++c)
    if (t.header[c].rfind("material.", 0) == 0) {
      const auto v = t.numbers(static_cast<int>(c));
      if (std::any_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
        panels.push_back({t.header[c], t.header[c], static_cast<int>(c), 1});
    }
  if (panels.empty())
    throw FigureDataError(t.path + ": no error, macro or material.* column in the header");
  std::vector<double> x;
  const int ce = t.column_of({"evaluation", "eval", "index", "iteration", "n"});
  if (ce >= 0) {
    x = t.numbers(ce);
  } else {
    for (size_t i = 0; i < t.rows.size(); ++i) x.push_back(static_cast<double>(i + 1));
  }
  draw_columns_against(
      cv, r, t, panels, x, "evaluation", {}, {},
      "calibration " + t.path + ": " + std::to_string(t.rows.size()) + " evaluations", th);
}

}  // namespace triax::plots
