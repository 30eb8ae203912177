#include "app/plots/figures_reach.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "app/formats/results_file.hpp"
#include "app/plots/figure_parts.hpp"
#include "app/plots/figure_raster.hpp"
#include "app/plots/figures.hpp"
#include "render/image.hpp"

namespace triax::plots {

using namespace figure_parts;
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Color verdict_color(const std::string& v) {
  if (v == "reachable") return rgba(90, 200, 110);
  if (v == "conflicting") return rgba(240, 200, 60);
  return rgba(235, 80, 80);
}

// A dashed tolerance box around a target (x and y half widths).
PlotSeries box(Columns& store, double x, double dx, double y, double dy, Color c, float th) {
  return series("", store.add({x - dx, x + dx, x + dx, x - dx, x - dx}),
                store.add({y - dy, y - dy, y + dy, y + dy, y - dy}), c, SeriesStyle::DashedLine,
                MarkerShape::Circle, th);
}

}  // namespace

bool ReachData::strength() const {
  for (const Target& t : targets)
    if (t.measure == "phi" || t.measure == "psi") return true;
  return false;
}

ReachData read_reach(const std::string& dir) {
  ReachData d;
  d.dir = dir;
  const fs::path jp = fs::path(dir) / "reach.json";
  std::ifstream in(jp);
  if (!in) throw FigureDataError(jp.string() + ": not found (run `triax reach` first)");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    d.level = j.value("level", "");
    d.design_size = j["design"].value("size", 0);
    d.complete = j.value("complete", false);
    for (const auto& t : j["targets"]) {
      ReachData::Target x;
      x.label = t.value("label", "");
      x.measure = t.value("measure", "");
      x.verdict = t.value("verdict", "");
      x.basis = t.value("basis", "");
      x.sigma3_kpa = t.value("sigma3_kPa", 0.0);
      x.value = t.value("target", 0.0);
      const auto& n = t["nearest_dem"]["value"];
      x.nearest = n.is_number() ? n.get<double>() : kNaN;
      for (const auto& c : t["conflicts_with"]) x.conflicts.push_back(c.get<std::string>());
      d.targets.push_back(std::move(x));
    }
  } catch (const nlohmann::json::exception& e) {
    throw FigureDataError(jp.string() + ": " + e.what());
  }
  d.tests = read_table((fs::path(dir) / "reach.csv").string());
  return d;
}

void draw_reach(Canvas& cv, const Rect& r, const ReachData& d, const Symbols& sym,
                const render::Theme& th) {
  const Sizes sz(cv);
  const float lh = cv.line_height();
  const Color white = packed(th.text);
  cv.text({r.x0 + 4, r.y0}, white,
          "reach " + d.dir + ": " + std::to_string(d.design_size) + "-point design at the " +
              d.level + " level, " + std::to_string(d.tests.rows.size()) + " DEM tests" +
              (d.complete ? "" : " (incomplete)"));
  const Table& t = d.tests;
  const auto s3 = t.numbers(t.column("sigma3_kPa"));
  const auto e = t.numbers(t.column("young_modulus_MPa"));
  const auto nu = t.numbers(t.column("poisson_ratio"));
  const int cphi = t.column("peak_friction_angle_deg"), cpsi = t.column("dilatancy_angle_deg");
  const auto phi = t.numbers(cphi), psi = t.numbers(cpsi);
  std::vector<double> pressures;
  for (const ReachData::Target& x : d.targets)
    if (std::find(pressures.begin(), pressures.end(), x.sigma3_kpa) == pressures.end())
      pressures.push_back(x.sigma3_kpa);
  std::sort(pressures.begin(), pressures.end());
  const bool strength = d.strength();
  const int panels = int(pressures.size()) + (strength ? 1 : 0);
  const int cols = std::min(panels, 4), rows = (panels + cols - 1) / std::max(cols, 1);
  // The verdict lines below the panels.
  const float notes_h = lh * (float(d.targets.size()) + 1.5f);
  const Rect body{r.x0, r.y0 + lh * 1.5f, r.x1, std::max(r.y0 + lh * 8, r.y1 - notes_h)};
  const auto cells = grid_cells(body, std::max(cols, 1), std::max(rows, 1), lh);
  auto target_of = [&](double p, const char* m) -> const ReachData::Target* {
    for (const ReachData::Target& x : d.targets)
      if (x.sigma3_kpa == p && x.measure == m) return &x;
    return nullptr;
  };
  auto verdict_words = [&](const ReachData::Target* x, const std::string& name) {
    return x ? name + " " + x->verdict : std::string();
  };
  const std::string deg = sym.deg();
  for (size_t k = 0; k < pressures.size(); ++k) {
    const double p = pressures[k];
    Columns store;
    std::vector<double> xs, ys;
    for (size_t i = 0; i < s3.size(); ++i)
      if (s3[i] == p && std::isfinite(e[i]) && std::isfinite(nu[i]))
        xs.push_back(nu[i]), ys.push_back(e[i]);
    std::vector<PlotSeries> ser;
    std::vector<double> allx = xs, ally = ys;
    ser.push_back(series("design tests", store.add(xs), store.add(ys), palette_color(th, 0),
                         SeriesStyle::Markers, MarkerShape::Circle, sz.line(1.5f), sz.line(3.5f)));
    const ReachData::Target* te = target_of(p, "E");
    const ReachData::Target* tn = target_of(p, "nu");
    if (te || tn) {
      // A target without the other measure is a band across the data in that direction.
      const AxisRange xr = data_range(xs), yr = data_range(ys);
      const double tx = tn ? tn->value : (xr.lo + xr.hi) / 2;
      const double ty = te ? te->value : (yr.lo + yr.hi) / 2;
      const double dx = tn ? 0.1 * std::abs(tx) : (xr.hi - xr.lo) / 2;
      const double dy = te ? 0.1 * ty : (yr.hi - yr.lo) / 2;
      const Color c = verdict_color(
          te && te->verdict != "reachable" ? te->verdict : (tn ? tn->verdict : te->verdict));
      if (te && tn)
        ser.push_back(series("target", store.add({tx}), store.add({ty}), lab_color(th),
                             SeriesStyle::Markers, MarkerShape::Diamond, sz.line(2), sz.line(7)));
      ser.push_back(box(store, tx, dx, ty, dy, c, sz.line(1.5f)));
      ser.back().label = "target ± tolerance";
      allx.push_back(tx - dx), allx.push_back(tx + dx);
      ally.push_back(ty - dy), ally.push_back(ty + dy);
    }
    PlotOptions o;
    std::string v = verdict_words(te, "E");
    const std::string vn = verdict_words(tn, sym.nu());
    if (!vn.empty()) v += (v.empty() ? "" : ", ") + vn;
    o.title = sym.sigma3() + " = " + fmt("%g", p) + " kPa" + (v.empty() ? "" : ": " + v);
    o.x_label = sym.nu() + " [-]";
    o.y_label = "E [MPa]";
    o.x_include_zero = o.y_include_zero = false;
    o.x_range = padded(data_range(allx), 0.1);
    o.y_range = padded(data_range(ally), 0.1);
    draw_plot(cv, cells[k], o, ser, nullptr, plot_theme(th));
  }
  if (strength) {
    Columns store;
    std::vector<PlotSeries> ser;
    std::vector<double> allx, ally;
    for (size_t k = 0; k < pressures.size(); ++k) {
      const double p = pressures[k];
      std::vector<double> xs, ys;
      for (size_t i = 0; i < s3.size(); ++i)
        if (s3[i] == p && std::isfinite(phi[i]) && std::isfinite(psi[i]))
          xs.push_back(psi[i]), ys.push_back(phi[i]);
      allx.insert(allx.end(), xs.begin(), xs.end());
      ally.insert(ally.end(), ys.begin(), ys.end());
      const Color c = palette_color(th, int(k));
      ser.push_back(series(fmt("%g kPa", p), store.add(xs), store.add(ys), c, SeriesStyle::Markers,
                           MarkerShape::Circle, sz.line(1.5f), sz.line(3.5f)));
      const ReachData::Target* tf = target_of(p, "phi");
      const ReachData::Target* ts = target_of(p, "psi");
      if (tf || ts) {
        const double tx = ts ? ts->value : (xs.empty() ? 0 : xs[0]);
        const double ty = tf ? tf->value : (ys.empty() ? 0 : ys[0]);
        ser.push_back(series("", store.add({tx}), store.add({ty}), c, SeriesStyle::Markers,
                             MarkerShape::Diamond, sz.line(2), sz.line(7)));
        ser.push_back(box(store, tx, ts ? 1.0 : 0, ty, tf ? 1.0 : 0, c, sz.line(1.5f)));
        allx.push_back(tx - 1), allx.push_back(tx + 1);
        ally.push_back(ty - 1), ally.push_back(ty + 1);
      }
    }
    PlotOptions o;
    o.title = sym.phi() + " against " + sym.psi() + " (diamonds: targets, boxes: 1" + deg + ")";
    o.x_label = sym.psi() + " [" + (sym.greek ? "°" : "deg") + "]";
    o.y_label = sym.phi() + " [" + (sym.greek ? "°" : "deg") + "]";
    o.x_include_zero = o.y_include_zero = false;
    o.x_range = padded(data_range(allx), 0.1);
    o.y_range = padded(data_range(ally), 0.1);
    draw_plot(cv, cells[pressures.size()], o, ser, nullptr, plot_theme(th));
  }
  // One line per target.
  float y = body.y1 + lh * 0.5f;
  for (const ReachData::Target& x : d.targets) {
    std::string line = x.label + ": " + x.verdict;
    if (!x.conflicts.empty()) {
      line += " with ";
      for (size_t k = 0; k < x.conflicts.size(); ++k) line += (k ? ", " : "") + x.conflicts[k];
    }
    const std::string unit =
        x.measure == "E" ? " MPa" : (x.measure == "nu" ? std::string() : sym.deg());
    line += "   target " + fmt("%.4g", x.value) + unit + ", nearest attained " +
            (std::isfinite(x.nearest) ? fmt("%.4g", x.nearest) + unit : std::string("-"));
    // Inside the frame: the basis goes first, then the line is cut with an ellipsis.
    const float width = r.x1 - r.x0 - lh * 1.7f;
    const std::string with_basis = line + "   (" + x.basis + ")";
    if (cv.text_size(with_basis).x <= width) line = with_basis;
    const std::vector<std::string> fitted = fit_title(cv, line, width, 1);
    cv.marker({r.x0 + lh * 0.5f, y + lh * 0.5f}, MarkerShape::Square, lh * 0.3f,
              verdict_color(x.verdict));
    cv.text({r.x0 + lh * 1.2f, y}, white, fitted.empty() ? line : fitted.front());
    y += lh;
  }
}

std::string write_reach_figure(const std::string& dir, const std::string& out, int width,
                               int height, const render::Theme& th) {
  const ReachData d = read_reach(dir);
  FigureContext fig(figure_font_px(width, height));
  Symbols sym;
  sym.greek = fig.has_greek();
  const auto draw = [&](Canvas& cv) {
    const float m = fig.font_size();
    draw_reach(cv, {m * 0.6f, m * 0.6f, width - m * 0.6f, height - m * 0.6f}, d, sym, th);
  };
  const fs::path path = out.empty() ? fs::path(dir) / "figures" / "reach.svg" : fs::path(out);
  if (!path.parent_path().empty()) fs::create_directories(path.parent_path());
  if (path.extension() == ".png")
    render::write_png(path.string(), fig.raster(width, height, packed(th.background), draw));
  else
    write_text_file(path.string(), fig.svg(width, height, packed(th.background), draw));
  return path.string();
}

}  // namespace triax::plots
